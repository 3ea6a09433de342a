// The fused pass. Each boundary is written without branches (selects the
// compiler turns into vector blends), specialised at compile time on the
// boundary shape, so the inner loop vectorises; build with -fopt-info-vec to
// check. Results are combined range by range in range order.

#include "free_update.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "boundary_shapes.hpp"
#include "mote/tasks.hpp"
#include "select.hpp"

namespace mote::detail {
namespace {

constexpr std::uint32_t kRange = 1u << 15;  // particles per range: fixed, whatever the thread count

struct RangeOut {
    std::uint32_t expired = 0;
    std::uint32_t hits = 0;
    float d2 = 0.0f, s2 = 0.0f;
    float lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
};

// One axis of a box: reflect (scaled by e) if crossing while moving out, else clamp.
inline void box_axis(float& p, float& v, float lo, float hi, float restitution, float threshold, std::uint32_t& hit) {
    const bool below = p < lo, above = p > hi;
    const bool out_moving = (below & (v < 0.0f)) | (above & (v > 0.0f));
    const float e = std::abs(v) < threshold ? 0.0f : restitution;
    const float wall = below ? lo : hi;
    const float depth = lesser(std::abs(p - wall), hi - lo);
    const float mirrored = below ? lo + e * depth : hi - e * depth;
    p = out_moving ? mirrored : (below ? lo : (above ? hi : p));
    v = out_moving ? -e * v : v;
    hit |= static_cast<std::uint32_t>(below | above);
}

template <BoundaryType Shape, bool Kill, bool Ages, bool RadiusColumn, bool LifetimeColumn, bool Measure>
void range_pass(ParticlePool& pool, const FreeUpdate& u, std::uint8_t* __restrict dead, std::uint32_t begin,
                std::uint32_t end, RangeOut& out) {
    float* __restrict x = pool.x.data();
    float* __restrict y = pool.y.data();
    float* __restrict z = pool.z.data();
    float* __restrict vx = pool.vx.data();
    float* __restrict vy = pool.vy.data();
    float* __restrict vz = pool.vz.data();
    const float* __restrict birth = pool.birth_time.data();
    const float* __restrict radius = u.radius.data;
    const float* __restrict lifetime = u.lifetime.data;
    const float dvx = u.acceleration.x * u.dt, dvy = u.acceleration.y * u.dt, dvz = u.acceleration.z * u.dt;
    const float dt = u.dt, now = u.now, threshold = u.restitution_threshold;
    const float lifetime_constant = u.lifetime.constant, radius_constant = u.radius.constant;
    const Boundary b = Shape == BoundaryType::none ? Boundary{} : *u.boundary;
    const float e = b.restitution;
    const vec3 n = plane_unit_normal(b);
    const vec3 o = u.origin;

    std::uint32_t expired = 0, hits = 0;
    float d2max = 0.0f, s2max = 0.0f;
    constexpr float inf = std::numeric_limits<float>::infinity();
    float lox = inf, loy = inf, loz = inf, hix = -inf, hiy = -inf, hiz = -inf;

    // min, max and + reductions are exact in any order, so vectorising them
    // changes no result; the pragma lets the compiler do so without fast-math.
#pragma omp simd reduction(+ : expired, hits) reduction(max : d2max, s2max, hix, hiy, hiz) reduction(min : lox, loy, loz)
    for (std::size_t i = begin; i < end; ++i) {
        float px = x[i], py = y[i], pz = z[i];
        float ux = vx[i] + dvx, uy = vy[i] + dvy, uz = vz[i] + dvz;
        px += ux * dt, py += uy * dt, pz += uz * dt;

        std::uint32_t gone = 0;
        if constexpr (Ages) {
            const float life = LifetimeColumn ? lifetime[i] : lifetime_constant;
            gone = static_cast<std::uint32_t>(now - birth[i] >= life);
            expired += gone;
        }
        const float r = RadiusColumn ? radius[i] : radius_constant;
        std::uint32_t hit = 0;
        if constexpr (Shape == BoundaryType::plane) {
            const float s = plane_clearance(n, b.plane_distance, px, py, pz, r);
            const float vn = n.x * ux + n.y * uy + n.z * uz;
            const bool inside = s >= 0.0f;
            hit = static_cast<std::uint32_t>(!inside);
            if constexpr (!Kill) {
                const bool into = (!inside) & (vn < 0.0f);
                const float ev = -vn < threshold ? 0.0f : e;
                const float push = inside ? 0.0f : (into ? -(1.0f + ev) * s : -s);
                const float dv = into ? -(1.0f + ev) * vn : 0.0f;
                px += push * n.x, py += push * n.y, pz += push * n.z;
                ux += dv * n.x, uy += dv * n.y, uz += dv * n.z;
            }
        } else if constexpr (Shape == BoundaryType::sphere) {
            const float room = sphere_room(b, r);
            const float dx = px - b.sphere_center.x, dy = py - b.sphere_center.y, dz = pz - b.sphere_center.z;
            const float dd = dx * dx + dy * dy + dz * dz;
            const bool inside = dd <= room * room;
            hit = static_cast<std::uint32_t>(!inside);
            if constexpr (!Kill) {
                const float d = std::sqrt(dd);
                const float inv = d > 0.0f ? 1.0f / d : 0.0f;
                const float nx = -dx * inv, ny = -dy * inv, nz = -dz * inv;  // inward
                const float vn = nx * ux + ny * uy + nz * uz;
                const bool into = (!inside) & (vn < 0.0f);
                const float ev = -vn < threshold ? 0.0f : e;
                const float target = into ? room - lesser(ev * (d - room), room) : room;
                const float scale = inside ? 1.0f : target * inv;
                px = b.sphere_center.x + dx * scale, py = b.sphere_center.y + dy * scale,
                pz = b.sphere_center.z + dz * scale;
                const float dv = into ? -(1.0f + ev) * vn : 0.0f;
                ux += dv * nx, uy += dv * ny, uz += dv * nz;
            }
        } else if constexpr (Shape == BoundaryType::box) {
            const AxisRange ax = box_axis_range(b.box_min.x, b.box_max.x, r);
            const AxisRange ay = box_axis_range(b.box_min.y, b.box_max.y, r);
            const AxisRange az = box_axis_range(b.box_min.z, b.box_max.z, r);
            const float lx = ax.lo, ly = ay.lo, lz = az.lo, hx = ax.hi, hy = ay.hi, hz = az.hi;
            if constexpr (Kill) {
                hit = static_cast<std::uint32_t>((px < lx) | (px > hx) | (py < ly) | (py > hy) | (pz < lz) | (pz > hz));
            } else {
                box_axis(px, ux, lx, hx, e, threshold, hit);
                box_axis(py, uy, ly, hy, e, threshold, hit);
                box_axis(pz, uz, lz, hz, e, threshold, hit);
            }
        }
        if constexpr (Shape != BoundaryType::none) {
            if constexpr (Ages) hit &= 1u - gone;  // the dead take no part in the boundary
            hits += hit;
            if constexpr (Kill) gone |= hit;
        }
        if constexpr (Ages || Kill) dead[i] = static_cast<std::uint8_t>(gone);
        x[i] = px, y[i] = py, z[i] = pz;
        vx[i] = ux, vy[i] = uy, vz[i] = uz;
        if constexpr (Measure) {  // the dead are left out
            const bool live = gone == 0;
            const float ox = px - o.x, oy = py - o.y, oz = pz - o.z;
            d2max = greater(d2max, live ? ox * ox + oy * oy + oz * oz : 0.0f);
            s2max = greater(s2max, live ? ux * ux + uy * uy + uz * uz : 0.0f);
            lox = lesser(lox, live ? px : inf), loy = lesser(loy, live ? py : inf), loz = lesser(loz, live ? pz : inf);
            hix = greater(hix, live ? px : -inf), hiy = greater(hiy, live ? py : -inf),
            hiz = greater(hiz, live ? pz : -inf);
        }
    }
    out.expired = expired, out.hits = hits, out.d2 = d2max, out.s2 = s2max;
    out.lo[0] = lox, out.lo[1] = loy, out.lo[2] = loz, out.hi[0] = hix, out.hi[1] = hiy, out.hi[2] = hiz;
}

using RangeFn = void (*)(ParticlePool&, const FreeUpdate&, std::uint8_t*, std::uint32_t, std::uint32_t, RangeOut&);

template <BoundaryType Shape, bool Kill, bool Ages, bool RadiusColumn, bool LifetimeColumn>
RangeFn pick_measure(bool measure) {
    return measure ? &range_pass<Shape, Kill, Ages, RadiusColumn, LifetimeColumn, true>
                   : &range_pass<Shape, Kill, Ages, RadiusColumn, LifetimeColumn, false>;
}

template <BoundaryType Shape, bool Kill, bool Ages, bool RadiusColumn>
RangeFn pick_lifetime(bool lifetime_column, bool measure) {
    return lifetime_column ? pick_measure<Shape, Kill, Ages, RadiusColumn, true>(measure)
                           : pick_measure<Shape, Kill, Ages, RadiusColumn, false>(measure);
}

template <BoundaryType Shape, bool Kill>
RangeFn pick(bool ages, bool radius_column, bool lifetime_column, bool measure) {
    if (ages) {
        return radius_column ? pick_lifetime<Shape, Kill, true, true>(lifetime_column, measure)
                             : pick_lifetime<Shape, Kill, true, false>(lifetime_column, measure);
    }
    return radius_column ? pick_lifetime<Shape, Kill, false, true>(false, measure)
                         : pick_lifetime<Shape, Kill, false, false>(false, measure);
}

RangeFn select(const FreeUpdate& u) {
    const bool radius_column = u.radius.data != nullptr;
    const bool lifetime_column = u.lifetime.data != nullptr;
    const BoundaryType shape = u.boundary != nullptr ? u.boundary->type : BoundaryType::none;
    const bool kill = u.boundary != nullptr && u.boundary->effect == BoundaryEffect::kill;
    switch (shape) {
        case BoundaryType::none: return pick<BoundaryType::none, false>(u.ages, false, lifetime_column, u.measure);
        case BoundaryType::plane:
            return kill ? pick<BoundaryType::plane, true>(u.ages, radius_column, lifetime_column, u.measure)
                        : pick<BoundaryType::plane, false>(u.ages, radius_column, lifetime_column, u.measure);
        case BoundaryType::sphere:
            return kill ? pick<BoundaryType::sphere, true>(u.ages, radius_column, lifetime_column, u.measure)
                        : pick<BoundaryType::sphere, false>(u.ages, radius_column, lifetime_column, u.measure);
        case BoundaryType::box:
            return kill ? pick<BoundaryType::box, true>(u.ages, radius_column, lifetime_column, u.measure)
                        : pick<BoundaryType::box, false>(u.ages, radius_column, lifetime_column, u.measure);
    }
    return pick<BoundaryType::none, false>(u.ages, false, lifetime_column, u.measure);
}

}  // namespace

FreeUpdateResult run_free_update(ParticlePool& pool, const FreeUpdate& u, std::span<std::uint8_t> dead,
                                 TaskSystem& tasks) {
    const std::uint32_t n = pool.size;
    const std::uint32_t ranges = (n + kRange - 1) / kRange;
    thread_local std::vector<RangeOut> outs;  // reused: no allocation per update once warm
    outs.assign(ranges, RangeOut{});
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
