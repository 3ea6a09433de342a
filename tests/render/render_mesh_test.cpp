// User-mesh geometry (render_mesh.hpp): the factory's rules, the normals a
// mesh is lit with, the unit fit and MeshDesc's equality.

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "mote/render/render_desc.hpp"

namespace mote::render {
namespace {

// A unit cube of 8 shared corners, 12 triangles wound counter-clockwise seen from outside.
std::shared_ptr<const RenderMesh> shared_corner_cube() {
    std::vector<vec3> p;
    for (int k = 0; k < 8; ++k) p.push_back({k & 1 ? 0.5f : -0.5f, k & 2 ? 0.5f : -0.5f, k & 4 ? 0.5f : -0.5f});
    std::vector<std::uint32_t> i = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                                    2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    return make_render_mesh(std::move(p), std::move(i));
}

TEST(RenderMesh, ACubesComputedNormalsPointOut) {
    const auto cube = shared_corner_cube();
    ASSERT_NE(cube, nullptr);
    const LitVertices smooth = lit_vertices(*cube, MeshNormals::smooth);
    ASSERT_EQ(smooth.normals.size(), 8u);
    for (std::size_t k = 0; k < 8; ++k) {
        // Each corner's normal points out, near its diagonal (the faces' triangles
        // weigh in by area, and a corner is in one or two of each face's).
        const vec3 n = smooth.normals[k], p = smooth.positions[k];
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
        EXPECT_GT(glm::dot(n, glm::normalize(p)), 0.9f) << "corner " << k;
        for (int axis = 0; axis < 3; ++axis) EXPECT_GT(n[axis] * p[axis], 0.0f) << "corner " << k;
    }
    const LitVertices flat = lit_vertices(*cube, MeshNormals::flat);
    ASSERT_EQ(flat.positions.size(), 36u);
    for (std::size_t t = 0; t < 36; t += 3) {
        const vec3 centre = (flat.positions[t] + flat.positions[t + 1] + flat.positions[t + 2]) / 3.0f;
        for (std::size_t k = 0; k < 3; ++k) {
            const vec3 n = flat.normals[t + k];
            EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
            EXPECT_NEAR(glm::dot(n, centre), 0.5f, 1e-5f) << "face " << t / 3;  // an axis, outwards
        }
    }
    // No normals of its own: "file" computes smooth ones.
    EXPECT_EQ(lit_vertices(*cube, MeshNormals::file).normals, smooth.normals);
}

TEST(RenderMesh, TheFilesNormalsAreKeptAndMadeUnit) {
    auto mesh = make_render_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2}, {{0, 0, 2}, {0, 0, 3}, {0, 3, 0}});
    ASSERT_NE(mesh, nullptr);
    const LitVertices lit = lit_vertices(*mesh, MeshNormals::file);
    EXPECT_EQ(lit.normals[0], (vec3{0, 0, 1}));
    EXPECT_EQ(lit.normals[2], (vec3{0, 1, 0}));
    EXPECT_EQ(lit_vertices(*mesh, MeshNormals::smooth).normals[2], (vec3{0, 0, 1}));
}

TEST(RenderMesh, TheFactoryRefusesBrokenInput) {
    std::vector<Problem> problems;
    EXPECT_EQ(make_render_mesh({{0, 0, 0}}, {0, 0}, {}, &problems), nullptr);
    ASSERT_FALSE(problems.empty());
    EXPECT_EQ(problems[0].path, "indices");
    EXPECT_EQ(make_render_mesh({{0, 0, 0}, {1, 0, 0}}, {0, 1, 2}, {}, &problems), nullptr);
    EXPECT_EQ(problems[0].path, "indices[2]");
    EXPECT_EQ(make_render_mesh({{0, 0, 0}, {1, 0, 0}, {0, NAN, 0}}, {0, 1, 2}, {}, &problems), nullptr);
    EXPECT_EQ(problems[0].path, "positions[2]");
    EXPECT_EQ(make_render_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2}, {{0, 0, 1}}, &problems), nullptr);
    EXPECT_EQ(problems[0].path, "normals");
}

TEST(RenderMesh, FitToUnitAndEquality) {
    const auto cube = shared_corner_cube();
    EXPECT_FLOAT_EQ(unit_fit_scale(*cube), 1.0f);
    auto big = make_render_mesh({{0, 0, 0}, {4, 0, 0}, {0, 2, 0}}, {0, 1, 2});
    EXPECT_FLOAT_EQ(unit_fit_scale(*big), 0.25f);

    MeshDesc a;
    a.path = "crate.obj";
    a.geometry = cube;
    MeshDesc b = a;
    EXPECT_EQ(a, b);
    b.geometry = shared_corner_cube();  // another object, same content
    EXPECT_EQ(a, b);
    b.geometry = big;
    EXPECT_NE(a, b);
    b.geometry = nullptr;
    EXPECT_NE(a, b);
    b = a;
    b.fit_to_unit = false;
    EXPECT_NE(a, b);
}

TEST(RenderMesh, AMeshLookNeedsAFileOrGeometry) {
    RenderDesc look;
    look.shape = ParticleShape::mesh;
    const std::vector<Problem> problems = validate(look);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].path, "mesh.path");
    look.mesh.geometry = shared_corner_cube();  // a host's mesh needs no file
    EXPECT_TRUE(validate(look).empty());
}

}  // namespace
}  // namespace mote::render
