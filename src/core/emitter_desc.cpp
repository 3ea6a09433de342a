#include "mote/emitter_desc.hpp"

#include <cmath>

namespace mote {

vec3 plane_normal_from_yaw_pitch(float yaw, float pitch) {
    const float s = std::sin(pitch);
    return {s * std::sin(yaw), std::cos(pitch), s * std::cos(yaw)};
}

YawPitch yaw_pitch_from_plane_normal(vec3 normal) {
    const vec3 n = glm::normalize(normal);
    const float pitch = std::acos(std::fmax(-1.0f, std::fmin(1.0f, n.y)));
    const float horizontal = std::hypot(n.x, n.z);
    const float yaw = horizontal > 0.0f ? std::atan2(n.x, n.z) : 0.0f;
    return {yaw, pitch};
}

bool MeshShape::operator==(const MeshShape& other) const {
    if (path != other.path || scale != other.scale) return false;
    if (geometry == other.geometry) return true;
    return geometry != nullptr && other.geometry != nullptr && *geometry == *other.geometry;
}

}  // namespace mote
