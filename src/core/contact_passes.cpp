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

#include "boundary_shapes.hpp"
#include "dispatch.hpp"
#include "mote/tasks.hpp"

namespace mote::detail {
namespace {

constexpr std::uint32_t kRange = 1u << 14;  // particles per range: fixed, whatever the thread count
constexpr float kInf = std::numeric_limits<float>::infinity();

// Walls a particle touched in the substep, one bit each.
constexpr std::uint8_t kHitLow[3] = {1, 2, 4};   // box: the min side of x, y, z
constexpr std::uint8_t kHitHigh[3] = {8, 16, 32};
constexpr std::uint8_t kHitSurface = 1;         // plane, sphere

template <class Out, class Fn>
void run_ranges(std::uint32_t n, TaskSystem& tasks, std::vector<Out>& outs, Fn&& fn) {
    const std::uint32_t ranges = (n + kRange - 1) / kRange;
    outs.assign(ranges, Out{});
    Out* results = outs.data();
    tasks.for_each_range(ranges, [&, results](std::uint32_t r, std::uint32_t) {
        fn(r * kRange, std::min(n, (r + 1) * kRange), results[r]);
    });
}

// ---------------------------------------------------------------- predict

struct PredictOut {
    std::uint32_t expired = 0;
    float lo[3] = {kInf, kInf, kInf}, hi[3] = {-kInf, -kInf, -kInf};
    float max_radius = 0.0f, displacement2 = 0.0f;
};

template <bool First, bool Ages, bool LifetimeColumn, bool RadiusColumn, bool Anchored>
void predict_range(CollisionParticles& p, std::uint8_t* __restrict dead, std::uint8_t* __restrict hits,
                   const PredictPass& u, std::uint32_t begin, std::uint32_t end, PredictOut& out) {
    float* __restrict x = p.x;
    float* __restrict y = p.y;
    float* __restrict z = p.z;
    float* __restrict vx = p.vx;
    float* __restrict vy = p.vy;
    float* __restrict vz = p.vz;
    float* __restrict mx = p.mx;
    float* __restrict my = p.my;
    float* __restrict mz = p.mz;
    const float* __restrict birth = u.birth_time;
    const float* __restrict lifetime = u.lifetime.data;
    const float* __restrict radius = p.radius.data;
    const float* __restrict ax = u.anchor[0];
    const float* __restrict ay = u.anchor[1];
    const float* __restrict az = u.anchor[2];
    const float h = p.dt, now = u.now, life_constant = u.lifetime.constant;
    const float dvx = u.acceleration.x * h, dvy = u.acceleration.y * h, dvz = u.acceleration.z * h;
    std::uint32_t expired = 0;
    float lox = kInf, loy = kInf, loz = kInf, hix = -kInf, hiy = -kInf, hiz = -kInf;
    float max_radius = 0.0f, displacement2 = 0.0f;
#pragma omp simd reduction(+ : expired) reduction(min : lox, loy, loz) reduction(max : hix, hiy, hiz, max_radius, displacement2)
    for (std::uint32_t i = begin; i < end; ++i) {
        const float qx = x[i], qy = y[i], qz = z[i];
        mx[i] = 0.0f, my[i] = 0.0f, mz[i] = 0.0f;
        const float ux = vx[i] + dvx, uy = vy[i] + dvy, uz = vz[i] + dvz;
        const float nx = qx + ux * h, ny = qy + uy * h, nz = qz + uz * h;
        x[i] = nx, y[i] = ny, z[i] = nz;
        vx[i] = ux, vy[i] = uy, vz[i] = uz;
        hits[i] = 0;
        bool live = true;
        if constexpr (First) {
            std::uint32_t gone = 0;
            if constexpr (Ages) {
                const float life = LifetimeColumn ? lifetime[i] : life_constant;
                gone = static_cast<std::uint32_t>(now - birth[i] >= life);
                expired += gone;
            }
            dead[i] = static_cast<std::uint8_t>(gone);
            live = gone == 0;
        } else {
            live = dead[i] == 0;
        }
        lox = std::min(lox, live ? nx : kInf), loy = std::min(loy, live ? ny : kInf), loz = std::min(loz, live ? nz : kInf);
        hix = std::max(hix, live ? nx : -kInf), hiy = std::max(hiy, live ? ny : -kInf), hiz = std::max(hiz, live ? nz : -kInf);
        if constexpr (RadiusColumn) max_radius = std::max(max_radius, live ? radius[i] : 0.0f);
        if constexpr (Anchored) {
            const float ex = nx - ax[i], ey = ny - ay[i], ez = nz - az[i];
            displacement2 = std::max(displacement2, live ? ex * ex + ey * ey + ez * ez : 0.0f);
        }
    }
    out.expired = expired;
    out.lo[0] = lox, out.lo[1] = loy, out.lo[2] = loz, out.hi[0] = hix, out.hi[1] = hiy, out.hi[2] = hiz;
    out.max_radius = max_radius, out.displacement2 = displacement2;
}

// ---------------------------------------------------------------- the boundary as positions

// Geometry fixed for a pass, and one particle's state as the boundary sees it.
struct Walls {
    Boundary b;
    vec3 n{0.0f, 1.0f, 0.0f};  // plane
    float e = 0.0f, threshold = 0.0f, dt = 0.0f;
};

struct Body {
    float q[3], m[3], v[3];  // position, the contacts' motion, velocity before the substep
    std::uint8_t hit;
};

// Puts the centre back by `depth` along the inward normal n; the push is motion.
inline void push_inside(Body& s, float nx, float ny, float nz, float depth) {
    s.q[0] += nx * depth, s.q[1] += ny * depth, s.q[2] += nz * depth;
    s.m[0] += nx * depth, s.m[1] += ny * depth, s.m[2] += nz * depth;
}

// Returns whether the centre was outside; for contain boundaries, moves it in.
template <BoundaryType Shape, bool Kill>
inline bool project(const Walls& w, float r, Body& s) {
    if constexpr (Shape == BoundaryType::plane) {
        const float c = plane_clearance(w.n, w.b.plane_distance, s.q[0], s.q[1], s.q[2], r);
        const bool outside = c < 0.0f;
        if constexpr (!Kill) {
            push_inside(s, w.n.x, w.n.y, w.n.z, outside ? -c : 0.0f);
            s.hit |= outside ? kHitSurface : 0;
        }
        return outside;
    } else if constexpr (Shape == BoundaryType::sphere) {
        const float room = sphere_room(w.b, r);
        const float dx = s.q[0] - w.b.sphere_center.x, dy = s.q[1] - w.b.sphere_center.y, dz = s.q[2] - w.b.sphere_center.z;
        const float dd = dx * dx + dy * dy + dz * dz;
        const bool outside = dd > room * room;
        if constexpr (!Kill) {
            const float d = std::sqrt(dd);
            const float inv = d > 0.0f ? 1.0f / d : 0.0f;
            push_inside(s, -dx * inv, -dy * inv, -dz * inv, outside ? d - room : 0.0f);
            s.hit |= outside ? kHitSurface : 0;
        }
        return outside;
    } else if constexpr (Shape == BoundaryType::box) {
        const vec3& lo = w.b.box_min;
        const vec3& hi = w.b.box_max;
        bool outside = false;
        for (int a = 0; a < 3; ++a) {
            const AxisRange range = box_axis_range(lo[a], hi[a], r);
            const bool below = s.q[a] < range.lo, above = s.q[a] > range.hi;
            outside |= below | above;
            if constexpr (!Kill) {
                const float depth = below ? range.lo - s.q[a] : (above ? s.q[a] - range.hi : 0.0f);
                s.q[a] = below ? range.lo : (above ? range.hi : s.q[a]);
                s.m[a] += below ? depth : (above ? -depth : 0.0f);
                s.hit |= below ? kHitLow[a] : 0;
                s.hit |= above ? kHitHigh[a] : 0;
            }
        }
        return outside;
    } else {
        return false;
    }
}

inline float radius_of(const CollisionParticles& p, bool column, std::uint32_t i) {
    return column ? p.radius.data[i] : p.radius.constant;
}

template <BoundaryType Shape, bool Kill, bool RadiusColumn>
void project_range(CollisionParticles& p, std::uint8_t* __restrict dead, std::uint8_t* __restrict hits, const Walls& w,
                   std::uint32_t begin, std::uint32_t end, std::uint32_t& out) {
    std::uint32_t count = 0;
#pragma omp simd reduction(+ : count)
    for (std::uint32_t i = begin; i < end; ++i) {
        const bool live = dead[i] == 0;
        Body s{{p.x[i], p.y[i], p.z[i]}, {p.mx[i], p.my[i], p.mz[i]}, {p.vx[i], p.vy[i], p.vz[i]}, hits[i]};
        const bool outside = project<Shape, Kill>(w, radius_of(p, RadiusColumn, i), s);
        count += static_cast<std::uint32_t>(live & outside);
        if constexpr (Kill) {
            dead[i] = static_cast<std::uint8_t>(dead[i] | (live & outside));
        } else {
            p.x[i] = live ? s.q[0] : p.x[i], p.y[i] = live ? s.q[1] : p.y[i], p.z[i] = live ? s.q[2] : p.z[i];
            p.mx[i] = live ? s.m[0] : p.mx[i], p.my[i] = live ? s.m[1] : p.my[i], p.mz[i] = live ? s.m[2] : p.mz[i];
            hits[i] = live ? s.hit : hits[i];
        }
    }
    out = count;
}

// ---------------------------------------------------------------- derive

// The velocity away from a wall after the substep, as for a pair
// (pair_constraints.hpp): a hit closing faster than the threshold bounces with
// e (from the faster of the velocity it came in with and its motion now); a
// slower one ends neither closing nor leaving faster than it came.
inline float off_wall(float before, float now, float e, float threshold) {
    const float closing = std::min(before, now);
    return closing < -threshold ? -e * closing : std::min(std::max(now, 0.0f), std::max(before, 0.0f));
}

template <BoundaryType Shape>
inline void bounce(const Walls& w, const float* before, const Body& s, float* v) {
    if constexpr (Shape == BoundaryType::box) {
        for (int a = 0; a < 3; ++a) {
            const bool low = (s.hit & kHitLow[a]) != 0, high = (s.hit & kHitHigh[a]) != 0;
            const float up = off_wall(before[a], v[a], w.e, w.threshold);
            const float down = -off_wall(-before[a], -v[a], w.e, w.threshold);
            v[a] = low ? up : (high ? down : v[a]);
        }
    } else if constexpr (Shape == BoundaryType::plane || Shape == BoundaryType::sphere) {
        float nx = w.n.x, ny = w.n.y, nz = w.n.z;
        if constexpr (Shape == BoundaryType::sphere) {
            const float dx = w.b.sphere_center.x - s.q[0], dy = w.b.sphere_center.y - s.q[1], dz = w.b.sphere_center.z - s.q[2];
            const float d = std::sqrt(dx * dx + dy * dy + dz * dz);
            const float inv = d > 0.0f ? 1.0f / d : 0.0f;
            nx = dx * inv, ny = dy * inv, nz = dz * inv;
        }
        const float un = nx * v[0] + ny * v[1] + nz * v[2];
        const float ub = nx * before[0] + ny * before[1] + nz * before[2];
        const float change = (s.hit & kHitSurface) != 0 ? off_wall(ub, un, w.e, w.threshold) - un : 0.0f;
        v[0] += nx * change, v[1] += ny * change, v[2] += nz * change;
    }
}

struct DeriveOut {
    std::uint32_t hits = 0;
    float d2 = 0.0f, s2 = 0.0f;
    float lo[3] = {kInf, kInf, kInf}, hi[3] = {-kInf, -kInf, -kInf};
};

template <BoundaryType Shape, bool Kill, bool RadiusColumn, bool Measure>
void derive_range(CollisionParticles& p, std::uint8_t* __restrict dead, std::uint8_t* __restrict hits, const Walls& w,
                  vec3 origin, std::uint32_t begin, std::uint32_t end, DeriveOut& out) {
    const float inverse_dt = p.dt > 0.0f ? 1.0f / p.dt : 0.0f;
    std::uint32_t touched = 0;
    float d2 = 0.0f, s2 = 0.0f;
    float lox = kInf, loy = kInf, loz = kInf, hix = -kInf, hiy = -kInf, hiz = -kInf;
#pragma omp simd reduction(+ : touched) reduction(max : d2, s2, hix, hiy, hiz) reduction(min : lox, loy, loz)
    for (std::uint32_t i = begin; i < end; ++i) {
        Body s{{p.x[i], p.y[i], p.z[i]}, {p.mx[i], p.my[i], p.mz[i]}, {p.vx[i], p.vy[i], p.vz[i]}, hits[i]};
        const bool outside = project<Shape, Kill>(w, radius_of(p, RadiusColumn, i), s);
        bool live = dead[i] == 0;
        if constexpr (Kill) {
            dead[i] = static_cast<std::uint8_t>(dead[i] | (live & outside));
            touched += static_cast<std::uint32_t>(live & outside);
            live = live & !outside;
        } else {
            touched += static_cast<std::uint32_t>(live & (s.hit != 0));
        }
        float v[3] = {s.v[0] + s.m[0] * inverse_dt, s.v[1] + s.m[1] * inverse_dt, s.v[2] + s.m[2] * inverse_dt};
        if constexpr (!Kill) bounce<Shape>(w, s.v, s, v);
        p.x[i] = live ? s.q[0] : p.x[i], p.y[i] = live ? s.q[1] : p.y[i], p.z[i] = live ? s.q[2] : p.z[i];
        p.vx[i] = live ? v[0] : p.vx[i], p.vy[i] = live ? v[1] : p.vy[i], p.vz[i] = live ? v[2] : p.vz[i];
        hits[i] = live ? s.hit : hits[i];
        if constexpr (Measure) {
            const float ox = s.q[0] - origin.x, oy = s.q[1] - origin.y, oz = s.q[2] - origin.z;
            d2 = std::max(d2, live ? ox * ox + oy * oy + oz * oz : 0.0f);
            s2 = std::max(s2, live ? v[0] * v[0] + v[1] * v[1] + v[2] * v[2] : 0.0f);
            lox = std::min(lox, live ? s.q[0] : kInf), loy = std::min(loy, live ? s.q[1] : kInf),
            loz = std::min(loz, live ? s.q[2] : kInf);
            hix = std::max(hix, live ? s.q[0] : -kInf), hiy = std::max(hiy, live ? s.q[1] : -kInf),
            hiz = std::max(hiz, live ? s.q[2] : -kInf);
        }
    }
    out.hits = touched, out.d2 = d2, out.s2 = s2;
    out.lo[0] = lox, out.lo[1] = loy, out.lo[2] = loz, out.hi[0] = hix, out.hi[1] = hiy, out.hi[2] = hiz;
}

Walls walls_of(const BoundaryPass& pass, float dt) {
    Walls w;
    if (pass.boundary != nullptr) {
        w.b = *pass.boundary;
        w.n = plane_unit_normal(w.b);
        w.e = w.b.restitution;
    }
    w.threshold = pass.restitution_threshold;
    w.dt = dt;
    return w;
}

// Calls f(shape, kill) with the pass's boundary as compile-time values.
template <class F>
void with_boundary(const BoundaryPass& pass, F&& f) {
    const BoundaryType shape = pass.boundary != nullptr ? pass.boundary->type : BoundaryType::none;
    const bool kill = pass.boundary != nullptr && pass.boundary->effect == BoundaryEffect::kill;
    using Shape = BoundaryType;
    switch (shape) {
        case Shape::none: f(std::integral_constant<Shape, Shape::none>{}, std::false_type{}); return;
        case Shape::plane:
            kill ? f(std::integral_constant<Shape, Shape::plane>{}, std::true_type{})
                 : f(std::integral_constant<Shape, Shape::plane>{}, std::false_type{});
            return;
        case Shape::sphere:
            kill ? f(std::integral_constant<Shape, Shape::sphere>{}, std::true_type{})
                 : f(std::integral_constant<Shape, Shape::sphere>{}, std::false_type{});
            return;
        case Shape::box:
            kill ? f(std::integral_constant<Shape, Shape::box>{}, std::true_type{})
                 : f(std::integral_constant<Shape, Shape::box>{}, std::false_type{});
            return;
    }
}

}  // namespace

PredictResult predict(CollisionParticles& p, std::uint8_t* dead, std::uint8_t* hits, const PredictPass& pass,
                      TaskSystem& tasks) {
    using Fn = void (*)(CollisionParticles&, std::uint8_t*, std::uint8_t*, const PredictPass&, std::uint32_t,
                        std::uint32_t, PredictOut&);
    const Fn fn = with_bools(
        [](auto first, auto ages, auto lifetime_column, auto radius_column, auto anchored) -> Fn {
            constexpr bool First = decltype(first)::value;
            return &predict_range<First, First && decltype(ages)::value, decltype(lifetime_column)::value,
                                  decltype(radius_column)::value, decltype(anchored)::value>;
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
        if (p.radius.data != nullptr) r.max_radius = std::max(r.max_radius, o.max_radius);
        r.max_displacement2 = std::max(r.max_displacement2, o.displacement2);
    }
    if (p.radius.data != nullptr && outs.empty()) r.max_radius = 0.0f;
    return r;
}

std::uint32_t project_boundary(CollisionParticles& p, std::uint8_t* dead, std::uint8_t* hits, const BoundaryPass& pass,
                               TaskSystem& tasks) {
    if (pass.boundary == nullptr || pass.boundary->type == BoundaryType::none) return 0;
    using Fn = void (*)(CollisionParticles&, std::uint8_t*, std::uint8_t*, const Walls&, std::uint32_t, std::uint32_t,
                        std::uint32_t&);
    Fn fn = nullptr;
    with_boundary(pass, [&](auto shape, auto kill) {
        constexpr BoundaryType Shape = decltype(shape)::value;
        constexpr bool Kill = decltype(kill)::value;
        fn = p.radius.data != nullptr ? &project_range<Shape, Kill, true> : &project_range<Shape, Kill, false>;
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

DeriveResult derive(CollisionParticles& p, std::uint8_t* dead, std::uint8_t* hits, const DerivePass& pass,
                    TaskSystem& tasks) {
    using Fn = void (*)(CollisionParticles&, std::uint8_t*, std::uint8_t*, const Walls&, vec3, std::uint32_t,
                        std::uint32_t, DeriveOut&);
    Fn fn = nullptr;
    with_boundary(pass.boundary, [&](auto shape, auto kill) {
        fn = with_bools(
            [](auto radius_column, auto measure) -> Fn {
                return &derive_range<decltype(shape)::value, decltype(kill)::value, decltype(radius_column)::value,
                                     decltype(measure)::value>;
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
        r.extent.max_distance2 = std::max(r.extent.max_distance2, o.d2);
        r.extent.max_speed2 = std::max(r.extent.max_speed2, o.s2);
        r.extent.box.min = glm::min(r.extent.box.min, vec3{o.lo[0], o.lo[1], o.lo[2]});
        r.extent.box.max = glm::max(r.extent.box.max, vec3{o.hi[0], o.hi[1], o.hi[2]});
    }
    return r;
}

}  // namespace mote::detail
