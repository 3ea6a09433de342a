// The shader's colour, opacity and size agree with the CPU's color_at /
// opacity_at / size_at (which the editor shows), through pixels.

#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "mote/render/particle_look.hpp"

#include "render_support.hpp"

namespace mote::render {
namespace {

using test::draw;
using test::empty_view;
using test::flat_look;
using test::Particles;
using test::pixel_at;

TEST(Look, ColourOverLifetimeMatchesTheCpu) {
    // Three particles at ages 0, 0.5 and 1 of a 2 s life: red, yellow-ish, blue.
    Particles p;
    p.lifetime = 2.0f;
    p.time = 2.0;
    p.add({-1.2f, 0.0f, 0.0f}, vec3{0.0f}, 2.0f);
    p.add({0.0f, 0.0f, 0.0f}, vec3{0.0f}, 1.0f);
    p.add({1.2f, 0.0f, 0.0f}, vec3{0.0f}, 0.0f);
    RenderDesc look = flat_look({1.0f, 1.0f, 1.0f}, Blending::additive, 0.8f);
    look.color.driver = Driver::lifetime;
    look.color.gradient = {{{0.0f, {1.0f, 0.0f, 0.0f}}, {0.5f, {0.5f, 0.5f, 0.0f}}, {1.0f, {0.0f, 0.0f, 1.0f}}}};
    const ViewDesc view = empty_view();
    const Image image = draw(view, {{p.view(), &look}});
    const ParticleView v = p.view();
    for (std::size_t i = 0; i < v.size(); ++i) {
        const vec3 expected = color_at(look, v, i);
        const Rgba8 c = pixel_at(image, view.camera, v.world_position(i));
        EXPECT_NEAR(c.r, test::channel(expected.x), 14) << i;
        EXPECT_NEAR(c.g, test::channel(expected.y), 14) << i;
        EXPECT_NEAR(c.b, test::channel(expected.z), 14) << i;
    }
}

TEST(Look, InvertedOpacityOverSpeedFadesTheSlowOnes) {
    Particles p;
    p.add({-0.8f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f});  // slow: opacity 1 - 1 = 0
    p.add({0.8f, 0.0f, 0.0f}, {0.0f, 0.0f, 4.0f});   // fast: 1 - 0 = 1
    RenderDesc look = flat_look({1.0f, 1.0f, 1.0f});
    look.opacity.driver = Driver::speed;
    look.opacity.range = {0.0f, 4.0f};
    look.opacity.curve = {{{0.0f, 1.0f}, {1.0f, 0.0f}}};
    look.opacity.invert = true;
    const ParticleView v = p.view();
    EXPECT_FLOAT_EQ(opacity_at(look, v, 0), 0.0f);
    EXPECT_FLOAT_EQ(opacity_at(look, v, 1), 1.0f);
    const ViewDesc view = empty_view();
    const Image image = draw(view, {{v, &look}});
    EXPECT_LT(pixel_at(image, view.camera, v.world_position(0)).r, 3);
    EXPECT_GT(pixel_at(image, view.camera, v.world_position(1)).r, 230);
}

TEST(Look, SizeByColliderAndOverLifetime) {
    Particles p;
    p.radius = 0.5f;
    p.lifetime = 1.0f;
    p.time = 0.5;
    p.add({0.0f, 0.0f, 0.0f});
    RenderDesc look = flat_look({1.0f, 1.0f, 1.0f}, Blending::alpha, 1.0f);
    look.shape = ParticleShape::cube;
    look.size.by_collider = true;                              // 1 m cube ...
    look.size.over_lifetime = {{{0.0f, 1.0f}, {1.0f, 3.0f}}};  // ... times 2 at half its life
    const vec3 size = size_at(look, p.view(), 0);
    EXPECT_FLOAT_EQ(size.x, 2.0f);
    const ViewDesc view = empty_view();
    const Image image = draw(view, {{p.view(), &look}});
    EXPECT_GT(pixel_at(image, view.camera, {0.9f, 0.0f, 1.0f}).r, 60);  // inside the 2 m cube's face
    EXPECT_LT(pixel_at(image, view.camera, {1.2f, 0.0f, 1.0f}).r, 5);   // outside it
}

TEST(Look, PngTextureAndAWarningForAMissingOne) {
    // A 2x2 texture: left column red, right column blue, fully opaque.
    Image texture(2, 2);
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 2; ++x) {
            std::uint8_t* px = &texture.pixels[static_cast<std::size_t>((y * 2 + x) * 4)];
            px[0] = x == 0 ? 255 : 0;
            px[2] = x == 0 ? 0 : 255;
            px[3] = 255;
        }
    }
    const std::string path = (std::filesystem::temp_directory_path() / "mote_look_texture.png").string();
    ASSERT_EQ(write_png(path, texture), "");
    Particles p;
    p.add({0.0f, 0.0f, 0.0f});
    RenderDesc look = flat_look({1.0f, 1.0f, 1.0f}, Blending::alpha, 2.0f);
    look.texture.kind = TextureDesc::Kind::png;
    look.texture.path = path;
    const ViewDesc view = empty_view();
    const Image image = draw(view, {{p.view(), &look}});
    std::filesystem::remove(path);
    const Rgba8 left = pixel_at(image, view.camera, {-0.7f, 0.0f, 0.0f});
    const Rgba8 right = pixel_at(image, view.camera, {0.7f, 0.0f, 0.0f});
    EXPECT_GT(left.r, 200);
    EXPECT_LT(left.b, 40);
    EXPECT_GT(right.b, 200);
    EXPECT_LT(right.r, 40);

    look.texture.path = "/nonexistent/mote_texture.png";
    const Image fallback = draw(view, {{p.view(), &look}});
    EXPECT_GT(pixel_at(fallback, view.camera, vec3{0.0f}).r, 200);  // the soft disc instead
    const auto warnings = test::renderer().renderer().warnings();
    ASSERT_FALSE(warnings.empty());
    EXPECT_NE(warnings.back().find("/nonexistent/mote_texture.png"), std::string::npos);
}

}  // namespace
}  // namespace mote::render
