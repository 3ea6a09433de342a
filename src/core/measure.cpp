#include "measure.hpp"

#include <algorithm>
#include <limits>

namespace mote::detail {

Extent measure(const ParticlePool& pool, vec3 origin, bool exact_box) {
    Extent e;
    const std::uint32_t n = pool.size;
    const float* x = pool.x.data();
    const float* y = pool.y.data();
    const float* z = pool.z.data();
    float d2 = 0.0f, s2 = 0.0f;
    for (std::uint32_t i = 0; i < n; ++i) {
        const float dx = x[i] - origin.x, dy = y[i] - origin.y, dz = z[i] - origin.z;
        d2 = std::max(d2, dx * dx + dy * dy + dz * dz);
    }
    for (std::uint32_t i = 0; i < n; ++i) {
        s2 = std::max(s2, pool.vx[i] * pool.vx[i] + pool.vy[i] * pool.vy[i] + pool.vz[i] * pool.vz[i]);
    }
    e.max_distance2 = d2;
    e.max_speed2 = s2;
    constexpr float inf = std::numeric_limits<float>::infinity();
    e.box = {vec3{inf}, vec3{-inf}};
    if (exact_box) {
        float lo[3] = {inf, inf, inf}, hi[3] = {-inf, -inf, -inf};
        const float* axes[3] = {x, y, z};
        for (int a = 0; a < 3; ++a) {
            const float* p = axes[a];
            float l = inf, h = -inf;
            for (std::uint32_t i = 0; i < n; ++i) {
                l = std::min(l, p[i]);
                h = std::max(h, p[i]);
            }
            lo[a] = l, hi[a] = h;
        }
        e.box = {{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}};
    }
    return e;
}

Aabb transform_box(const Aabb& box, const Transform& t) {
    if (box.min.x > box.max.x) return box;
    // Arvo's method: each world axis takes the extreme of every rotated axis.
    const glm::mat3 r = glm::mat3_cast(t.orientation);
    vec3 lo = t.position, hi = t.position;
    for (int col = 0; col < 3; ++col) {
        for (int row = 0; row < 3; ++row) {
            const float a = r[col][row] * box.min[col];
            const float b = r[col][row] * box.max[col];
            lo[row] += std::min(a, b);
            hi[row] += std::max(a, b);
        }
    }
    return {lo, hi};
}

Aabb intersect(const Aabb& a, const Aabb& b) { return {glm::max(a.min, b.min), glm::min(a.max, b.max)}; }

}  // namespace mote::detail
