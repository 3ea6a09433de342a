// Heightfields and triangle meshes as shapes: their distances against brute
// force over every triangle (exact near the surface, never more than the
// true distance anywhere), normals that lead back onto the surface, the
// factories' rules, and equality by content.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "mote/collider.hpp"

#include "collider_shapes.hpp"

namespace mote::detail {
namespace {

struct Triangle {
    vec3 a, b, c;
};

std::vector<Triangle> triangles_of(const HeightfieldShape& h) {
    std::vector<Triangle> out;
    for (std::uint32_t j = 0; j + 1 < h.rows(); ++j) {
        for (std::uint32_t i = 0; i + 1 < h.columns(); ++i) {
            const vec3 a = h.sample(i, j), b = h.sample(i + 1, j), c = h.sample(i, j + 1), d = h.sample(i + 1, j + 1);
            out.push_back({a, d, b});
            out.push_back({a, c, d});
        }
    }
    return out;
}

std::vector<Triangle> triangles_of(const TriangleMesh& m) {
    std::vector<Triangle> out;
    const auto v = m.vertices();
    const auto k = m.indices();
    for (std::size_t t = 0; t < m.triangle_count(); ++t) out.push_back({v[k[3 * t]], v[k[3 * t + 1]], v[k[3 * t + 2]]});
    return out;
}

float brute_distance(const std::vector<Triangle>& ts, vec3 p) {
    float best = INFINITY;
    for (const Triangle& t : ts) best = std::min(best, glm::length(p - closest_on_triangle(p, t.a, t.b, t.c)));
    return best;
}

// Whether p is under the surface: a vertical line through p crosses a
// triangle above it (found by barycentric coordinates in x, z).
bool brute_under(const std::vector<Triangle>& ts, vec3 p) {
    for (const Triangle& t : ts) {
        const float x1 = t.b.x - t.a.x, z1 = t.b.z - t.a.z, x2 = t.c.x - t.a.x, z2 = t.c.z - t.a.z;
        const float det = x1 * z2 - x2 * z1;
        const float u = ((p.x - t.a.x) * z2 - x2 * (p.z - t.a.z)) / det;
        const float w = (x1 * (p.z - t.a.z) - (p.x - t.a.x) * z1) / det;
        if (u < 0.0f || w < 0.0f || u + w > 1.0f) continue;
        return p.y < t.a.y + u * (t.b.y - t.a.y) + w * (t.c.y - t.a.y);
    }
    return false;
}

std::shared_ptr<const HeightfieldShape> bumpy_field(std::mt19937& rng, std::uint32_t columns, std::uint32_t rows) {
    std::uniform_real_distribution<float> height(-0.5f, 1.0f);
    std::vector<float> heights(std::size_t(columns) * rows);
    for (float& h : heights) h = height(rng);
    return make_heightfield(columns, rows, 0.5f, 0.7f, heights);
}

TEST(HeightfieldShape, DistanceIsExactNearTheSurfaceAndNeverMoreThanTheTruth) {
    std::mt19937 rng(5);
    const auto field = bumpy_field(rng, 12, 9);
    ASSERT_NE(field, nullptr);
    const std::vector<Triangle> ts = triangles_of(*field);
    std::uniform_real_distribution<float> x(-5.0f, 5.0f), y(-2.0f, 6.0f), z(-5.0f, 5.0f);
    int near = 0, far = 0;
    for (int q = 0; q < 20000; ++q) {
        const vec3 p{x(rng), y(rng), z(rng)};
        const SurfacePoint s = heightfield_surface(*field, p);
        const float truth = brute_distance(ts, p);
        const bool footprint = std::abs(p.x) <= field->half_x() && std::abs(p.z) <= field->half_z();
        const bool under = footprint && brute_under(ts, p);
        ASSERT_LE(std::abs(s.distance), truth + 1e-5f) << "overestimates at " << p.x << ", " << p.y << ", " << p.z;
        if (truth > 1e-4f) {
            ASSERT_EQ(s.distance < 0.0f, under) << p.x << ", " << p.y << ", " << p.z;
        }
        if (truth < 1.0f) {  // within two cells: exact, and the normal leads back onto the surface
            ++near;
            ASSERT_NEAR(std::abs(s.distance), truth, 1e-5f) << p.x << ", " << p.y << ", " << p.z;
            ASSERT_NEAR(glm::length(s.normal), 1.0f, 1e-5f);
            ASSERT_LT(brute_distance(ts, p - s.normal * s.distance), 1e-4f);
        } else {
            ++far;
        }
    }
    EXPECT_GT(near, 2000);
    EXPECT_GT(far, 2000);
}

TEST(HeightfieldShape, AFlatFieldIsAFloorWithinItsFootprintAndNothingBeyond) {
    const auto field = make_heightfield(5, 4, 1.0f, 2.0f, std::vector<float>(20, 0.25f));
    ASSERT_NE(field, nullptr);
    EXPECT_FLOAT_EQ(field->half_x(), 2.0f);
    EXPECT_FLOAT_EQ(field->half_z(), 3.0f);
    const SurfacePoint above = heightfield_surface(*field, {0.3f, 1.25f, -1.0f});
    EXPECT_NEAR(above.distance, 1.0f, 1e-6f);
    EXPECT_NEAR(above.normal.y, 1.0f, 1e-6f);
    const SurfacePoint under = heightfield_surface(*field, {1.9f, 0.0f, 2.9f});
    EXPECT_NEAR(under.distance, -0.25f, 1e-6f);
    EXPECT_NEAR(under.normal.y, 1.0f, 1e-6f);
    // Beside the footprint, below its edge: outside, the edge is the nearest point.
    const SurfacePoint beside = heightfield_surface(*field, {3.0f, 0.25f, 0.0f});
    EXPECT_NEAR(beside.distance, 1.0f, 1e-6f);
    EXPECT_NEAR(beside.normal.x, 1.0f, 1e-6f);
    ColliderDesc c;
    c.shape = ColliderShape::heightfield;
    c.heightfield = field;
    const Aabb b = local_bounds(c);
    EXPECT_EQ(b.min, (vec3{-2.0f, 0.25f - 2.0f, -3.0f}));
    EXPECT_EQ(b.max, (vec3{2.0f, 0.25f, 3.0f}));
}

TEST(TriangleMesh, HierarchyFindsTheNearestTriangleAsBruteForceDoes) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> at(-4.0f, 4.0f), offset(-0.4f, 0.4f);
    for (const int count : {1, 5, 300}) {
        std::vector<vec3> vertices;
        std::vector<std::uint32_t> indices;
        for (int t = 0; t < count; ++t) {
            const vec3 centre{at(rng), at(rng), at(rng)};
            for (int k = 0; k < 3; ++k) {
                indices.push_back(std::uint32_t(vertices.size()));
                vertices.push_back(centre + vec3{offset(rng), offset(rng), offset(rng)});
            }
        }
        const auto mesh = make_triangle_mesh(vertices, indices);
        ASSERT_NE(mesh, nullptr);
        const std::vector<Triangle> ts = triangles_of(*mesh);
        std::uniform_real_distribution<float> q(-7.0f, 7.0f);
        for (int n = 0; n < 5000; ++n) {
            const vec3 p{q(rng), q(rng), q(rng)};
            const SurfacePoint s = mesh_surface(*mesh, p);
            const float truth = brute_distance(ts, p);
            ASSERT_NEAR(s.distance, truth, 1e-5f * std::max(1.0f, truth)) << count << " triangles";
            ASSERT_NEAR(glm::length(s.normal), 1.0f, 1e-5f);
            ASSERT_LT(brute_distance(ts, p - s.normal * s.distance), 1e-4f);
        }
    }
}

TEST(TriangleMesh, IsTwoSided) {
    const auto roof = make_triangle_mesh({{-1.0f, 0.0f, -1.0f}, {1.0f, 0.0f, -1.0f}, {0.0f, 0.0f, 1.0f}}, {0, 1, 2});
    ASSERT_NE(roof, nullptr);
    const SurfacePoint above = mesh_surface(*roof, {0.0f, 0.3f, 0.0f}),
                       below = mesh_surface(*roof, {0.0f, -0.3f, 0.0f});
    EXPECT_NEAR(above.distance, 0.3f, 1e-6f);
    EXPECT_NEAR(below.distance, 0.3f, 1e-6f);
    EXPECT_NEAR(above.normal.y, 1.0f, 1e-6f);
    EXPECT_NEAR(below.normal.y, -1.0f, 1e-6f);
}

std::vector<std::string> messages(const std::vector<Problem>& problems) {
    std::vector<std::string> out;
    for (const Problem& p : problems) out.push_back(p.message());
    return out;
}

TEST(HeightfieldShape, BadInputIsRefusedWithItsRule) {
    std::vector<Problem> problems;
    EXPECT_EQ(make_heightfield(4, 3, 1.0f, -1.0f, std::vector<float>(11, 0.0f), &problems), nullptr);
    EXPECT_EQ(messages(problems), (std::vector<std::string>{"cell_size.z: must be > 0, got -1",
                                                            "heights: must hold columns x rows = 4 x 3 = 12 values, "
                                                            "got 11"}));
    std::vector<float> heights(4, 0.0f);
    heights[2] = NAN;
    EXPECT_EQ(make_heightfield(1, 4, 1.0f, 1.0f, heights, &problems), nullptr);
    EXPECT_EQ(messages(problems),
              (std::vector<std::string>{"columns: must be >= 2, got 1", "heights[2]: must be finite, got nan"}));
}

TEST(TriangleMesh, BadInputIsRefusedWithItsRule) {
    std::vector<Problem> problems;
    EXPECT_EQ(make_triangle_mesh({{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}}, {0, 1, 2, 0}, &problems), nullptr);
    EXPECT_EQ(messages(problems), (std::vector<std::string>{"indices: must hold three per triangle, got 4",
                                                            "indices[2]: must be < the vertex count 2, got 2"}));
    EXPECT_EQ(make_triangle_mesh({{0.0f, NAN, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}}, {0, 1, 2}, &problems),
              nullptr);
    EXPECT_EQ(messages(problems), (std::vector<std::string>{"vertices[0]: must be finite, got [0, nan, 0]"}));
    // Only triangles of no area: a line and a point.
    EXPECT_EQ(
        make_triangle_mesh({{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {2.0f, 0.0f, 0.0f}}, {0, 1, 2, 1, 1, 1}, &problems),
        nullptr);
    EXPECT_EQ(messages(problems),
              (std::vector<std::string>{"indices: must make at least one triangle of non-zero area, got 2 triangles"}));
}

TEST(ColliderDesc, GeometryComparesByContentAndIsRequiredByItsShape) {
    const std::vector<float> heights{0.0f, 1.0f, 2.0f, 3.0f};
    ColliderDesc a, b;
    a.shape = b.shape = ColliderShape::heightfield;
    a.heightfield = make_heightfield(2, 2, 1.0f, 1.0f, heights);
    b.heightfield = make_heightfield(2, 2, 1.0f, 1.0f, heights);
    EXPECT_NE(a.heightfield, b.heightfield);
    EXPECT_EQ(a, b);
    b.heightfield = make_heightfield(2, 2, 1.0f, 1.5f, heights);
    EXPECT_FALSE(a == b);
    ColliderDesc m;
    m.shape = ColliderShape::mesh;
    EXPECT_EQ(
        messages(validate(m, "colliders[1]")),
        (std::vector<std::string>{"colliders[1].mesh: must be set for shape mesh (make_triangle_mesh), got none"}));
    m.mesh = make_triangle_mesh({{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}}, {0, 1, 2});
    EXPECT_TRUE(validate(m).empty());
    EXPECT_EQ(to_string(ColliderShape::heightfield), "heightfield");
    EXPECT_EQ(to_string(ColliderShape::mesh), "mesh");
}

}  // namespace
}  // namespace mote::detail
