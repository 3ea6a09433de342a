#include "spawn_shape.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mote::detail {
namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

// A point on the unit sphere: z uniform in [-1, 1] and a uniform azimuth
// (Archimedes' hat-box theorem makes this uniform over the surface).
vec3 unit_sphere(float a, float b) {
    const float z = 2.0f * a - 1.0f;
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const float phi = kTwoPi * b;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

// A point in the xz plane at a radius drawn uniformly by area between r0 and r1.
vec3 annulus(float r0, float r1, float a, float b) {
    const float r = std::sqrt(r0 * r0 + (r1 * r1 - r0 * r0) * a);
    const float phi = kTwoPi * b;
    return {r * std::cos(phi), 0.0f, r * std::sin(phi)};
}

}  // namespace

quat rotation_from_up(vec3 normal) {
    const float length = glm::length(normal);
    if (!(length > 0.0f)) return quat{1.0f, 0.0f, 0.0f, 0.0f};
    const vec3 n = normal / length;
    const vec3 up{0.0f, 1.0f, 0.0f};
    const float cosine = glm::dot(up, n);
    if (cosine < -0.999999f) return quat{0.0f, 1.0f, 0.0f, 0.0f};  // half turn about x
    const vec3 axis = glm::cross(up, n);
    const quat q{1.0f + cosine, axis.x, axis.y, axis.z};
    return glm::normalize(q);
}

vec3 sample_spawn_shape(const SpawnShape& shape, float a, float b, float c) {
    vec3 local{0.0f};
    switch (shape.type) {
        case ShapeType::point: return shape.position;
        case ShapeType::circle:
            return shape.position + rotation_from_up(shape.normal) * annulus(0.0f, shape.radius, a, b);
        case ShapeType::ring: {
            const float half = 0.5f * shape.ring_width;
            const float inner = std::max(0.0f, shape.radius - half);
            return shape.position + rotation_from_up(shape.normal) * annulus(inner, shape.radius + half, a, b);
        }
        case ShapeType::sphere: local = unit_sphere(a, b) * (shape.radius * std::cbrt(c)); break;
        case ShapeType::hollow_sphere: {
            const float outer = shape.radius;
            const float inner = std::max(0.0f, shape.radius - shape.thickness);
            const float i3 = inner * inner * inner, o3 = outer * outer * outer;
            local = unit_sphere(a, b) * std::cbrt(i3 + (o3 - i3) * c);
            break;
        }
        case ShapeType::box: local = (vec3{a, b, c} - 0.5f) * shape.box_size; break;
        case ShapeType::cone:  // version 7: sampled by the spawning work (not yet)
        case ShapeType::line:
        case ShapeType::mesh: break;
    }
    return shape.position + shape.orientation * local;
}

}  // namespace mote::detail
