#pragma once
// What a traced update leaves behind for the world to record (world_trace.cpp).
// A job writes only its own instance's mark (and its group's), so the jobs
// running side by side on the workers never share a buffer; after the update
// the step's thread turns the marks into slices, in a fixed order.

#include <cstdint>

#include "mote/stats.hpp"
#include "mote/trace.hpp"

#include "phase_timer.hpp"

namespace mote::detail {

struct TraceMark {
    PhaseTimer::Clock::time_point start;  // the update's first clock read, the phase timer's
    PhaseTimes phases;                    // this update's phase times alone
    std::uint32_t worker = kTraceStepThread;
    bool recorded = false;  // set by the update, cleared when the world records it
};

/// The time between two clock reads of a group's job.
struct TraceSpan {
    PhaseTimer::Clock::time_point start, end;
    std::uint32_t worker = kTraceStepThread;
    bool recorded = false;
    // While the world records it: where its next member's slice starts, and
    // how much its members' times shrink to fit in it (world_trace.cpp).
    double cursor_us = 0.0, scale = 1.0;
};

}  // namespace mote::detail
