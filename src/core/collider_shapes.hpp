#pragma once
// The world colliders' geometry in their own frame: the exact signed
// distance of a point from each shape (negative inside) and its outward
// normal, and the first point where a moving sphere touches it. Distances
// are exact (Euclidean) near the surface and never more than the true
// distance farther off (heightfields bound it there), so a march along a
// segment by the distance never steps through a surface: one sweep serves
// every shape. Meshes are two-sided: their distance is unsigned.

#include <algorithm>
#include <cmath>

#include "mote/collider.hpp"

#include "geometry_surfaces.hpp"

namespace mote::detail {

inline SurfacePoint sphere_surface(float radius, vec3 p) {
    const float d = glm::length(p);
    return {d - radius, d > 0.0f ? p / d : vec3{0.0f, 1.0f, 0.0f}};
}

// Outside: the distance to the clamped point; inside: to the nearest face.
inline SurfacePoint box_surface(vec3 e, vec3 p) {
    const vec3 q = glm::abs(p) - e;
    const vec3 sign{p.x < 0.0f ? -1.0f : 1.0f, p.y < 0.0f ? -1.0f : 1.0f, p.z < 0.0f ? -1.0f : 1.0f};
    const vec3 outside = glm::max(q, vec3{0.0f});
    const float out = glm::length(outside);
    if (out > 0.0f) return {out, sign * outside / out};
    // Inside: the face least deep, ties to the lower axis.
    int axis = 0;
    if (q.y > q[axis]) axis = 1;
    if (q.z > q[axis]) axis = 2;
    vec3 n{0.0f};
    n[axis] = sign[axis];
    return {q[axis], n};
}

inline SurfacePoint capsule_surface(float radius, float half_height, vec3 p) {
    const vec3 axis_point{0.0f, std::clamp(p.y, -half_height, half_height), 0.0f};
    return sphere_surface(radius, p - axis_point);
}

inline SurfacePoint surface(const ColliderDesc& c, vec3 p) {
    switch (c.shape) {
        case ColliderShape::plane: return {p.y, {0.0f, 1.0f, 0.0f}};
        case ColliderShape::sphere: return sphere_surface(c.radius, p);
        case ColliderShape::box: return box_surface(c.half_extents, p);
        case ColliderShape::capsule: return capsule_surface(c.radius, c.half_height, p);
        case ColliderShape::heightfield: return heightfield_surface(*c.heightfield, p);
        case ColliderShape::mesh: return mesh_surface(*c.mesh, p);
    }
    return {};
}

/// The box around the shape in its frame: infinite for the plane. A
/// heightfield's reaches one cell below its lowest sample: a particle
/// deeper under it is beyond it.
inline Aabb local_bounds(const ColliderDesc& c) {
    switch (c.shape) {
        case ColliderShape::plane: return {vec3{-INFINITY}, vec3{INFINITY}};
        case ColliderShape::sphere: return {vec3{-c.radius}, vec3{c.radius}};
        case ColliderShape::box: return {-c.half_extents, c.half_extents};
        case ColliderShape::capsule: {
            const vec3 half{c.radius, c.radius + c.half_height, c.radius};
            return {-half, half};
        }
        case ColliderShape::heightfield: {
            const HeightfieldShape& h = *c.heightfield;
            const float depth = std::max(h.cell_x(), h.cell_z());
            return {vec3{-h.half_x(), h.min_height() - depth, -h.half_z()},
                    vec3{h.half_x(), h.max_height(), h.half_z()}};
        }
        case ColliderShape::mesh: return c.mesh->bounds();
    }
    return {};
}

/// How far the shape reaches from its origin along each axis, in its frame:
/// infinite for the plane.
inline vec3 local_half_size(const ColliderDesc& c) {
    const Aabb b = local_bounds(c);
    return glm::max(glm::abs(b.min), glm::abs(b.max));
}

/// Marching steps before a sweep gives up and the end point is taken as it
/// is (a graze along a surface, nearly parallel to it).
inline constexpr int kSweepSteps = 24;

/// The first fraction t of the way from a to b at which a sphere of radius r
/// touches the shape, or a value > 1 if it never does; a, outside by more
/// than `slop`, is where the sphere starts.
inline float sweep(const ColliderDesc& c, vec3 a, vec3 b, float r, float slop) {
    const float length = glm::length(b - a);
    if (!(length > 0.0f)) return 2.0f;
    float t = 0.0f;
    for (int step = 0; step < kSweepSteps; ++step) {
        const float gap = surface(c, a + (b - a) * t).distance - r;
        if (gap <= slop) return t;
        t += gap / length;
        if (t > 1.0f) return 2.0f;
    }
    return 2.0f;
}

}  // namespace mote::detail
