#pragma once
// Particle-particle contact events (mote/events.hpp: a HitEvent naming the
// other particle): when an emitter asks for them, the velocity pass runs
// pair by pair (the same bits as its lanes) and keeps the impulses it applied
// at or over the emitter's threshold. Layers record side by side, each into
// its own list, bounded, counting what did not fit per emitter, so the
// records and their order never depend on the thread count.

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "solvers/pair_constraints.hpp"

namespace mote::detail {

/// One pair's impulse, as the velocity pass applied it.
struct PairImpulse {
    std::uint32_t a = 0, b = 0;
    float impulse = 0.0f;                   ///< on each of the two (N s)
    float normal_speed = 0.0f;              ///< how fast they closed before the substep (m/s, >= 0)
    float nx = 0.0f, ny = 0.0f, nz = 0.0f;  ///< from b to a
    std::uint8_t sides = 0;                 ///< kForA: an event of a's emitter; kForB: of b's (when another)
};
inline constexpr std::uint8_t kForA = 1, kForB = 2;

struct PairImpulseLog {
    /// Per particle, its emitter's index in `threshold` (null: the first's).
    const std::uint32_t* member = nullptr;
    /// Per emitter: the least impulse it records (N s); negative: none.
    std::span<const float> threshold;
    std::uint32_t room = 0;  ///< most pairs a layer keeps
    struct Layer {
        std::vector<PairImpulse> kept;
        std::vector<std::uint32_t> dropped;  ///< per emitter
    };
    std::vector<Layer> layers;

    /// Empties `count` layers for a velocity pass.
    void begin(std::uint32_t count) {
        if (layers.size() < count) layers.resize(count);
        used = count;
        for (std::uint32_t k = 0; k < count; ++k) {
            layers[k].kept.clear();
            layers[k].dropped.assign(threshold.size(), 0u);
        }
    }
    std::uint32_t used = 0;  ///< layers of the last pass
};

/// solve_pair_velocity(), keeping its impulse in `layer` when an emitter of
/// the pair records it.
template <class T>
inline void record_pair_velocity(CollisionParticles& p, std::uint32_t a, std::uint32_t b, float incoming,
                                 const PairImpulseLog& log, PairImpulseLog::Layer& layer) {
    const PairBounce r = solve_pair_velocity<T>(p, a, b, incoming);
    if (r.dv == 0.0f) return;
    const float w = read<T::mass_column>(p.inv_mass, a) + read<T::mass_column>(p.inv_mass, b);
    const float impulse = std::fabs(r.dv) / w;  // the shares' w > 0, or dv is 0
    const std::uint32_t ma = log.member != nullptr ? log.member[a] : 0u;
    const std::uint32_t mb = log.member != nullptr ? log.member[b] : 0u;
    const float ta = log.threshold[ma], tb = log.threshold[mb];
    const auto sides = static_cast<std::uint8_t>((ta >= 0.0f && impulse >= ta ? kForA : 0) |
                                                 (mb != ma && tb >= 0.0f && impulse >= tb ? kForB : 0));
    if (sides == 0) return;
    if (layer.kept.size() >= log.room) {
        if (sides & kForA) ++layer.dropped[ma];
        if (sides & kForB) ++layer.dropped[mb];
        return;
    }
    const float closing = incoming < 0.0f ? -incoming : 0.0f;
    layer.kept.push_back({a, b, impulse, closing, r.nx, r.ny, r.nz, sides});
}

}  // namespace mote::detail
