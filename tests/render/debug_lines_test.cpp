// Debug geometry on the CPU: where the lines are, before any pixel.

#include "mote/render/debug_lines.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace mote::render {
namespace {

TEST(DebugLines, BoxHasTwelveEdgesThroughItsCorners) {
    LineList lines;
    add_box(lines, SpaceToWorld{}, vec3{-1.0f}, vec3{2.0f}, debug_colors::boundary);
    ASSERT_EQ(lines.segments(), 12u);
    for (const LineVertex& v : lines.vertices) {
        for (int a = 0; a < 3; ++a) EXPECT_TRUE(v.position[a] == -1.0f || v.position[a] == 2.0f);
    }
}

TEST(DebugLines, LocalBoundaryFollowsTheEmitterTransform) {
    Boundary b;
    b.type = BoundaryType::sphere;
    b.sphere_center = {0.0f, 1.0f, 0.0f};
    b.sphere_radius = 2.0f;
    Transform t;
    t.position = {5.0f, 0.0f, 0.0f};
    LineList lines;
    add_boundary(lines, b, space_to_world(SimulationSpace::local, t), 1.0f);
    ASSERT_EQ(lines.segments(), 3u * kCircleSegments);
    for (const LineVertex& v : lines.vertices) {
        EXPECT_NEAR(glm::length(v.position - vec3{5.0f, 1.0f, 0.0f}), 2.0f, 1e-4f);
    }
    // The same boundary of a global emitter stays where it is.
    lines.clear();
    add_boundary(lines, b, space_to_world(SimulationSpace::global, t), 1.0f);
    EXPECT_NEAR(glm::length(lines.vertices[0].position - b.sphere_center), 2.0f, 1e-4f);
}

// Every point drawn for a world collider lies on its surface, where its
// transform puts it (the plane's last segment is its normal).
TEST(DebugLines, WorldCollidersAreDrawnOnTheirSurfaces) {
    const Transform t{{1.0f, 2.0f, -3.0f}, glm::angleAxis(0.7f, glm::normalize(vec3{1.0f, 2.0f, 0.5f}))};
    const auto local = [&](vec3 p) { return glm::inverse(t.orientation) * (p - t.position); };
    for (const ColliderShape shape :
         {ColliderShape::plane, ColliderShape::sphere, ColliderShape::box, ColliderShape::capsule}) {
        ColliderDesc c;
        c.shape = shape;
        c.radius = 0.4f;
        c.half_height = 0.6f;
        c.half_extents = {0.3f, 0.5f, 0.7f};
        LineList lines;
        add_world_collider(lines, c, t, 2.0f);
        ASSERT_GT(lines.segments(), 4u) << to_string(shape);
        const std::size_t checked = shape == ColliderShape::plane ? lines.vertices.size() - 2 : lines.vertices.size();
        for (std::size_t i = 0; i < checked; ++i) {
            const vec3 p = local(lines.vertices[i].position);
            float distance = 0.0f;
            switch (shape) {
                case ColliderShape::plane: distance = p.y; break;
                case ColliderShape::sphere: distance = glm::length(p) - c.radius; break;
                case ColliderShape::box: {
                    const vec3 q = glm::abs(p) - c.half_extents;  // on a face: one axis at 0, none above
                    distance = std::max(q.x, std::max(q.y, q.z));
                    break;
                }
                case ColliderShape::capsule:
                    distance =
                        glm::length(p - vec3{0.0f, std::clamp(p.y, -c.half_height, c.half_height), 0.0f}) - c.radius;
                    break;
                case ColliderShape::heightfield:
                case ColliderShape::mesh: break;  // the test below
            }
            EXPECT_NEAR(distance, 0.0f, 1e-4f) << to_string(shape) << " vertex " << i;
            EXPECT_EQ(lines.vertices[i].color, debug_colors::world_collider);
        }
    }
}

// A heightfield draws its grid lines through its samples, a mesh its
// triangles' edges through its vertices; large ones stay within the cap.
TEST(DebugLines, HeightfieldsAndMeshesAreDrawnThroughTheirPointsWithinTheCap) {
    const Transform t{{1.0f, 2.0f, -3.0f}, glm::angleAxis(0.7f, glm::normalize(vec3{1.0f, 2.0f, 0.5f}))};
    const auto local = [&](vec3 p) { return glm::inverse(t.orientation) * (p - t.position); };
    for (const std::uint32_t n : {5u, 1000u}) {
        std::vector<float> heights(std::size_t(n) * n);
        for (std::size_t k = 0; k < heights.size(); ++k) heights[k] = 0.01f * float(k % 17);
        ColliderDesc c;
        c.shape = ColliderShape::heightfield;
        c.heightfield = make_heightfield(n, n, 0.5f, 0.25f, heights);
        LineList lines;
        add_world_collider(lines, c, t, 2.0f);
        if (n == 5) {
            EXPECT_EQ(lines.segments(), 2u * 5u * 4u);  // every grid line
        }
        EXPECT_LE(lines.segments(), kMaxColliderDebugLines);
        EXPECT_GT(lines.segments(), n == 5 ? 0u : kMaxColliderDebugLines / 4);
        for (const auto& v : lines.vertices) {
            const vec3 p = local(v.position);
            const float i = (p.x + c.heightfield->half_x()) / 0.5f, j = (p.z + c.heightfield->half_z()) / 0.25f;
            ASSERT_NEAR(i, std::round(i), 1e-2f);
            ASSERT_NEAR(j, std::round(j), 1e-2f);
            ASSERT_NEAR(p.y, c.heightfield->height(std::uint32_t(std::lround(i)), std::uint32_t(std::lround(j))),
                        1e-4f);
        }
    }
    for (const std::uint32_t triangles : {2u, 50000u}) {
        std::vector<vec3> vertices;
        std::vector<std::uint32_t> indices;
        for (std::uint32_t k = 0; k < triangles; ++k) {
            const float x = float(k % 300), z = float(k / 300);
            for (const vec3 corner : {vec3{x, 0.0f, z}, vec3{x + 1.0f, 0.5f, z}, vec3{x, 0.25f, z + 1.0f}}) {
                indices.push_back(std::uint32_t(vertices.size()));
                vertices.push_back(corner);
            }
        }
        ColliderDesc c;
        c.shape = ColliderShape::mesh;
        c.mesh = make_triangle_mesh(vertices, indices);
        LineList lines;
        add_world_collider(lines, c, t, 2.0f);
        if (triangles == 2) {
            EXPECT_EQ(lines.segments(), 6u);
        }
        EXPECT_LE(lines.segments(), kMaxColliderDebugLines);
        for (const auto& v : lines.vertices) {
            const vec3 p = local(v.position);
            // The corners: x and z whole, y one of 0, 0.25 and 0.5.
            ASSERT_NEAR(p.x, std::round(p.x), 1e-3f);
            ASSERT_NEAR(p.z, std::round(p.z), 1e-3f);
            ASSERT_NEAR(p.y * 4.0f, std::round(p.y * 4.0f), 1e-3f);
            ASSERT_LE(std::abs(p.y - 0.25f), 0.25f + 1e-3f);
        }
    }
}

TEST(DebugLines, PlanePatchLiesInThePlane) {
    Boundary b;
    b.type = BoundaryType::plane;
    b.plane_normal = {0.0f, 2.0f, 0.0f};  // normalised on use, like the core
    b.plane_distance = 0.5f;
    LineList lines;
    add_boundary(lines, b, SpaceToWorld{}, 2.0f);
    ASSERT_GT(lines.segments(), 4u);
    // All but the last segment (the normal arrow) lie on y = 0.5.
    for (std::size_t i = 0; i + 2 < lines.vertices.size(); ++i) EXPECT_NEAR(lines.vertices[i].position.y, 0.5f, 1e-5f);
}

TEST(DebugLines, SpawnRingIsTwoCirclesAroundItsCentre) {
    SpawnShape s;
    s.type = ShapeType::ring;
    s.radius = 1.0f;
    s.ring_width = 0.4f;
    s.position = {0.0f, 2.0f, 0.0f};
    s.normal = {1.0f, 0.0f, 0.0f};
    LineList lines;
    add_spawn_shape(lines, s, Transform{});
    ASSERT_EQ(lines.segments(), 2u * kCircleSegments);
    for (std::size_t i = 0; i < lines.vertices.size(); ++i) {
        const vec3 p = lines.vertices[i].position;
        EXPECT_NEAR(p.x, 0.0f, 1e-5f);  // the disc faces +x
        const float r = glm::length(p - s.position);
        EXPECT_NEAR(r, i < lines.vertices.size() / 2 ? 0.8f : 1.2f, 1e-4f);
    }
}

TEST(DebugLines, SpawnConeLineAndMeshOutlines) {
    SpawnShape s;
    s.type = ShapeType::cone;
    s.radius = 0.5f;
    s.cone_angle = 0.5f;
    s.cone_length = 2.0f;
    LineList lines;
    add_spawn_shape(lines, s, Transform{vec3{0.0f, 1.0f, 0.0f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
    ASSERT_EQ(lines.segments(), 2u * kCircleSegments + 4u);  // base, top and four side lines
    const float top = 0.5f + 2.0f * std::tan(0.5f);
    for (std::size_t i = 0; i < 4 * kCircleSegments; ++i) {  // the two circles' vertices
        const vec3 p = lines.vertices[i].position;
        const bool base = i < 2 * kCircleSegments;
        EXPECT_NEAR(p.y, base ? 1.0f : 3.0f, 1e-5f);
        EXPECT_NEAR(std::hypot(p.x, p.z), base ? 0.5f : top, 1e-4f);
    }

    s.type = ShapeType::line;
    s.line_length = 3.0f;
    lines.clear();
    add_spawn_shape(lines, s, Transform{});
    ASSERT_EQ(lines.segments(), 1u);
    EXPECT_NEAR(glm::distance(lines.vertices[0].position, lines.vertices[1].position), 3.0f, 1e-5f);

    s.type = ShapeType::mesh;
    lines.clear();
    add_spawn_shape(lines, s, Transform{});
    EXPECT_EQ(lines.segments(), 0u);  // no geometry yet: nothing to bound
    auto mesh = std::make_shared<SpawnMesh>();
    mesh->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}};
    mesh->indices = {0, 1, 2};
    s.mesh.geometry = mesh;
    s.mesh.scale = 2.0f;
    add_spawn_shape(lines, s, Transform{});
    ASSERT_EQ(lines.segments(), 12u);  // the bounds' box
    for (const LineVertex& v : lines.vertices) {
        EXPECT_LE(v.position.x, 2.0f + 1e-5f);
        EXPECT_LE(v.position.y, 4.0f + 1e-5f);
    }
}

TEST(DebugLines, GridAndAxesFollowTheirSwitches) {
    DebugDrawDesc d;
    d.ground_grid = false;
    d.axes = false;
    LineList lines;
    add_view_guides(lines, d, 0.0f);
    EXPECT_EQ(lines.segments(), 0u);
    d.axes = true;
    add_view_guides(lines, d, 0.0f);
    EXPECT_EQ(lines.segments(), 3u);
    d.grid_half_size = 2.0f;
    d.grid_spacing = 1.0f;
    d.ground_grid = true;
    lines.clear();
    add_view_guides(lines, d, -1.0f);
    EXPECT_EQ(lines.segments(), 10u + 3u);  // 5 lines each way
    EXPECT_EQ(lines.vertices[0].position.y, -1.0f);
}

TEST(DebugLines, EmptyBoundsDrawNothing) {
    LineList lines;
    add_aabb(lines, Aabb{vec3{1.0f}, vec3{0.0f}}, debug_colors::bounds);
    EXPECT_EQ(lines.segments(), 0u);
}

// A volume is drawn where its transform puts it, in its kind's colour: a
// sphere's and a box's points on their surfaces, a capsule's on it or inside.
TEST(DebugLines, VolumesAreDrawnInTheirKindsColour) {
    const Transform t{{1.0f, 2.0f, -3.0f}, glm::angleAxis(0.7f, glm::normalize(vec3{1.0f, 2.0f, 0.5f}))};
    const auto local = [&](vec3 p) { return glm::inverse(t.orientation) * (p - t.position); };
    for (const VolumeShape shape : {VolumeShape::sphere, VolumeShape::box, VolumeShape::capsule}) {
        SceneVolume v;
        v.volume.kind = shape == VolumeShape::box ? VolumeKind::kill : VolumeKind::trigger;
        v.volume.shape = shape;
        v.volume.radius = 0.4f;
        v.volume.half_height = 0.6f;
        v.volume.half_extents = {0.3f, 0.5f, 0.7f};
        v.transform = t;
        LineList lines;
        add_volume(lines, v);
        ASSERT_GT(lines.segments(), 4u) << to_string(shape);
        for (const auto& vertex : lines.vertices) {
            const vec3 p = local(vertex.position);
            float distance = 0.0f;
            if (shape == VolumeShape::sphere) distance = std::abs(glm::length(p) - 0.4f);
            if (shape == VolumeShape::box) {
                const vec3 q = glm::abs(p) - v.volume.half_extents;
                distance = std::abs(std::max(q.x, std::max(q.y, q.z)));
            }
            if (shape == VolumeShape::capsule) {
                distance = std::max(0.0f, glm::length(p - vec3{0.0f, std::clamp(p.y, -0.6f, 0.6f), 0.0f}) - 0.4f);
            }
            EXPECT_NEAR(distance, 0.0f, 1e-4f) << to_string(shape);
            EXPECT_EQ(vertex.color,
                      shape == VolumeShape::box ? debug_colors::kill_volume : debug_colors::trigger_volume);
        }
    }
}

}  // namespace
}  // namespace mote::render
