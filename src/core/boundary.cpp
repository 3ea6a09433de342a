// Boundaries (thesis 5.3.1). A particle that crossed the surface while moving
// into it has its normal velocity reflected and scaled by the restitution,
// and its penetration mirrored back inside scaled the same way: for a bounce
// inside one update this is where the particle would have been had it bounced
// at the surface, so a restitution of 1 neither gains nor loses energy, where
// a plain projection onto the surface would lift the particle and add energy
// at every bounce. Hits slower than the world's restitution threshold do not
// bounce, so resting particles settle. A particle outside but already moving away is only put
// back on the surface. The particle's collider radius counts.

#include <algorithm>
#include <cmath>

#include "kernels.hpp"

namespace mote::detail {
namespace {


// Resolves one axis of a box: the side crossed, if any.
inline bool contain_axis(float& p, float& v, float lo, float hi, float restitution, float threshold) {
    if (p < lo) {
        const float depth = std::min(lo - p, hi - lo);
        if (v < 0.0f) {
            const float e = -v < threshold ? 0.0f : restitution;
            v = -e * v;
            p = lo + e * depth;
        } else {
            p = lo;
        }
        return true;
    }
    if (p > hi) {
        const float depth = std::min(p - hi, hi - lo);
        if (v > 0.0f) {
            const float e = v < threshold ? 0.0f : restitution;
            v = -e * v;
            p = hi - e * depth;
        } else {
            p = hi;
        }
        return true;
    }
    return false;
}

std::uint32_t box(ParticlePool& pool, const Boundary& b, ColumnRef radius, float threshold, std::span<std::uint8_t> dead) {
    const float e = b.restitution;
    const bool kill = b.effect == BoundaryEffect::kill;
    std::uint32_t hits = 0;
    for (std::uint32_t i = 0; i < pool.size; ++i) {
        if (dead[i]) continue;
        const float r = radius[i];
        const vec3 lo = b.box_min + r;
        const vec3 hi = glm::max(b.box_max - r, lo);
        if (kill) {
            const bool out = pool.x[i] < lo.x || pool.x[i] > hi.x || pool.y[i] < lo.y || pool.y[i] > hi.y ||
                             pool.z[i] < lo.z || pool.z[i] > hi.z;
            dead[i] = out;
            hits += out;
            continue;
        }
        bool hit = contain_axis(pool.x[i], pool.vx[i], lo.x, hi.x, e, threshold);
        hit |= contain_axis(pool.y[i], pool.vy[i], lo.y, hi.y, e, threshold);
        hit |= contain_axis(pool.z[i], pool.vz[i], lo.z, hi.z, e, threshold);
        hits += hit;
    }
    return hits;
}

std::uint32_t plane(ParticlePool& pool, const Boundary& b, ColumnRef radius, float threshold, std::span<std::uint8_t> dead) {
    const float length = glm::length(b.plane_normal);
    const vec3 n = length > 0.0f ? b.plane_normal / length : vec3{0.0f, 1.0f, 0.0f};
    const float restitution = b.restitution;
    const bool kill = b.effect == BoundaryEffect::kill;
    std::uint32_t hits = 0;
    for (std::uint32_t i = 0; i < pool.size; ++i) {
        if (dead[i]) continue;
        const float s = n.x * pool.x[i] + n.y * pool.y[i] + n.z * pool.z[i] - (b.plane_distance + radius[i]);
        if (s >= 0.0f) continue;
        ++hits;
        if (kill) {
            dead[i] = 1;
            continue;
        }
        const float vn = n.x * pool.vx[i] + n.y * pool.vy[i] + n.z * pool.vz[i];
        const float e = -vn < threshold ? 0.0f : restitution;
        const float push = vn < 0.0f ? -(1.0f + e) * s : -s;
        pool.x[i] += push * n.x;
        pool.y[i] += push * n.y;
        pool.z[i] += push * n.z;
        if (vn < 0.0f) {
            const float dv = -(1.0f + e) * vn;
            pool.vx[i] += dv * n.x;
            pool.vy[i] += dv * n.y;
            pool.vz[i] += dv * n.z;
        }
    }
    return hits;
}

std::uint32_t sphere(ParticlePool& pool, const Boundary& b, ColumnRef radius, float threshold, std::span<std::uint8_t> dead) {
    const vec3 c = b.sphere_center;
    const float restitution = b.restitution;
    const bool kill = b.effect == BoundaryEffect::kill;
    std::uint32_t hits = 0;
    for (std::uint32_t i = 0; i < pool.size; ++i) {
        if (dead[i]) continue;
        const float inside = std::max(0.0f, b.sphere_radius - radius[i]);
        const float dx = pool.x[i] - c.x, dy = pool.y[i] - c.y, dz = pool.z[i] - c.z;
        const float d2 = dx * dx + dy * dy + dz * dz;
        if (d2 <= inside * inside) continue;  // compare squared: no root for the particles inside
        ++hits;
        if (kill) {
            dead[i] = 1;
            continue;
        }
        const float d = std::sqrt(d2);
        const vec3 n{-dx / d, -dy / d, -dz / d};  // inward
        const float depth = d - inside;
        const float vn = n.x * pool.vx[i] + n.y * pool.vy[i] + n.z * pool.vz[i];
        const float e = -vn < threshold ? 0.0f : restitution;
        // Mirror the penetration but never past the centre.
        const float target = vn < 0.0f ? inside - std::min(e * depth, inside) : inside;
        const float scale = target / d;
        pool.x[i] = c.x + dx * scale;
        pool.y[i] = c.y + dy * scale;
        pool.z[i] = c.z + dz * scale;
        if (vn < 0.0f) {
            const float dv = -(1.0f + e) * vn;
            pool.vx[i] += dv * n.x;
            pool.vy[i] += dv * n.y;
            pool.vz[i] += dv * n.z;
        }
    }
    return hits;
}

}  // namespace

std::uint32_t apply_boundary(ParticlePool& pool, const Boundary& boundary, ColumnRef radius,
                             float restitution_threshold, std::span<std::uint8_t> dead) {
    switch (boundary.type) {
        case BoundaryType::none: return 0;
        case BoundaryType::plane: return plane(pool, boundary, radius, restitution_threshold, dead);
        case BoundaryType::sphere: return sphere(pool, boundary, radius, restitution_threshold, dead);
        case BoundaryType::box: return box(pool, boundary, radius, restitution_threshold, dead);
    }
    return 0;
}

}  // namespace mote::detail
