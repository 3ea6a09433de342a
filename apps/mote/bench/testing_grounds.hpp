#pragma once
// The thesis's testing grounds (section 5.4.1, Table 9): twelve simulations,
// inter-collisions off/on x point/sphere collider x plane/sphere/box boundary,
// each run until its updates exceed the frame budget. The configurations come
// from bench/testing-grounds.json, shared with measurements made elsewhere.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mote/mote.hpp"

namespace mote::bench {

struct GroundConfig {
    int id = 0;
    std::string name;
    bool inter_collisions = false;
    std::string collider;  // "point" or "sphere"
    std::string boundary;  // "plane", "sphere" or "aabb"
    EmitterDesc emitter;
    WorldDesc world;
    double budget_s = 1.0 / 30.0;
    int consecutive_over_budget = 3;
    std::uint32_t max_particles = 0;
    /// Thesis Table 9, release build, the better of its two code iterations.
    std::uint32_t thesis_particles = 0;
};

/// Reads every configuration of a testing-grounds file; throws std::runtime_error
/// naming the file and field on a malformed one.
std::vector<GroundConfig> load_testing_grounds(const std::string& path);

struct GroundResult {
    int id = 0;
    std::string name;
    bool inter_collisions = false;
    std::string collider, boundary;
    std::uint32_t particles = 0;  // alive at the end of the run
    std::uint32_t inter_collisions_last = 0;
    std::uint32_t boundary_collisions_last = 0;
    double last_update_ms = 0.0;
    double median_last_second_ms = 0.0;  // median of the last 60 updates
    std::uint32_t updates = 0;
    double wall_seconds = 0.0;
    std::string stop_reason;  // "budget", "max_particles" or "time_limit"
    std::uint32_t thesis_particles = 0;
};

struct GroundOptions {
    double budget_ms = 1000.0 / 30.0;
    double time_limit_s = 900.0;  // per simulation, a safety net
    bool progress = true;
};

GroundResult run_ground(const GroundConfig& config, const GroundOptions& options);

}  // namespace mote::bench
