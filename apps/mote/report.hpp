#pragma once
// What `mote run` prints at the end: one row per emitter (particles, spawned,
// killed, collisions, boundary hits, ms per step: median and worst), as a
// table or JSON.

#include <cstdint>
#include <optional>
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
    std::uint64_t inter_collisions = 0;  // summed over frames (last update of each)
    std::uint64_t boundary_collisions = 0;
    std::uint32_t peak_alive = 0;
    double dropped_time = 0.0;  // emission time the per-update work caps skipped (unit: s)

    void observe(const EmitterStats& stats);
};

/// What the run exported, when it did.
struct ExportSummary {
    std::string dir;
    std::string format;
    std::int64_t every = 1;
    std::size_t files = 0;
};

struct RunSummary {
    std::string scene;
    std::int64_t frames = 0;       // frames this run stepped
    std::int64_t first_frame = 0;  // frames before it (a resumed run's snapshot)
    float dt = 0.0f;
    std::string_view mode;
    std::string_view solver;
    std::uint32_t collision_iterations = 1;  // the world's quality settings, overrides applied
    std::uint32_t collision_substeps = 1;
    std::string_view collision_scheme;
    std::uint32_t threads = 1;
    bool resumed = false;
    std::vector<double> step_ms;  // whole-world wall time per frame
    std::vector<EmitterRecord> emitters;
    std::uint64_t peak_alive = 0;  // most particles alive at once, all emitters together
    double dropped_time = 0.0;     // frame time the substep cap (world.max_substeps) discarded (unit: s)
    std::uint64_t state_hash = 0;
    std::string snapshot;  // written at the end; empty: none
    std::optional<ExportSummary> exported;
};

/// The median of `values` (0 when empty).
double median(std::vector<double> values);
/// A state hash as it is printed: 16 hexadecimal digits.
std::string hex(std::uint64_t v);

void print_table(std::ostream& out, const RunSummary& summary);
void print_json(std::ostream& out, const RunSummary& summary);

}  // namespace mote::cli
