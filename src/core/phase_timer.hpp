#pragma once
// Wall-clock time of an update's phases, for EmitterStats::phases.

#include <chrono>

namespace mote::detail {

class PhaseTimer {
public:
    using Clock = std::chrono::steady_clock;

    /// Adds the time since the last lap (or the timer's start) to `into` (ms).
    void lap(double& into) {
        const Clock::time_point now = Clock::now();
        into += std::chrono::duration<double, std::milli>(now - last_).count();
        last_ = now;
    }

    /// When the last lap ended (or the timer started): no clock read.
    Clock::time_point last() const { return last_; }

private:
    Clock::time_point last_ = Clock::now();
};

}  // namespace mote::detail
