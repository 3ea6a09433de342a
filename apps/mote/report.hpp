#pragma once
// What `mote run` prints at the end: one row per emitter, as a table or JSON.

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "mote/mote.hpp"

namespace mote::cli {

/// Accumulates one emitter's statistics over a run.
struct EmitterRecord {
    std::string name;
    EmitterId id;
    std::vector<double> step_ms;  // per frame: the sum of its phase times
    EmitterStats last;
    std::uint64_t killed = 0;
    std::uint64_t inter_collisions = 0;     // summed over frames (last update of each)
    std::uint64_t boundary_collisions = 0;
    std::uint32_t peak_alive = 0;

    void observe(const EmitterStats& stats);
};

struct RunSummary {
    std::string scene;
    int frames = 0;
    float dt = 0.0f;
    std::string_view mode;
    std::vector<double> step_ms;  // whole-world wall time per frame
    std::vector<EmitterRecord> emitters;
    std::uint64_t state_hash = 0;
};

/// The median of `values` (0 when empty).
double median(std::vector<double> values);

void print_table(std::ostream& out, const RunSummary& summary, const World& world);
void print_json(std::ostream& out, const RunSummary& summary, const World& world);

}  // namespace mote::cli
