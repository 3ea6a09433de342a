#pragma once
// Wall-clock time of an update's phases, for EmitterStats::phases.

#include <chrono>

namespace mote::detail {

class PhaseTimer {
public:
    /// Adds the time since the last lap (or the timer's start) to `into` (ms).
    void lap(double& into) {
        const Clock::time_point now = Clock::now();
        into += std::chrono::duration<double, std::milli>(now - last_).count();
        last_ = now;
    }

private:
    using Clock = std::chrono::steady_clock;
    Clock::time_point last_ = Clock::now();
};

}  // namespace mote::detail
