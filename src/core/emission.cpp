#include "emission.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "random.hpp"

namespace mote::detail {
namespace {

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

// Whether the interval pattern is on at pattern time p, worked out once per
// update and asked for every shot instant: a custom pattern's ends are summed
// once, in the walk's order (the same bits), and searched, so one instant costs
// a binary search instead of a walk over up to 1024 durations.
class Pattern {
public:
    explicit Pattern(const SpawnInterval& interval) : interval_(interval), period_(pattern_period(interval)) {
        if (interval.mode != IntervalMode::custom) return;
        count_ = std::min(interval.durations.size(), ends_.size());  // validate() allows at most 1024
        double start = 0.0;
        for (std::size_t i = 0; i < count_; ++i) ends_[i] = start = start + interval.durations[i];
    }

    bool on(double p) const {
        if (interval_.mode == IntervalMode::none || period_ <= 0.0) return true;
        const double r = p - std::floor(p / period_) * period_;
        if (interval_.mode == IntervalMode::intermittent) return r < interval_.on;
        // The first duration that ends after r; durations are >= 0, so the ends never decrease.
        const double* end = std::upper_bound(ends_.data(), ends_.data() + count_, r);
        const auto i = static_cast<std::size_t>(end - ends_.data());
        return i < count_ && i % 2 == 0;
    }

private:
    const SpawnInterval& interval_;
    double period_;
    std::size_t count_ = 0;
    std::array<double, 1024> ends_;
};

// Emission time t as time into its cycle.
double cycle_time(const EmitterDesc& desc, double t) {
    const double length = desc.playback.duration;
    return desc.playback.loop ? t - std::floor(t / length) * length : t;
}

// On-time within one cycle, from cycle time 0 to c.
double cycle_on(const EmitterDesc& desc, double c) {
    const SpawnInterval& interval = desc.spawning.interval;
    const Pattern pattern(interval);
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
    return Pattern(desc.spawning.interval).on(cycle_time(desc, t) + desc.spawning.interval.offset);
}

bool emission_active_at(const EmitterDesc& desc, double t) {
    return t >= 0.0 && (desc.playback.loop || t < cycle_length(desc));
}

Shots shots_between(const EmitterDesc& desc, double from, double to) {
    from = std::max(from, 0.0);
    Shots shots;
    if (to <= from) return shots;
    const double length = cycle_length(desc);
    const bool single = desc.spawning.mode == SpawnMode::single;
    const double period = desc.spawning.burst_period;
    const SpawnInterval& interval = desc.spawning.interval;
    const Pattern pattern(interval);

    // The caps bound the work of one update whatever the dt, the time
    // multiplier and the period (kMaxCyclesPerUpdate, kMaxShotsPerUpdate):
    // emission time from the first cycle or shot instant left unexamined to
    // `to` is skipped and reported, as the substep cap reports its time.
    const double first_cycle = std::floor(from / length);
    const double last_cycle = desc.playback.loop ? std::floor(to / length) : 0.0;
    std::uint64_t cycles_walked = 0;
    std::uint64_t instants = 0;
    for (double cycle = first_cycle; cycle <= last_cycle; cycle += 1.0, ++cycles_walked) {
        const double base = cycle * length;
        if (cycles_walked == kMaxCyclesPerUpdate) {
            shots.dropped_time = to - std::max(base, from);
            return shots;
        }
        // Shot instants of this cycle that lie in [from, to) and inside the cycle.
        const double lo = from - base;
        const double hi = std::min(to - base, length);
        if (hi <= 0.0 || lo >= hi) continue;
        if (single) {
            if (lo <= 0.0 && pattern.on(cycle_time(desc, base) + interval.offset)) ++shots.count;
            continue;
        }
        // validate() keeps length / period under 2^53, so k counts exactly.
        double k = std::max(0.0, std::ceil(lo / period) - 1.0);
        while (k * period < lo) k += 1.0;
        for (; k * period < hi; k += 1.0, ++instants) {
            if (instants == kMaxShotsPerUpdate) {
                shots.dropped_time = to - (base + k * period);
                return shots;
            }
            if (interval.mode == IntervalMode::none || pattern.on(k * period + interval.offset)) {
                ++shots.count;
            }
        }
    }
    return shots;
}

Emission particles_due(const EmitterDesc& desc, double from, double to, double& carry) {
    const Spawning& spawning = desc.spawning;
    if (spawning.mode != SpawnMode::flow) {
        const Shots shots = shots_between(desc, from, to);
        return {shots.count * spawning.count, shots.dropped_time};
    }
    const double on_time = cumulative_on_time(desc, to) - cumulative_on_time(desc, from);
    carry += double(spawning.rate) * on_time;
    const double whole = std::floor(carry + kFlowSlack);
    if (whole <= 0.0) return {};
    carry -= whole;
    return {static_cast<std::uint64_t>(std::min(whole, 1e18)), 0.0};
}

}  // namespace mote::detail

namespace mote::detail {
namespace {

// A shot's count: count_min, or uniform over count_min .. count_max.
std::uint64_t shot_count(const Burst& b, float u) {
    if (b.count_max <= b.count_min) return b.count_min;
    const double span = double(b.count_max) - double(b.count_min) + 1.0;
    return b.count_min + std::min<std::uint64_t>(static_cast<std::uint64_t>(double(u) * span),
                                                 std::uint64_t(b.count_max - b.count_min));
}

}  // namespace

double burst_shots_per_cycle(const Burst& b, double length) {
    if (!(double(b.time) < length)) return 0.0;
    if (b.cycles == 1) return 1.0;
    // Every instant time + k interval before the cycle's end (validate() keeps interval >= 1e-4 here).
    const double fit = b.interval > 0.0f ? std::floor((length - double(b.time)) / double(b.interval)) : 0.0;
    double shots = fit + 1.0;
    if (double(b.time) + fit * double(b.interval) >= length) shots -= 1.0;  // the end is not in the cycle
    return b.cycles == 0 ? shots : std::min(shots, double(b.cycles));
}

Emission burst_particles(const EmitterDesc& desc, std::uint64_t key, double from, double to) {
    from = std::max(from, 0.0);
    Emission out;
    const std::vector<Burst>& bursts = desc.spawning.bursts;
    if (bursts.empty() || to <= from) return out;
    const double length = desc.playback.duration;
    const double first_cycle = std::floor(from / length);
    const double last_cycle = desc.playback.loop ? std::floor(to / length) : 0.0;
    std::uint64_t cycles_walked = 0, instants = 0;
    for (double cycle = first_cycle; cycle <= last_cycle; cycle += 1.0, ++cycles_walked) {
        const double base = cycle * length;
        if (cycles_walked == kMaxCyclesPerUpdate) {
            out.dropped_time = to - std::max(base, from);
            return out;
        }
        // The same predicate as shots_between: an instant counts when it lies in [lo, hi).
        const double lo = from - base, hi = std::min(to - base, length);
        if (hi <= 0.0 || lo >= hi) continue;
        for (std::size_t b = 0; b < bursts.size(); ++b) {
            const Burst& burst = bursts[b];
            const double shots = burst_shots_per_cycle(burst, length);
            const double interval = burst.interval;
            // The first shot at or after lo (exact: shots per cycle < 2^53).
            double k = 0.0;
            if (lo > double(burst.time)) {
                if (shots <= 1.0 || !(interval > 0.0)) {
                    k = shots;  // its one shot is already past
                } else {
                    k = std::max(0.0, std::ceil((lo - double(burst.time)) / interval) - 1.0);
                    while (k < shots && double(burst.time) + k * interval < lo) k += 1.0;
                }
            }
            for (; k < shots && double(burst.time) + k * interval < hi; k += 1.0, ++instants) {
                if (instants == kMaxShotsPerUpdate) {
                    out.dropped_time = to - (base + double(burst.time) + k * interval);
                    return out;
                }
                const auto shot = static_cast<std::uint64_t>(cycle * shots + k);
                if (burst.probability < 1.0f && !(random_keyed(key, kBurstSalt + 1, b, shot) < burst.probability)) {
                    continue;
                }
                out.particles += shot_count(burst, random_keyed(key, kBurstSalt, b, shot));
            }
        }
    }
    return out;
}

}  // namespace mote::detail
