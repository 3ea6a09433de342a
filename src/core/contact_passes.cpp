// Every pass is specialised at compile time on what it needs (boundary shape,
// stored columns, measurements), written with selects instead of branches so
// the loops vectorise, and runs in fixed ranges whose results are combined in
// range order: the same bits for any number of threads. Reductions are min,
// max and integer sums, exact in any order, so vectorising them changes nothing.

#include "contact_passes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "mote/tasks.hpp"

#include "boundary_shapes.hpp"
#include "dispatch.hpp"
#include "friction.hpp"
#include "ranges.hpp"
#include "refill.hpp"
#include "select.hpp"
#include "simd.hpp"

namespace mote::detail {
namespace {

constexpr std::uint32_t kRange = 1u << 14;  // particles per range: fixed, whatever the thread count
constexpr float kInf = std::numeric_limits<float>::infinity();

// Walls a particle touched in the substep, one bit each.
constexpr std::uint32_t kHitLow[3] = {1, 2, 4};  // box: the min side of x, y, z
constexpr std::uint32_t kHitHigh[3] = {8, 16, 32};
constexpr std::uint32_t kHitSurface = 1;  // plane, sphere

template <class Out, class Fn>
void run_ranges(std::uint32_t n, TaskSystem& tasks, std::vector<Out>& outs, Fn&& fn) {
    detail::run_ranges<kRange>(n, tasks, outs, std::forward<Fn>(fn));
}
// ---------------------------------------------------------------- predict

struct PredictOut {
    std::uint32_t expired = 0;
    float lo[3] = {kInf, kInf, kInf}, hi[3] = {-kInf, -kInf, -kInf};
    float max_radius = 0.0f, displacement2 = 0.0f, speed2 = 0.0f;
};

// ---------------------------------------------------------------- the boundary as positions

// Geometry fixed for a pass.
struct Walls {
    Boundary b;
    vec3 n{0.0f, 1.0f, 0.0f};  // plane
    float e = 0.0f, threshold = 0.0f;
    float mu_s = 0.0f, mu_d = 0.0f;  // the walls' friction with the particles' (friction.hpp)
    float h = 0.0f;                  // the substep
};

// A particle as the boundary sees it: where it is (q), what moved it without
// motion this substep (t), its velocity over the substep (v) and where the
// prediction put it (s; read for friction only).
struct Moving {
    float qx, qy, qz;
    float tx, ty, tz;
    float vx, vy, vz;
    std::uint32_t flags;  // kTeleported: an impact moved it this substep
    float sx = 0.0f, sy = 0.0f, sz = 0.0f;
    /// Its motion over the substep so far, along one axis: from where it
    /// started (s - v h), less what moved it without motion.
    float motion_x(float h) const { return qx - (sx - vx * h) - tx; }
    float motion_y(float h) const { return qy - (sy - vy * h) - ty; }
    float motion_z(float h) const { return qz - (sz - vz * h) - tz; }
};

// Friction on a wall of inward normal n that pushed the particle by `push`
// (friction.hpp): its motion along the wall is cut.
MOTE_FRICTION_INLINE void rub(const Walls& w, float nx, float ny, float nz, float push, Moving& m) {
    const float dx = m.motion_x(w.h), dy = m.motion_y(w.h), dz = m.motion_z(w.h);
    const float dn = dx * nx + dy * ny + dz * nz;
    const float ux = dx - dn * nx, uy = dy - dn * ny, uz = dz - dn * nz;
    const float scale = friction_scale(std::sqrt(ux * ux + uy * uy + uz * uz), push, w.mu_s, w.mu_d);
    m.qx -= ux * scale, m.qy -= uy * scale, m.qz -= uz * scale;
}

// The same on a box wall across axis `axis`: the motion along the other two.
MOTE_FRICTION_INLINE void rub_box(const Walls& w, int axis, float push, Moving& m) {
    const float dx = axis == 0 ? 0.0f : m.motion_x(w.h);
    const float dy = axis == 1 ? 0.0f : m.motion_y(w.h);
    const float dz = axis == 2 ? 0.0f : m.motion_z(w.h);
    const float scale = friction_scale(std::sqrt(dx * dx + dy * dy + dz * dz), push, w.mu_s, w.mu_d);
    m.qx -= dx * scale, m.qy -= dy * scale, m.qz -= dz * scale;
}

// A push back inside is motion, as for a pair (pair_constraints.hpp), but for
// an impact (closing faster than the threshold: the wall's bounce comes in
// derive) or a particle an impact has moved this substep, whose push goes to
// t instead. The boundary always pushes the whole depth.

// One axis of a box: clamps q into [lo, hi]; returns the wall bits touched.
MOTE_FRICTION_INLINE std::uint32_t clamp_axis(float& q, float& t, float v, bool carried, float threshold,
                                              AxisRange range, std::uint32_t low_bit, std::uint32_t high_bit) {
    const bool below = q<range.lo, above = q> range.hi;
    const float depth = below ? range.lo - q : (above ? q - range.hi : 0.0f);
    const float outward = below ? -v : v;
    const bool impact = carried | (outward > threshold);
    const float teleport = impact ? depth : 0.0f;
    q = below ? range.lo : (above ? range.hi : q);
    t += below ? teleport : -teleport;  // 0 unless outside
    return (below ? low_bit : 0u) | (above ? high_bit : 0u) | (teleport > 0.0f ? kTeleported : 0u);
}

// Moves a centre inside the boundary (contain), with the walls' friction if
// `Friction`, or says it is outside (kill). Returns the wall bits touched;
// for a kill boundary, 1 if outside.
template <BoundaryType Shape, bool Kill, bool Friction>
MOTE_FRICTION_INLINE std::uint32_t project(const Walls& w, float r, Moving& m) {
    if constexpr (Shape == BoundaryType::plane) {
        const float c = plane_clearance(w.n, w.b.plane_distance, m.qx, m.qy, m.qz, r);
        const bool outside = c < 0.0f;
        if constexpr (!Kill) {
            const float push = outside ? -c : 0.0f;
            const bool impact =
                (m.flags & kTeleported) != 0 || -(w.n.x * m.vx + w.n.y * m.vy + w.n.z * m.vz) > w.threshold;
            const float teleport = impact ? push : 0.0f;
            m.qx += w.n.x * push, m.qy += w.n.y * push, m.qz += w.n.z * push;
            m.tx += w.n.x * teleport, m.ty += w.n.y * teleport, m.tz += w.n.z * teleport;
            if constexpr (Friction) rub(w, w.n.x, w.n.y, w.n.z, push, m);
            return (outside ? kHitSurface : 0u) | (teleport > 0.0f ? kTeleported : 0u);
        }
        return outside ? kHitSurface : 0u;
    } else if constexpr (Shape == BoundaryType::sphere) {
        const vec3 c = w.b.sphere_center;
        const float room = sphere_room(w.b, r);
        const float dx = m.qx - c.x, dy = m.qy - c.y, dz = m.qz - c.z;
        const float dd = dx * dx + dy * dy + dz * dz;
        const bool outside = dd > room * room;
        if constexpr (!Kill) {
            const float d = std::sqrt(dd);
            const float inv = d > 0.0f ? 1.0f / d : 0.0f;
            const bool impact = (m.flags & kTeleported) != 0 || (dx * m.vx + dy * m.vy + dz * m.vz) * inv > w.threshold;
            const float teleport = outside && impact ? d - room : 0.0f;
            const float scale = outside ? room * inv : 1.0f;  // outside: d > room >= 0
            m.qx = c.x + dx * scale, m.qy = c.y + dy * scale, m.qz = c.z + dz * scale;
            m.tx -= dx * inv * teleport, m.ty -= dy * inv * teleport, m.tz -= dz * inv * teleport;
            if constexpr (Friction) {
                rub(w, -dx * inv, -dy * inv, -dz * inv, outside ? d - room : 0.0f, m);
                // A rub along the tangent plane leaves the sphere by a hair: back onto it.
                const float ex = m.qx - c.x, ey = m.qy - c.y, ez = m.qz - c.z;
                const float e2 = ex * ex + ey * ey + ez * ez;
                const float back = e2 > room * room ? room / std::sqrt(e2) : 1.0f;
                m.qx = c.x + ex * back, m.qy = c.y + ey * back, m.qz = c.z + ez * back;
            }
            return (outside ? kHitSurface : 0u) | (teleport > 0.0f ? kTeleported : 0u);
        }
        return outside ? kHitSurface : 0u;
    } else if constexpr (Shape == BoundaryType::box) {
        const AxisRange rx = box_axis_range(w.b.box_min.x, w.b.box_max.x, r);
        const AxisRange ry = box_axis_range(w.b.box_min.y, w.b.box_max.y, r);
        const AxisRange rz = box_axis_range(w.b.box_min.z, w.b.box_max.z, r);
        if constexpr (Kill) {
            const bool outside =
                (m.qx < rx.lo) | (m.qx > rx.hi) | (m.qy < ry.lo) | (m.qy > ry.hi) | (m.qz < rz.lo) | (m.qz > rz.hi);
            return outside ? 1u : 0u;
        } else {
            const bool carried = (m.flags & kTeleported) != 0;
            const float bx = m.qx, by = m.qy, bz = m.qz;
            const std::uint32_t touched =
                clamp_axis(m.qx, m.tx, m.vx, carried, w.threshold, rx, kHitLow[0], kHitHigh[0]) |
                clamp_axis(m.qy, m.ty, m.vy, carried, w.threshold, ry, kHitLow[1], kHitHigh[1]) |
                clamp_axis(m.qz, m.tz, m.vz, carried, w.threshold, rz, kHitLow[2], kHitHigh[2]);
            if constexpr (Friction) {
                // Each wall touched rubs the motion along it, the x walls first;
                // a rub back towards where the particle came from must not take
                // it out through another wall (a corner).
                const float px = std::abs(m.qx - bx), py = std::abs(m.qy - by), pz = std::abs(m.qz - bz);
                rub_box(w, 0, px, m), rub_box(w, 1, py, m), rub_box(w, 2, pz, m);
                m.qx = lesser(greater(m.qx, rx.lo), rx.hi), m.qy = lesser(greater(m.qy, ry.lo), ry.hi);
                m.qz = lesser(greater(m.qz, rz.lo), rz.hi);
            }
            return touched;
        }
    } else {
        return 0u;
    }
}

// Only a kill boundary makes particles die between passes (the expired are
// removed by the broad phase before the first pass), so only then do the
// boundary passes read the flags: reading them keeps the loop from vectorising.

// ---------------------------------------------------------------- derive

// The velocity away from a wall after the substep, as for a pair
// (pair_constraints.hpp): closing faster than the threshold, it bounces with
// e; slower, it ends neither closing nor leaving faster than it came.
inline float off_wall(float before, float now, float e, float threshold) {
    return now < -threshold ? -e * now : lesser(greater(now, 0.0f), greater(before, 0.0f));
}

// One box axis: the velocity after touching its min side, its max side, or
// neither (wall bits in `touched`; no bool, which would keep the loop scalar).
// The max side is the min side seen with the axis turned round.
inline float box_axis_velocity(float before, float now, std::uint32_t touched, int axis, const Walls& w) {
    const float side = (touched & kHitHigh[axis]) != 0 ? -1.0f : 1.0f;
    const float away = side * off_wall(side * before, side * now, w.e, w.threshold);
    return (touched & (kHitLow[axis] | kHitHigh[axis])) != 0 ? away : now;
}

// The walls' restitution on the derived velocity (v*), from the velocity
// before the substep (b*), for a particle at q that touched the walls `touched`.
template <BoundaryType Shape>
inline void bounce(const Walls& w, std::uint32_t touched, float qx, float qy, float qz, float bx, float by, float bz,
                   float& vx, float& vy, float& vz) {
    if constexpr (Shape == BoundaryType::box) {
        vx = box_axis_velocity(bx, vx, touched, 0, w);
        vy = box_axis_velocity(by, vy, touched, 1, w);
        vz = box_axis_velocity(bz, vz, touched, 2, w);
    } else if constexpr (Shape == BoundaryType::plane || Shape == BoundaryType::sphere) {
        float nx = w.n.x, ny = w.n.y, nz = w.n.z;
        if constexpr (Shape == BoundaryType::sphere) {  // inward, at the particle
            const float dx = w.b.sphere_center.x - qx, dy = w.b.sphere_center.y - qy, dz = w.b.sphere_center.z - qz;
            const float d = std::sqrt(dx * dx + dy * dy + dz * dz);
            const float inv = d > 0.0f ? 1.0f / d : 0.0f;
            nx = dx * inv, ny = dy * inv, nz = dz * inv;
        }
        const float un = nx * vx + ny * vy + nz * vz;
        const float ub = nx * bx + ny * by + nz * bz;
        const float change = (touched & kWallBits) != 0 ? off_wall(ub, un, w.e, w.threshold) - un : 0.0f;
        vx += nx * change, vy += ny * change, vz += nz * change;
    }
}

struct DeriveOut {
    std::uint32_t hits = 0;
    float d2 = 0.0f, s2 = 0.0f;
    float lo[3] = {kInf, kInf, kInf}, hi[3] = {-kInf, -kInf, -kInf};
};

#define MOTE_KERNEL_FILE "contact_kernels.inl"
#include "kernel_variants.inl"

// The kernel for this CPU's instruction set.
#if MOTE_HAS_AVX2_KERNELS
#define MOTE_PICK(name, ...) (simd() == Simd::avx2 ? &name##_avx2<__VA_ARGS__> : &name##_sse2<__VA_ARGS__>)
#else
#define MOTE_PICK(name, ...) (&name##_sse2<__VA_ARGS__>)
#endif

Walls walls_of(const BoundaryPass& pass, float h) {
    Walls w;
    if (pass.boundary != nullptr) {
        w.b = *pass.boundary;
        w.n = plane_unit_normal(w.b);
        w.e = w.b.restitution;
    }
    w.threshold = pass.restitution_threshold;
    w.mu_s = pass.static_friction, w.mu_d = pass.dynamic_friction;
    w.h = h;
    return w;
}

// Calls f(shape, kill, friction) with the pass's boundary as compile-time
// values (friction only where it contains).
template <class F>
void with_boundary(const BoundaryPass& pass, F&& f) {
    const BoundaryType shape = pass.boundary != nullptr ? pass.boundary->type : BoundaryType::none;
    const bool kill = pass.boundary != nullptr && pass.boundary->effect == BoundaryEffect::kill;
    const bool friction = pass.static_friction > 0.0f;
    using Shape = BoundaryType;
    const auto effect = [&](auto shape_constant) {
        if (kill) return f(shape_constant, std::true_type{}, std::false_type{});
        if (friction) return f(shape_constant, std::false_type{}, std::true_type{});
        return f(shape_constant, std::false_type{}, std::false_type{});
    };
    switch (shape) {
        case Shape::none: f(std::integral_constant<Shape, Shape::none>{}, std::false_type{}, std::false_type{}); return;
        case Shape::plane: effect(std::integral_constant<Shape, Shape::plane>{}); return;
        case Shape::sphere: effect(std::integral_constant<Shape, Shape::sphere>{}); return;
        case Shape::box: effect(std::integral_constant<Shape, Shape::box>{}); return;
    }
}

}  // namespace

PredictResult predict(CollisionParticles& p, std::uint8_t* dead, std::uint32_t* hits, const PredictPass& pass,
                      TaskSystem& tasks) {
    using Fn = void (*)(CollisionParticles&, std::uint8_t*, std::uint32_t*, const PredictPass&, std::uint32_t,
                        std::uint32_t, PredictOut&);
    const Fn fn = with_bools(
        [](auto first, auto ages, auto lifetime_column, auto radius_column, auto anchored) -> Fn {
            constexpr bool First = decltype(first)::value;
            return MOTE_PICK(predict_range, First, First && decltype(ages)::value, decltype(lifetime_column)::value,
                             decltype(radius_column)::value, decltype(anchored)::value);
        },
        pass.first, pass.ages, pass.lifetime.data != nullptr, p.radius.data != nullptr, pass.anchor[0] != nullptr);
    thread_local std::vector<PredictOut> outs;  // reused: no allocation per substep once warm
    run_ranges(p.count, tasks, outs, [&](std::uint32_t begin, std::uint32_t end, PredictOut& out) {
        fn(p, dead, hits, pass, begin, end, out);
    });
    PredictResult r;
    r.bounds = {vec3{kInf}, vec3{-kInf}};
    r.max_radius = p.radius.constant;
    for (const PredictOut& o : outs) {
        r.expired += o.expired;
        r.bounds.min = glm::min(r.bounds.min, vec3{o.lo[0], o.lo[1], o.lo[2]});
        r.bounds.max = glm::max(r.bounds.max, vec3{o.hi[0], o.hi[1], o.hi[2]});
        if (p.radius.data != nullptr) r.max_radius = greater(r.max_radius, o.max_radius);
        r.max_displacement2 = greater(r.max_displacement2, o.displacement2);
        r.max_speed2 = greater(r.max_speed2, o.speed2);
    }
    if (p.radius.data != nullptr && outs.empty()) r.max_radius = 0.0f;
    return r;
}

std::uint32_t project_boundary(CollisionParticles& p, std::uint8_t* dead, std::uint32_t* hits, const BoundaryPass& pass,
                               TaskSystem& tasks) {
    if (pass.boundary == nullptr || pass.boundary->type == BoundaryType::none) return 0;
    using Fn = void (*)(CollisionParticles&, std::uint8_t*, std::uint32_t*, const Walls&, std::uint32_t, std::uint32_t,
                        std::uint32_t&);
    Fn fn = nullptr;
    with_boundary(pass, [&](auto shape, auto kill, auto friction) {
        constexpr BoundaryType Shape = decltype(shape)::value;
        constexpr bool Kill = decltype(kill)::value, Friction = decltype(friction)::value;
        fn = p.radius.data != nullptr ? MOTE_PICK(project_range, Shape, Kill, Friction, true)
                                      : MOTE_PICK(project_range, Shape, Kill, Friction, false);
    });
    const Walls w = walls_of(pass, p.dt);
    thread_local std::vector<std::uint32_t> outs;
    run_ranges(p.count, tasks, outs, [&](std::uint32_t begin, std::uint32_t end, std::uint32_t& out) {
        fn(p, dead, hits, w, begin, end, out);
    });
    std::uint32_t touched = 0;
    for (std::uint32_t c : outs) touched += c;
    return touched;
}

DeriveResult derive(CollisionParticles& p, std::uint8_t* dead, std::uint32_t* hits, const DerivePass& pass,
                    TaskSystem& tasks) {
    using Fn = void (*)(CollisionParticles&, std::uint8_t*, std::uint32_t*, const Walls&, vec3, std::uint32_t,
                        std::uint32_t, DeriveOut&);
    Fn fn = nullptr;
    with_boundary(pass.boundary, [&](auto shape, auto kill, auto friction) {
        fn = with_bools(
            [](auto radius_column, auto measure) -> Fn {
                return MOTE_PICK(derive_range, decltype(shape)::value, decltype(kill)::value, decltype(friction)::value,
                                 decltype(radius_column)::value, decltype(measure)::value);
            },
            p.radius.data != nullptr, pass.measure);
    });
    const Walls w = walls_of(pass.boundary, p.dt);
    thread_local std::vector<DeriveOut> outs;
    run_ranges(p.count, tasks, outs, [&](std::uint32_t begin, std::uint32_t end, DeriveOut& out) {
        fn(p, dead, hits, w, pass.origin, begin, end, out);
    });
    DeriveResult r;
    r.extent.box = {vec3{kInf}, vec3{-kInf}};
    for (const DeriveOut& o : outs) {
        r.boundary_hits += o.hits;
        r.extent.max_distance2 = greater(r.extent.max_distance2, o.d2);
        r.extent.max_speed2 = greater(r.extent.max_speed2, o.s2);
        r.extent.box.min = glm::min(r.extent.box.min, vec3{o.lo[0], o.lo[1], o.lo[2]});
        r.extent.box.max = glm::max(r.extent.box.max, vec3{o.hi[0], o.hi[1], o.hi[2]});
    }
    return r;
}

}  // namespace mote::detail
