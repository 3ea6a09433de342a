#include "measure.hpp"

#include <algorithm>
#include <limits>

namespace mote::detail {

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
