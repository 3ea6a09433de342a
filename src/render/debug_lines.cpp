// Debug geometry as line segments, in world space. Shapes are described in
// the simulation space (boundaries) or the emitter's frame (spawn shapes), so
// every point goes through the frame that places it.

#include "mote/render/debug_lines.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace mote::render {
namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

// Two unit vectors perpendicular to `n` and to each other.
void perpendicular_basis(vec3 n, vec3& u, vec3& v) {
    const vec3 helper = std::abs(n.y) < 0.9f ? vec3{0.0f, 1.0f, 0.0f} : vec3{1.0f, 0.0f, 0.0f};
    u = glm::normalize(glm::cross(helper, n));
    v = glm::cross(n, u);
}

void add_circle_in(LineList& lines, vec3 center, vec3 u, vec3 v, float radius, vec3 color) {
    vec3 previous = center + radius * u;
    for (int i = 1; i <= kCircleSegments; ++i) {
        const float a = kTwoPi * static_cast<float>(i) / static_cast<float>(kCircleSegments);
        const vec3 p = center + radius * (std::cos(a) * u + std::sin(a) * v);
        lines.add(previous, p, color);
        previous = p;
    }
}

// The same rotation the core's spawn sampler uses to turn +y onto a disc's
// normal (src/core/spawn_shape.cpp), so the drawn circle is where particles appear.
quat rotation_from_up(vec3 normal) {
    const float length = glm::length(normal);
    if (!(length > 0.0f)) return quat{1.0f, 0.0f, 0.0f, 0.0f};
    const vec3 n = normal / length;
    const float cosine = n.y;
    if (cosine < -0.999999f) return quat{0.0f, 1.0f, 0.0f, 0.0f};
    const vec3 axis = glm::cross(vec3{0.0f, 1.0f, 0.0f}, n);
    return glm::normalize(quat{1.0f + cosine, axis.x, axis.y, axis.z});
}

// A circle of `radius` in the xz plane turned by `rotation`, placed by `frame`.
void add_disc_outline(LineList& lines, const SpaceToWorld& frame, vec3 center, quat rotation, float radius,
                      vec3 color) {
    const vec3 u = frame.direction(rotation * vec3{1.0f, 0.0f, 0.0f});
    const vec3 v = frame.direction(rotation * vec3{0.0f, 0.0f, 1.0f});
    add_circle_in(lines, frame.point(center), u, v, radius, color);
}

// A cone along +y of the shape: its base circle, its top circle at
// cone_length (radius + length tan(angle)) and four side lines joining them.
void add_cone(LineList& lines, const SpaceToWorld& frame, const Transform& emitter, const SpawnShape& shape,
              vec3 color) {
    const SpaceToWorld cone{{frame.point(shape.position), emitter.orientation * shape.orientation}};
    const float length = std::max(0.0f, shape.cone_length);
    const float top = shape.radius + length * std::tan(shape.cone_angle);
    const quat none{1.0f, 0.0f, 0.0f, 0.0f};
    add_disc_outline(lines, cone, vec3{0.0f}, none, shape.radius, color);
    if (!(length > 0.0f)) return;
    add_disc_outline(lines, cone, vec3{0.0f, length, 0.0f}, none, top, color);
    for (const vec3 d : {vec3{1, 0, 0}, vec3{-1, 0, 0}, vec3{0, 0, 1}, vec3{0, 0, -1}}) {
        lines.add(cone.point(d * shape.radius), cone.point(d * top + vec3{0.0f, length, 0.0f}), color);
    }
}

}  // namespace

SpaceToWorld space_to_world(SimulationSpace space, const Transform& emitter_transform) {
    return {space == SimulationSpace::local ? emitter_transform : Transform{}};
}

void add_circle(LineList& lines, vec3 center, vec3 normal, float radius, vec3 color) {
    const float length = glm::length(normal);
    if (!(length > 0.0f)) return;
    vec3 u, v;
    perpendicular_basis(normal / length, u, v);
    add_circle_in(lines, center, u, v, radius, color);
}

void add_wire_sphere(LineList& lines, const SpaceToWorld& frame, vec3 center, float radius, vec3 color) {
    const vec3 c = frame.point(center);
    const vec3 x = frame.direction({1.0f, 0.0f, 0.0f});
    const vec3 y = frame.direction({0.0f, 1.0f, 0.0f});
    const vec3 z = frame.direction({0.0f, 0.0f, 1.0f});
    add_circle_in(lines, c, x, y, radius, color);
    add_circle_in(lines, c, y, z, radius, color);
    add_circle_in(lines, c, z, x, radius, color);
}

void add_box(LineList& lines, const SpaceToWorld& frame, vec3 min, vec3 max, vec3 color) {
    auto corner = [&](int i) {
        return frame.point({(i & 1) ? max.x : min.x, (i & 2) ? max.y : min.y, (i & 4) ? max.z : min.z});
    };
    // The 12 edges join corners that differ in exactly one bit.
    for (int i = 0; i < 8; ++i) {
        for (int bit = 1; bit < 8; bit <<= 1) {
            if (!(i & bit)) lines.add(corner(i), corner(i | bit), color);
        }
    }
}

void add_aabb(LineList& lines, const Aabb& box, vec3 color) {
    if (box.min.x > box.max.x || box.min.y > box.max.y || box.min.z > box.max.z) return;
    add_box(lines, SpaceToWorld{}, box.min, box.max, color);
}

void add_grid(LineList& lines, vec3 center, vec3 normal, float half_size, float spacing, vec3 color) {
    const float length = glm::length(normal);
    if (!(length > 0.0f) || !(spacing > 0.0f) || !(half_size > 0.0f)) return;
    vec3 u, v;
    perpendicular_basis(normal / length, u, v);
    const int steps = static_cast<int>(std::floor(half_size / spacing));
    for (int i = -steps; i <= steps; ++i) {
        const float s = static_cast<float>(i) * spacing;
        lines.add(center + s * u - half_size * v, center + s * u + half_size * v, color);
        lines.add(center + s * v - half_size * u, center + s * v + half_size * u, color);
    }
}

void add_axes(LineList& lines, float length) {
    const vec3 o{0.0f};
    lines.add(o, {length, 0.0f, 0.0f}, debug_colors::axis_x);
    lines.add(o, {0.0f, length, 0.0f}, debug_colors::axis_y);
    lines.add(o, {0.0f, 0.0f, length}, debug_colors::axis_z);
}

void add_boundary(LineList& lines, const Boundary& boundary, const SpaceToWorld& frame, float plane_patch_half_size) {
    const vec3 color = debug_colors::boundary;
    switch (boundary.type) {
        case BoundaryType::none: return;
        case BoundaryType::plane: {
            const float length = glm::length(boundary.plane_normal);
            if (!(length > 0.0f)) return;
            const vec3 n = boundary.plane_normal / length;
            // The plane's point nearest the simulation space's origin (the emitter, for local space).
            const vec3 center = frame.point(n * boundary.plane_distance);
            const vec3 world_n = frame.direction(n);
            add_grid(lines, center, world_n, plane_patch_half_size, plane_patch_half_size / 4.0f, color);
            lines.add(center, center + 0.5f * world_n, color);  // which side is inside
            return;
        }
        case BoundaryType::sphere:
            add_wire_sphere(lines, frame, boundary.sphere_center, boundary.sphere_radius, color);
            return;
        case BoundaryType::box: add_box(lines, frame, boundary.box_min, boundary.box_max, color); return;
    }
}

namespace {

// The grid lines along both axes, every `stride`th sample so that a large
// field stays within kMaxColliderDebugLines (the surface between drawn
// lines is then only suggested).
void add_heightfield(LineList& lines, const SpaceToWorld& frame, const HeightfieldShape& h, vec3 color) {
    const std::uint64_t full = 2ull * h.columns() * h.rows();
    std::uint32_t stride = 1;
    while (full / (std::uint64_t(stride) * stride) > kMaxColliderDebugLines) ++stride;
    // The samples drawn along an axis of n: every stride-th, and the last.
    const auto drawn = [stride](std::uint32_t n) {
        std::vector<std::uint32_t> at;
        for (std::uint32_t k = 0; k + 1 < n; k += stride) at.push_back(k);
        at.push_back(n - 1);
        return at;
    };
    const std::vector<std::uint32_t> is = drawn(h.columns()), js = drawn(h.rows());
    for (const std::uint32_t j : js) {
        for (std::size_t k = 0; k + 1 < is.size(); ++k)
            lines.add(frame.point(h.sample(is[k], j)), frame.point(h.sample(is[k + 1], j)), color);
    }
    for (const std::uint32_t i : is) {
        for (std::size_t k = 0; k + 1 < js.size(); ++k)
            lines.add(frame.point(h.sample(i, js[k])), frame.point(h.sample(i, js[k + 1])), color);
    }
}

// Every triangle's edges (shared ones twice: cheaper than finding them),
// or every nth triangle's past kMaxColliderDebugLines.
void add_mesh_edges(LineList& lines, const SpaceToWorld& frame, const TriangleMesh& m, vec3 color) {
    const std::size_t triangles = m.triangle_count();
    const std::size_t stride =
        std::max<std::size_t>(1, (3 * triangles + kMaxColliderDebugLines - 1) / kMaxColliderDebugLines);
    const auto v = m.vertices();
    const auto index = m.indices();
    for (std::size_t t = 0; t < triangles; t += stride) {
        const vec3 a = frame.point(v[index[3 * t]]), b = frame.point(v[index[3 * t + 1]]);
        const vec3 c = frame.point(v[index[3 * t + 2]]);
        lines.add(a, b, color), lines.add(b, c, color), lines.add(c, a, color);
    }
}

}  // namespace

void add_volume(LineList& lines, const SceneVolume& v) {
    const VolumeDesc& d = v.volume;
    const vec3 color = d.kind == VolumeKind::kill ? debug_colors::kill_volume : debug_colors::trigger_volume;
    const SpaceToWorld frame{v.transform};
    switch (d.shape) {
        case VolumeShape::sphere: add_wire_sphere(lines, frame, vec3{0.0f}, d.radius, color); return;
        case VolumeShape::box: add_box(lines, frame, -d.half_extents, d.half_extents, color); return;
        case VolumeShape::capsule:
            for (const float end : {-d.half_height, d.half_height}) {
                add_wire_sphere(lines, frame, {0.0f, end, 0.0f}, d.radius, color);
            }
            for (const vec3 side : {vec3{1, 0, 0}, vec3{-1, 0, 0}, vec3{0, 0, 1}, vec3{0, 0, -1}}) {
                lines.add(frame.point(vec3{0.0f, -d.half_height, 0.0f} + d.radius * side),
                          frame.point(vec3{0.0f, d.half_height, 0.0f} + d.radius * side), color);
            }
            return;
    }
}

void add_world_collider(LineList& lines, const ColliderDesc& c, const Transform& transform,
                        float plane_patch_half_size) {
    const vec3 color = debug_colors::world_collider;
    const SpaceToWorld frame{transform};
    switch (c.shape) {
        case ColliderShape::plane: {
            const vec3 n = frame.direction({0.0f, 1.0f, 0.0f});
            add_grid(lines, transform.position, n, plane_patch_half_size, plane_patch_half_size / 4.0f, color);
            lines.add(transform.position, transform.position + 0.5f * n, color);  // the side particles stay on
            return;
        }
        case ColliderShape::sphere: add_wire_sphere(lines, frame, vec3{0.0f}, c.radius, color); return;
        case ColliderShape::box: add_box(lines, frame, -c.half_extents, c.half_extents, color); return;
        case ColliderShape::capsule: {
            const vec3 x = frame.direction({1.0f, 0.0f, 0.0f}), y = frame.direction({0.0f, 1.0f, 0.0f});
            const vec3 z = frame.direction({0.0f, 0.0f, 1.0f});
            for (const float end : {-c.half_height, c.half_height}) {
                const vec3 centre = frame.point({0.0f, end, 0.0f});
                const vec3 out = end < 0.0f ? -y : y;  // the cap bulges away from the other end
                add_circle_in(lines, centre, x, z, c.radius, color);
                for (const vec3 across : {x, z}) {
                    vec3 previous = centre + c.radius * across;
                    for (int i = 1; i <= kCircleSegments / 2; ++i) {
                        const float a = kTwoPi * static_cast<float>(i) / static_cast<float>(kCircleSegments);
                        const vec3 p = centre + c.radius * (std::cos(a) * across + std::sin(a) * out);
                        lines.add(previous, p, color);
                        previous = p;
                    }
                }
            }
            for (const vec3 side : {x, -x, z, -z}) {
                lines.add(frame.point({0.0f, -c.half_height, 0.0f}) + c.radius * side,
                          frame.point({0.0f, c.half_height, 0.0f}) + c.radius * side, color);
            }
            return;
        }
        case ColliderShape::heightfield:
            if (c.heightfield != nullptr) add_heightfield(lines, frame, *c.heightfield, color);
            return;
        case ColliderShape::mesh:
            if (c.mesh != nullptr) add_mesh_edges(lines, frame, *c.mesh, color);
            return;
    }
}

void add_spawn_shape(LineList& lines, const SpawnShape& shape, const Transform& emitter_transform) {
    const SpaceToWorld frame{emitter_transform};
    const vec3 color = debug_colors::spawn_shape;
    switch (shape.type) {
        case ShapeType::point: {
            const vec3 c = frame.point(shape.position);
            const float s = 0.1f;
            lines.add(c - vec3{s, 0, 0}, c + vec3{s, 0, 0}, color);
            lines.add(c - vec3{0, s, 0}, c + vec3{0, s, 0}, color);
            lines.add(c - vec3{0, 0, s}, c + vec3{0, 0, s}, color);
            return;
        }
        case ShapeType::circle:
            add_disc_outline(lines, frame, shape.position, rotation_from_up(shape.normal), shape.radius, color);
            return;
        case ShapeType::ring: {
            const quat r = rotation_from_up(shape.normal);
            const float half = 0.5f * shape.ring_width;
            add_disc_outline(lines, frame, shape.position, r, std::max(0.0f, shape.radius - half), color);
            add_disc_outline(lines, frame, shape.position, r, shape.radius + half, color);
            return;
        }
        case ShapeType::sphere: add_wire_sphere(lines, frame, shape.position, shape.radius, color); return;
        case ShapeType::hollow_sphere:
            add_wire_sphere(lines, frame, shape.position, shape.radius, color);
            add_wire_sphere(lines, frame, shape.position, std::max(0.0f, shape.radius - shape.thickness), color);
            return;
        case ShapeType::box: {
            const SpaceToWorld box_frame{
                {frame.point(shape.position), emitter_transform.orientation * shape.orientation}};
            add_box(lines, box_frame, -0.5f * shape.box_size, 0.5f * shape.box_size, color);
            return;
        }
        case ShapeType::cone: add_cone(lines, frame, emitter_transform, shape, color); return;
        case ShapeType::line: {
            const vec3 half = shape.orientation * vec3{0.5f * shape.line_length, 0.0f, 0.0f};
            lines.add(frame.point(shape.position - half), frame.point(shape.position + half), color);
            return;
        }
        case ShapeType::mesh: {
            // The mesh's bounds in its frame, scaled: its triangles would crowd the view.
            const SpawnMesh* mesh = shape.mesh.geometry.get();
            if (mesh == nullptr || mesh->vertices.empty()) return;
            vec3 lo = mesh->vertices.front(), hi = lo;
            for (const vec3& v : mesh->vertices) lo = glm::min(lo, v), hi = glm::max(hi, v);
            const SpaceToWorld box_frame{
                {frame.point(shape.position), emitter_transform.orientation * shape.orientation}};
            add_box(lines, box_frame, lo * shape.mesh.scale, hi * shape.mesh.scale, color);
            return;
        }
    }
}

void add_view_guides(LineList& lines, const DebugDrawDesc& debug, float ground_height) {
    if (debug.ground_grid) {
        add_grid(lines, {0.0f, ground_height, 0.0f}, {0.0f, 1.0f, 0.0f}, debug.grid_half_size, debug.grid_spacing,
                 debug_colors::grid);
    }
    if (debug.axes) add_axes(lines, debug.axes_length);
}

}  // namespace mote::render
