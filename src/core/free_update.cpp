// The fused pass. Each boundary is written without branches (selects the
// compiler turns into vector blends), specialised at compile time on the
// boundary shape, so the inner loop vectorises; build with -fopt-info-vec to
// check. Results are combined range by range in range order.

#include "free_update.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "mote/tasks.hpp"

#include "boundary_shapes.hpp"
#include "friction.hpp"
#include "refill.hpp"
#include "select.hpp"
#include "simd.hpp"

namespace mote::detail {
namespace {

constexpr std::uint32_t kRange = 1u << 16;  // particles per range: fixed, whatever the thread count

struct RangeOut {
    std::uint32_t expired = 0;
    std::uint32_t hits = 0;
    float d2 = 0.0f, s2 = 0.0f;
    float lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
};

#define MOTE_KERNEL_FILE "free_update_kernel.inl"
#include "kernel_variants.inl"

using RangeFn = void (*)(ParticlePool&, const FreeUpdate&, std::uint8_t*, std::uint32_t, std::uint32_t, RangeOut&);

template <BoundaryType Shape, bool Kill, bool Friction, bool Ages, bool RadiusColumn, bool LifetimeColumn, bool Measure>
RangeFn kernel() {
#if MOTE_HAS_AVX2_KERNELS
    if (simd() == Simd::avx2)
        return &range_pass_avx2<Shape, Kill, Friction, Ages, RadiusColumn, LifetimeColumn, Measure>;
#endif
    return &range_pass_sse2<Shape, Kill, Friction, Ages, RadiusColumn, LifetimeColumn, Measure>;
}

template <BoundaryType Shape, bool Kill, bool Friction, bool Ages, bool RadiusColumn, bool LifetimeColumn>
RangeFn pick_measure(bool measure) {
    return measure ? kernel<Shape, Kill, Friction, Ages, RadiusColumn, LifetimeColumn, true>()
                   : kernel<Shape, Kill, Friction, Ages, RadiusColumn, LifetimeColumn, false>();
}

template <BoundaryType Shape, bool Kill, bool Friction, bool Ages, bool RadiusColumn>
RangeFn pick_lifetime(bool lifetime_column, bool measure) {
    return lifetime_column ? pick_measure<Shape, Kill, Friction, Ages, RadiusColumn, true>(measure)
                           : pick_measure<Shape, Kill, Friction, Ages, RadiusColumn, false>(measure);
}

template <BoundaryType Shape, bool Kill, bool Friction>
RangeFn pick(bool ages, bool radius_column, bool lifetime_column, bool measure) {
    if (ages) {
        return radius_column ? pick_lifetime<Shape, Kill, Friction, true, true>(lifetime_column, measure)
                             : pick_lifetime<Shape, Kill, Friction, true, false>(lifetime_column, measure);
    }
    return radius_column ? pick_lifetime<Shape, Kill, Friction, false, true>(false, measure)
                         : pick_lifetime<Shape, Kill, Friction, false, false>(false, measure);
}

RangeFn select(const FreeUpdate& u) {
    const bool radius_column = u.radius.data != nullptr;
    const bool lifetime_column = u.lifetime.data != nullptr;
    const BoundaryType shape = u.boundary != nullptr ? u.boundary->type : BoundaryType::none;
    const bool kill = u.boundary != nullptr && u.boundary->effect == BoundaryEffect::kill;
    const bool friction = !kill && u.static_friction > 0.0f;
    const auto walls = [&](auto shape_constant) {
        constexpr BoundaryType Shape = decltype(shape_constant)::value;
        if (kill) return pick<Shape, true, false>(u.ages, radius_column, lifetime_column, u.measure);
        if (friction) return pick<Shape, false, true>(u.ages, radius_column, lifetime_column, u.measure);
        return pick<Shape, false, false>(u.ages, radius_column, lifetime_column, u.measure);
    };
    switch (shape) {
        case BoundaryType::none: break;
        case BoundaryType::plane: return walls(std::integral_constant<BoundaryType, BoundaryType::plane>{});
        case BoundaryType::sphere: return walls(std::integral_constant<BoundaryType, BoundaryType::sphere>{});
        case BoundaryType::box: return walls(std::integral_constant<BoundaryType, BoundaryType::box>{});
    }
    return pick<BoundaryType::none, false, false>(u.ages, false, lifetime_column, u.measure);
}

}  // namespace

FreeUpdateResult run_free_update(ParticlePool& pool, const FreeUpdate& u, std::span<std::uint8_t> dead,
                                 TaskSystem& tasks) {
    const std::uint32_t n = pool.size;
    const std::uint32_t ranges = (n + kRange - 1) / kRange;
    thread_local std::vector<RangeOut> outs;  // reused: no allocation per update once warm
    refill(outs, ranges, RangeOut{});
    const RangeFn fn = select(u);
    // Workers get the caller's buffer by pointer: naming a thread_local inside
    // the task would reach each worker's own, empty, copy.
    RangeOut* results = outs.data();
    tasks.for_each_range(ranges, [&, results](std::uint32_t r, std::uint32_t) {
        fn(pool, u, dead.data(), r * kRange, std::min(n, (r + 1) * kRange), results[r]);
    });
    FreeUpdateResult result;
    constexpr float inf = std::numeric_limits<float>::infinity();
    result.extent.box = {vec3{inf}, vec3{-inf}};
    for (const RangeOut& o : outs) {
        result.expired += o.expired;
        result.boundary_hits += o.hits;
        result.extent.max_distance2 = greater(result.extent.max_distance2, o.d2);
        result.extent.max_speed2 = greater(result.extent.max_speed2, o.s2);
        result.extent.box.min = glm::min(result.extent.box.min, vec3{o.lo[0], o.lo[1], o.lo[2]});
        result.extent.box.max = glm::max(result.extent.box.max, vec3{o.hi[0], o.hi[1], o.hi[2]});
    }
    return result;
}

}  // namespace mote::detail
