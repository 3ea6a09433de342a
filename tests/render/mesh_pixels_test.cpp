// User meshes lit by particle lights, and the ground under thousands of
// `unique` lights: reference images (tests/data/render/lit_mesh.png,
// unique_ground.png) and, for each, pixel checks of what it shows that hold
// whatever transfer curve the output uses (brighter than, redder than, the
// same as), so the images may be regenerated safely.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "reference_support.hpp"
#include "render_support.hpp"

namespace mote::render {
namespace {

using test::Particles;
using test::pixel_at;

// A torus around z (the camera's axis): major radius 0.35, tube 0.15, so
// its bounds' longest edge is 1. No normals: smooth ones are computed.
std::shared_ptr<const RenderMesh> torus() {
    constexpr int rings = 48, sides = 24;
    constexpr float pi = std::numbers::pi_v<float>;
    std::vector<vec3> p;
    std::vector<std::uint32_t> idx;
    for (int i = 0; i < rings; ++i) {
        const float a = 2.0f * pi * static_cast<float>(i) / rings;
        for (int j = 0; j < sides; ++j) {
            const float b = 2.0f * pi * static_cast<float>(j) / sides;
            const float r = 0.35f + 0.15f * std::cos(b);
            p.push_back({r * std::cos(a), r * std::sin(a), 0.15f * std::sin(b)});
        }
    }
    for (int i = 0; i < rings; ++i) {
        for (int j = 0; j < sides; ++j) {
            const auto at = [&](int di, int dj) {
                return static_cast<std::uint32_t>(((i + di) % rings) * sides + (j + dj) % sides);
            };
            for (std::uint32_t k : {at(0, 0), at(1, 0), at(1, 1), at(0, 0), at(1, 1), at(0, 1)}) idx.push_back(k);
        }
    }
    return make_render_mesh(std::move(p), std::move(idx));
}

struct LitMesh {
    Particles mesh_particle, light_particle;
    RenderDesc mesh_look, light_look;
    ViewDesc view = test::empty_view();

    LitMesh() {
        mesh_particle.add({0.0f, 0.0f, 0.0f});
        light_particle.add({2.0f, 0.0f, 1.0f});
        mesh_look.shape = ParticleShape::mesh;
        mesh_look.mesh.path = "torus (built in code)";
        mesh_look.mesh.geometry = torus();
        mesh_look.size.scale = vec3{2.0f};
        mesh_look.color.base = {0.7f, 0.7f, 0.7f};
        // The light's particle: a small dim sprite carrying a per-particle light.
        light_look = test::flat_look({0.2f, 0.05f, 0.05f}, Blending::additive, 0.05f);
        light_look.light.mode = LightMode::per_particle;
        light_look.light.color = {1.0f, 0.3f, 0.2f};
        light_look.light.intensity = 1.5f;
        light_look.light.specular = 1.0f;
        light_look.light.shininess = 24.0f;
    }
    Image draw() const {
        return test::draw(view, {{mesh_particle.view(), &mesh_look}, {light_particle.view(), &light_look}});
    }
};

int sum(Rgba8 c) { return c.r + c.g + c.b; }

// The tube's surface facing +x and the camera, and its mirror facing -x.
constexpr vec3 kLitSide{0.912f, 0.0f, 0.212f};
constexpr vec3 kDarkSide{-0.912f, 0.0f, 0.212f};

TEST(MeshPixels, AUserMeshLitByAPerParticleLight) {
    LitMesh scene;
    const Image lit = scene.draw();
    EXPECT_EQ(test::renderer().renderer().stats().lights, 1u);
    test::expect_reference("lit_mesh", lit);

    LitMesh unlit;
    unlit.light_look.light.mode = LightMode::none;
    const Image dark = unlit.draw();

    // The side facing the light gains light, most of it in the light's colour (red).
    const Rgba8 a = pixel_at(lit, scene.view.camera, kLitSide), a0 = pixel_at(dark, scene.view.camera, kLitSide);
    EXPECT_GT(a.r, a0.r + 40);
    EXPECT_GT(a.r - a0.r, 2 * (a.b - a0.b));
    EXPECT_GT(a.r, a.b + 40);
    // The side facing away gets none of it; the mesh is drawn there (not background).
    const Rgba8 b = pixel_at(lit, scene.view.camera, kDarkSide), b0 = pixel_at(dark, scene.view.camera, kDarkSide);
    EXPECT_EQ(sum(b), sum(b0));
    EXPECT_GT(sum(b), 60);
    EXPECT_LE(std::abs(b.r - b.b), 2);  // grey: white albedo under the white key light only
    EXPECT_GT(sum(a), sum(b));
}

TEST(MeshPixels, SpecularMakesAHighlight) {
    LitMesh shiny;
    const Image with = shiny.draw();
    LitMesh matte;
    matte.light_look.light.specular = 0.0f;
    const Image without = matte.draw();

    // Specular only adds light, in a small spot on the lit side.
    int most = 0, gained = 0, drawn = 0;
    vec3 where{0.0f};
    for (int y = 0; y < with.height; ++y) {
        for (int x = 0; x < with.width; ++x) {
            const int gain = sum(with.at(x, y)) - sum(without.at(x, y));
            EXPECT_GE(gain, 0) << "at " << x << ", " << y;
            if (sum(without.at(x, y)) > 0) ++drawn;
            if (gain > most) most = gain, where = {static_cast<float>(x), static_cast<float>(y), 0.0f};
        }
    }
    for (int y = 0; y < with.height; ++y) {
        for (int x = 0; x < with.width; ++x) gained += sum(with.at(x, y)) - sum(without.at(x, y)) > most / 2;
    }
    EXPECT_GT(most, 60);
    EXPECT_LT(gained, drawn / 10);  // a highlight, not a brighter mesh
    const vec3 lit_pixel = project_to_pixel(shiny.view.camera, kLitSide, with.width, with.height);
    EXPECT_GT(where.x, static_cast<float>(with.width) / 2.0f);  // on the light's side (+x is right)
    EXPECT_LT(std::abs(where.x - lit_pixel.x), 20.0f);
}

TEST(MeshPixels, FitToUnitDrawsAnyFileAtTheLooksScale) {
    LitMesh small;
    LitMesh big;
    // The same torus in centimetres-to-metres: a hundred times larger.
    std::vector<vec3> p(small.mesh_look.mesh.geometry->positions().begin(),
                        small.mesh_look.mesh.geometry->positions().end());
    for (vec3& v : p) v *= 100.0f;
    const auto& g = small.mesh_look.mesh.geometry;
    big.mesh_look.mesh.geometry =
        make_render_mesh(std::move(p), std::vector<std::uint32_t>(g->indices().begin(), g->indices().end()));
    const ImageDifference d = compare(small.draw(), big.draw());
    EXPECT_LE(d.max, 2);
}

// A 30 x 30 grid of particles over the ground, every one a light.
TEST(MeshPixels, TheGroundUnderManyUniqueLights) {
    Particles p;
    for (int i = 0; i < 30; ++i) {
        for (int j = 0; j < 30; ++j)
            p.add({-1.5f + 0.1f * static_cast<float>(i), 0.15f, -1.5f + 0.1f * static_cast<float>(j)});
    }
    RenderDesc look = test::flat_look({0.05f, 0.1f, 0.2f}, Blending::additive, 0.03f);
    look.light.mode = LightMode::unique;
    look.light.color = {0.3f, 0.6f, 1.0f};
    look.light.intensity = 0.01f;
    look.light.specular = 0.5f;
    look.light.attenuation = {1.0f, 0.0f, 4.0f};
    ViewDesc view = test::empty_view();
    view.ground.visible = true;
    view.camera.pitch = 0.5f;
    view.camera.distance = 7.0f;
    const Image image = test::draw(view, {{p.view(), &look}});
    EXPECT_EQ(test::renderer().renderer().stats().lights, 900u);
    EXPECT_EQ(test::renderer().renderer().stats().lights_dropped, 0u);
    test::expect_reference("unique_ground", image);

    // Under the grid the ground is lit, blue like the lights; far off it has
    // its ambient light only (each light's range ends well before).
    const Rgba8 under = pixel_at(image, view.camera, {0.05f, 0.0f, 0.05f});
    const Rgba8 away = pixel_at(image, view.camera, {3.0f, 0.0f, 0.0f});
    ViewDesc plain = view;
    const Image unlit = test::draw(plain, {});
    EXPECT_GT(sum(under), sum(away) + 40);
    EXPECT_GT(under.b - away.b, under.r - away.r);
    EXPECT_EQ(sum(away), sum(pixel_at(unlit, view.camera, {3.0f, 0.0f, 0.0f})));
    EXPECT_GT(sum(away), 0);  // the ground, not the background
}

}  // namespace
}  // namespace mote::render
