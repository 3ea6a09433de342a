#include "mote/render/culling.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

#include "mote/render/render_mesh.hpp"

namespace mote::render {
namespace {

float curve_peak(const Curve& curve) {
    if (curve.keys.empty()) return 1.0f;
    float peak = 0.0f;
    for (const CurveKey& k : curve.keys) peak = std::max(peak, k.value);
    return peak;
}

float largest_radius(const EmitterDesc* emitter) {
    if (emitter == nullptr || emitter->physics.collider.type != ColliderType::sphere) return 0.0f;
    const FloatValue& r = emitter->physics.collider.radius;
    return r.highest();
}

}  // namespace

Frustum Frustum::of(const glm::mat4& m) {
    const glm::vec4 row0{m[0][0], m[1][0], m[2][0], m[3][0]};
    const glm::vec4 row1{m[0][1], m[1][1], m[2][1], m[3][1]};
    const glm::vec4 row2{m[0][2], m[1][2], m[2][2], m[3][2]};
    const glm::vec4 row3{m[0][3], m[1][3], m[2][3], m[3][3]};
    Frustum f;
    f.planes = {row3 + row0, row3 - row0, row3 + row1, row3 - row1, row3 + row2, row3 - row2};
    return f;
}

bool Frustum::intersects(const Aabb& box) const {
    for (const glm::vec4& p : planes) {
        // The box's corner furthest along the plane's normal.
        const vec3 far{p.x >= 0.0f ? box.max.x : box.min.x, p.y >= 0.0f ? box.max.y : box.min.y,
                       p.z >= 0.0f ? box.max.z : box.min.z};
        if (p.x * far.x + p.y * far.y + p.z * far.z + p.w < 0.0f) return false;
    }
    return true;
}

float drawn_reach(const RenderDesc& look, const EmitterDesc* emitter, float max_speed) {
    const SizeDesc& s = look.size;
    // Each axis at its curve's peak (the peaks may fall at different ages: an
    // overestimate, never an under one), by speed at its peak, and the
    // largest size multiplier a particle can draw.
    const vec3 axes =
        s.scale * vec3{curve_peak(s.over_lifetime_x), curve_peak(s.over_lifetime_y), curve_peak(s.over_lifetime_z)};
    float size = std::max({axes.x, axes.y, axes.z}) * curve_peak(s.over_lifetime) * curve_peak(s.by_speed);
    if (emitter != nullptr && emitter->instantiation.size.enabled) {
        size *= std::max(emitter->instantiation.size.value.highest(), 0.0f);
    }
    // A user mesh not fitted to a unit keeps the file's size (metres at scale 1).
    const MeshDesc& mesh = look.mesh;
    if (look.shape == ParticleShape::mesh && !mesh.fit_to_unit && mesh.geometry != nullptr) {
        const Aabb& b = mesh.geometry->bounds();
        const vec3 far = glm::max(glm::abs(b.min), glm::abs(b.max));
        size *= 2.0f * std::max({far.x, far.y, far.z});
    }
    const float radius = largest_radius(emitter);
    if (look.size.by_collider && radius > 0.0f) size *= 2.0f * radius;
    // Half the diagonal of a cube of that size covers every rotation of a mesh.
    float reach = 0.5f * size * std::sqrt(3.0f);
    if (look.orientation.mode == Orientation::velocity) reach += look.orientation.stretch * std::max(max_speed, 0.0f);
    return std::isfinite(reach) ? reach : 0.0f;
}

Aabb grown(const Aabb& bounds, float reach) { return {bounds.min - vec3{reach}, bounds.max + vec3{reach}}; }

}  // namespace mote::render
