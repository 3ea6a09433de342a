#include "emission.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mote::detail {
namespace {

// A burst emitter overtaken by a huge dt could otherwise walk millions of
// cycles; past this many in one update the rest are skipped.
constexpr std::uint64_t kMaxCyclesPerUpdate = 100'000;
// Flow counts are floored after this slack, so 7.5/s over 120 steps of 1/60 s
// gives 15 and not 14 when the sum of dts lands a hair under 2 s.
constexpr double kFlowSlack = 1e-7;

double pattern_period(const SpawnInterval& interval) {
    switch (interval.mode) {
        case IntervalMode::none: return 0.0;
        case IntervalMode::intermittent: return double(interval.on) + double(interval.off);
        case IntervalMode::custom:
            return std::accumulate(interval.durations.begin(), interval.durations.end(), 0.0,
                                   [](double sum, float d) { return sum + double(d); });
    }
    return 0.0;
}

double pattern_on_per_period(const SpawnInterval& interval) {
    if (interval.mode == IntervalMode::intermittent) return interval.on;
    double on = 0.0;
    for (std::size_t i = 0; i < interval.durations.size(); i += 2) on += interval.durations[i];
    return on;
}

// On-time in [0, p) of one pattern period, 0 <= p <= period.
double partial_on(const SpawnInterval& interval, double p) {
    if (interval.mode == IntervalMode::intermittent) return std::min(p, double(interval.on));
    double on = 0.0, start = 0.0;
    for (std::size_t i = 0; i < interval.durations.size() && start < p; ++i) {
        const double end = start + interval.durations[i];
        if (i % 2 == 0) on += std::min(end, p) - start;
        start = end;
    }
    return on;
}

// On-time of the pattern from pattern time 0 to p.
double pattern_cumulative(const SpawnInterval& interval, double p) {
    const double period = pattern_period(interval);
    if (interval.mode == IntervalMode::none || period <= 0.0) return p;
    const double periods = std::floor(p / period);
    return periods * pattern_on_per_period(interval) + partial_on(interval, p - periods * period);
}

bool pattern_on(const SpawnInterval& interval, double p) {
    const double period = pattern_period(interval);
    if (interval.mode == IntervalMode::none || period <= 0.0) return true;
    const double r = p - std::floor(p / period) * period;
    if (interval.mode == IntervalMode::intermittent) return r < interval.on;
    double start = 0.0;
    for (std::size_t i = 0; i < interval.durations.size(); ++i) {
        const double end = start + interval.durations[i];
        if (r < end) return i % 2 == 0;
        start = end;
    }
    return false;
}

// On-time within one cycle, from cycle time 0 to c.
double cycle_on(const EmitterDesc& desc, double c) {
    const SpawnInterval& interval = desc.spawning.interval;
    const double offset = interval.offset;
    return pattern_cumulative(interval, c + offset) - pattern_cumulative(interval, offset);
}

double cycle_length(const EmitterDesc& desc) { return desc.playback.duration; }

}  // namespace

double cumulative_on_time(const EmitterDesc& desc, double t) {
    if (t <= 0.0) return 0.0;
    const double length = cycle_length(desc);
    if (!desc.playback.loop) return cycle_on(desc, std::min(t, length));
    const double cycles = std::floor(t / length);
    return cycles * cycle_on(desc, length) + cycle_on(desc, t - cycles * length);
}

bool interval_on_at(const EmitterDesc& desc, double t) {
    const double length = cycle_length(desc);
    const double c = desc.playback.loop ? t - std::floor(t / length) * length : t;
    return pattern_on(desc.spawning.interval, c + desc.spawning.interval.offset);
}

bool emission_active_at(const EmitterDesc& desc, double t) {
    return t >= 0.0 && (desc.playback.loop || t < cycle_length(desc));
}

std::uint64_t shots_between(const EmitterDesc& desc, double from, double to) {
    from = std::max(from, 0.0);
    if (to <= from) return 0;
    const double length = cycle_length(desc);
    const bool single = desc.spawning.mode == SpawnMode::single;
    const double period = desc.spawning.burst_period;

    const double first_cycle = std::floor(from / length);
    const double last_cycle = desc.playback.loop ? std::floor(to / length) : 0.0;
    std::uint64_t shots = 0;
    std::uint64_t cycles_walked = 0;
    for (double cycle = first_cycle; cycle <= last_cycle && cycles_walked < kMaxCyclesPerUpdate;
         cycle += 1.0, ++cycles_walked) {
        const double base = cycle * length;
        // Shot instants of this cycle that lie in [from, to) and inside the cycle.
        const double lo = from - base;
        const double hi = std::min(to - base, length);
        if (hi <= 0.0) continue;
        if (single) {
            if (lo <= 0.0 && 0.0 < hi && interval_on_at(desc, base)) ++shots;
            continue;
        }
        double k = std::max(0.0, std::ceil(lo / period) - 1.0);
        while (k * period < lo) k += 1.0;
        for (; k * period < hi; k += 1.0) {
            if (desc.spawning.interval.mode == IntervalMode::none ||
                pattern_on(desc.spawning.interval, k * period + desc.spawning.interval.offset)) {
                ++shots;
            }
        }
    }
    return shots;
}

std::uint64_t particles_due(const EmitterDesc& desc, double from, double to, double& carry) {
    const Spawning& spawning = desc.spawning;
    if (spawning.mode != SpawnMode::flow) return shots_between(desc, from, to) * spawning.count;
    const double on_time = cumulative_on_time(desc, to) - cumulative_on_time(desc, from);
    carry += double(spawning.rate) * on_time;
    const double whole = std::floor(carry + kFlowSlack);
    if (whole <= 0.0) return 0;
    carry -= whole;
    return static_cast<std::uint64_t>(std::min(whole, 1e18));
}

}  // namespace mote::detail
