#pragma once
/// A profiler trace of World::step: while a TraceRecorder is attached
/// (World::start_trace), every step records timed slices of its work, the
/// same phase times EmitterStats::phases sums, one slice per phase per
/// emitter per update. mote/io/trace_file.hpp writes them in the Chrome
/// trace event format for Perfetto (docs/profiling.md).
///
/// The host owns the recorder, as it owns a Tracy or Jolt profiler's frame
/// buffer: it reserves room once, reads the slices after a step (or many)
/// and clears them, keeping the memory. A reserved recorder never allocates
/// in a step; one that runs out of room grows as a std::vector does.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "mote/emitter_id.hpp"

namespace mote {

/// What a slice times. Steps hold updates and the colliders' end of step;
/// an update holds its scheduling, its jobs (an emitter, a collision group)
/// and the small jobs' fork-join; an emitter holds its phases.
enum class TraceKind : std::uint8_t {
    step,       ///< one World::step
    update,     ///< one physics update of every instance (a fixed step, or the frame's one)
    schedule,   ///< the desc edits and the jobs' sorting into large and small
    jobs,       ///< the small jobs, side by side on the workers (the fork-join)
    group,      ///< one collision group's update, its members inside
    emitter,    ///< one emitter instance's update, its phases inside
    phase,      ///< one phase of an emitter's update (TracePhase)
    colliders,  ///< the world colliders' and volumes' end of step
};

/// The phases of an emitter's update, as EmitterStats::phases names them
/// and the editor's profiler shows them.
enum class TracePhase : std::uint8_t { spawn, integrate, collide, boundary, compact, stats };
inline constexpr std::size_t kTracePhaseCount = 6;

std::string_view to_string(TraceKind kind);
std::string_view to_string(TracePhase phase);  ///< "spawn", "integrate"... as in the editor

/// The thread of World::step, as TraceSlice::thread names it; a worker of
/// the TaskSystem is its worker index.
inline constexpr std::uint32_t kTraceStepThread = std::numeric_limits<std::uint32_t>::max();

struct TraceSlice {
    TraceKind kind = TraceKind::step;
    TracePhase phase = TracePhase::spawn;  ///< kind phase only
    std::uint32_t thread = kTraceStepThread;
    EmitterId emitter;         ///< kinds emitter and phase
    std::uint32_t group = 0;   ///< kind group: Collider::collision_group
    std::uint64_t step = 0;    ///< steps since the trace started, from 0
    std::uint64_t update = 0;  ///< updates since the trace started, from 0 (not for kind step)
    double start_us = 0.0;     ///< since the recorder's start (unit: us)
    double duration_us = 0.0;  ///< >= 0 (unit: us)
};

class TraceRecorder {
public:
    using Clock = std::chrono::steady_clock;

    /// Room for `slices` slices, so that steps recording no more do not allocate.
    explicit TraceRecorder(std::size_t slices = 0) { slices_.reserve(slices); }

    void reserve(std::size_t slices) { slices_.reserve(slices); }
    /// Every slice since the start or the last clear, step after step. Within
    /// a step: its updates in order, each with its scheduling and small jobs,
    /// then its collision groups, then its emitters in creation order, each
    /// followed by its phases (a fixed order, whatever threads ran them); the
    /// step's colliders and the step itself last.
    std::span<const TraceSlice> slices() const { return slices_; }
    /// Forgets the slices and keeps their memory; the clock and the step and
    /// update counts go on.
    void clear() { slices_.clear(); }

    /// Microseconds from the recorder's start (set by World::start_trace) to `t`.
    double since_start_us(Clock::time_point t) const {
        return std::chrono::duration<double, std::micro>(t - origin_).count();
    }
    Clock::time_point origin() const { return origin_; }
    std::uint64_t steps() const { return steps_; }      ///< steps recorded since the start
    std::uint64_t updates() const { return updates_; }  ///< updates recorded since the start

    // For World: the trace's start and counts.
    void begin(Clock::time_point origin) {
        origin_ = origin;
        steps_ = updates_ = 0;
        slices_.clear();
    }
    void add(const TraceSlice& slice) { slices_.push_back(slice); }
    void count_step() { ++steps_; }
    void count_update() { ++updates_; }

private:
    std::vector<TraceSlice> slices_;
    Clock::time_point origin_ = Clock::now();
    std::uint64_t steps_ = 0, updates_ = 0;
};

}  // namespace mote
