// Version 7's rotation, size and tint per particle, on pixels: a wide quad
// turned a quarter covers the other axis, meshes turn about their spin axis,
// velocity-stretched quads ignore the angle, the per-axis and by-speed curves
// and the size multiplier resize, the tint colours; and the CPU mirror in
// particle_look.hpp agrees with what the shader drew.

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "mote/render/culling.hpp"
#include "mote/render/particle_look.hpp"

#include "render_support.hpp"

namespace mote::render {
namespace {

using test::draw;
using test::empty_view;
using test::opaque_look;
using test::Particles;
using test::pixel_at;

constexpr float kQuarter = 0.5f * std::numbers::pi_v<float>;

// One particle at the origin with the version 7 columns given (empty: not stored).
struct Spun {
    Particles p;
    std::vector<float> rotation, scale;
    std::vector<std::uint32_t> tint;
    explicit Spun(vec3 velocity = vec3{0.0f}) { p.add(vec3{0.0f}, velocity); }
    ParticleView view() const {
        ParticleView v = p.view();
        if (!rotation.empty()) v.rotation = {rotation, 0.0f};
        if (!scale.empty()) v.scale = {scale, 1.0f};
        v.color = tint;
        return v;
    }
};

// Whether the pixel over a world point is drawn (the opaque white look on black).
bool lit(const Image& image, vec3 at) { return pixel_at(image, empty_view().camera, at).r > 128; }

// A 1.2 m x 0.2 m white quad: along x unturned, along y a quarter turn on.
TEST(SpinPixels, AQuarterTurnPutsAWideQuadAlongTheOtherAxis) {
    RenderDesc look = opaque_look({1.0f, 1.0f, 1.0f});
    look.size.scale = {1.2f, 0.2f, 1.0f};
    Spun s;
    const ViewDesc view = empty_view();
    const Image flat = draw(view, {{s.view(), &look}});
    EXPECT_TRUE(lit(flat, {0.5f, 0.0f, 0.0f}));
    EXPECT_FALSE(lit(flat, {0.0f, 0.5f, 0.0f}));
    s.rotation = {kQuarter};
    const Image turned = draw(view, {{s.view(), &look}});
    EXPECT_FALSE(lit(turned, {0.5f, 0.0f, 0.0f}));
    EXPECT_TRUE(lit(turned, {0.0f, 0.5f, 0.0f}));
    EXPECT_TRUE(lit(turned, {0.0f, -0.5f, 0.0f}));
    // An eighth of a turn: along the diagonal, neither axis.
    s.rotation = {0.5f * kQuarter};
    const Image diagonal = draw(view, {{s.view(), &look}});
    EXPECT_TRUE(lit(diagonal, {0.35f, 0.35f, 0.0f}));
    EXPECT_FALSE(lit(diagonal, {0.5f, 0.0f, 0.0f}));
    EXPECT_FALSE(lit(diagonal, {0.0f, 0.5f, 0.0f}));
}

// The emitter and custom orientations turn the quad in its own plane too.
TEST(SpinPixels, FixedOrientationsTurnInTheirPlane) {
    RenderDesc look = opaque_look({1.0f, 1.0f, 1.0f});
    look.size.scale = {1.2f, 0.2f, 1.0f};
    look.orientation.mode = Orientation::custom;
    look.orientation.direction = {0.0f, 0.0f, 1.0f};  // facing the camera
    Spun s;
    s.rotation = {kQuarter};
    const Image image = draw(empty_view(), {{s.view(), &look}});
    EXPECT_TRUE(lit(image, {0.0f, 0.5f, 0.0f}) || lit(image, {0.0f, -0.5f, 0.0f}));
    EXPECT_FALSE(lit(image, {0.5f, 0.0f, 0.0f}));
}

// Stretched along the velocity (up), the angle changes nothing.
TEST(SpinPixels, VelocityStretchedQuadsIgnoreTheAngle) {
    RenderDesc look = opaque_look({1.0f, 1.0f, 1.0f}, Blending::alpha, 0.2f);
    look.orientation.mode = Orientation::velocity;
    look.orientation.stretch = 0.1f;  // 0.2 m + 1 m long
    Spun s({0.0f, 10.0f, 0.0f});
    const ViewDesc view = empty_view();
    const Image still = draw(view, {{s.view(), &look}});
    s.rotation = {kQuarter};
    const Image turned = draw(view, {{s.view(), &look}});
    EXPECT_TRUE(lit(turned, {0.0f, 0.4f, 0.0f}));
    EXPECT_FALSE(lit(turned, {0.4f, 0.0f, 0.0f}));
    EXPECT_EQ(turned.pixels, still.pixels);
    EXPECT_EQ(rotation_at(look, s.view(), 0), 0.0f);
}

// A long cube (1.2 x 0.2 x 0.2): a quarter turn about z stands it up, about
// x (its own length) leaves its outline as it was.
TEST(SpinPixels, MeshesTurnAboutTheSpinAxis) {
    RenderDesc look = opaque_look({1.0f, 1.0f, 1.0f}, Blending::alpha);
    look.shape = ParticleShape::cube;
    look.size.scale = {1.2f, 0.2f, 0.2f};
    Spun s;
    s.rotation = {kQuarter};
    const ViewDesc view = empty_view();
    auto lit_mesh = [&](const Image& image, vec3 at) { return pixel_at(image, view.camera, at).r > 20; };
    look.orientation.spin_axis = {0.0f, 0.0f, 2.0f};  // not unit: normalised
    const Image about_z = draw(view, {{s.view(), &look}});
    EXPECT_TRUE(lit_mesh(about_z, {0.0f, 0.45f, 0.1f}));
    EXPECT_FALSE(lit_mesh(about_z, {0.45f, 0.0f, 0.1f}));
    look.orientation.spin_axis = {1.0f, 0.0f, 0.0f};
    const Image about_x = draw(view, {{s.view(), &look}});
    EXPECT_TRUE(lit_mesh(about_x, {0.45f, 0.0f, 0.1f}));
    EXPECT_FALSE(lit_mesh(about_x, {0.0f, 0.45f, 0.1f}));
    EXPECT_EQ(spin_axis_at(look, s.view(), 0), vec3(1.0f, 0.0f, 0.0f));
}

// x three times as large over the whole life: a 0.4 m square becomes 1.2 m wide.
TEST(SpinPixels, PerAxisSizeMakesAWideQuad) {
    RenderDesc look = opaque_look({1.0f, 1.0f, 1.0f}, Blending::alpha, 0.4f);
    Spun s;
    s.p.lifetime = 2.0f;
    const ViewDesc view = empty_view();
    EXPECT_FALSE(lit(draw(view, {{s.view(), &look}}), {0.5f, 0.0f, 0.0f}));
    look.size.over_lifetime_x.keys = {{0.0f, 3.0f}};
    const Image wide = draw(view, {{s.view(), &look}});
    EXPECT_TRUE(lit(wide, {0.5f, 0.0f, 0.0f}));
    EXPECT_FALSE(lit(wide, {0.0f, 0.3f, 0.0f}));
    const vec3 size = size_at(look, s.view(), 0);
    EXPECT_FLOAT_EQ(size.x, 1.2f);
    EXPECT_FLOAT_EQ(size.y, 0.4f);
}

// by_speed 1 -> 3 over 0 .. 10 m/s, and the particle's own multiplier.
TEST(SpinPixels, SizeBySpeedAndTheParticlesMultiplierGrowTheQuad) {
    RenderDesc look = opaque_look({1.0f, 1.0f, 1.0f}, Blending::alpha, 0.4f);
    look.size.by_speed.keys = {{0.0f, 1.0f}, {1.0f, 3.0f}};
    look.size.speed_range = {0.0f, 10.0f};
    const ViewDesc view = empty_view();
    Spun slow;
    EXPECT_FALSE(lit(draw(view, {{slow.view(), &look}}), {0.0f, 0.4f, 0.0f}));
    Spun fast({5.0f, 0.0f, 0.0f});  // t = 0.5: x 2, 0.8 m
    EXPECT_FLOAT_EQ(size_at(look, fast.view(), 0).y, 0.8f);
    const Image grown = draw(view, {{fast.view(), &look}});
    EXPECT_TRUE(lit(grown, {0.0f, 0.35f, 0.0f}));
    EXPECT_FALSE(lit(grown, {0.0f, 0.45f, 0.0f}));
    slow.scale = {2.5f};  // 1 m
    EXPECT_FLOAT_EQ(size_at(look, slow.view(), 0).x, 1.0f);
    const Image scaled = draw(view, {{slow.view(), &look}});
    EXPECT_TRUE(lit(scaled, {0.0f, 0.45f, 0.0f}));
    EXPECT_FALSE(lit(scaled, {0.0f, 0.55f, 0.0f}));
}

// The tint multiplies colour and opacity: red on white is red; half-opaque
// green over black is half green.
TEST(SpinPixels, TheTintColoursThePixels) {
    const RenderDesc look = opaque_look({1.0f, 1.0f, 1.0f});
    const ViewDesc view = empty_view();
    Spun s;
    s.tint = {0xff0000ffu};  // red, opaque (red in the low byte)
    const Rgba8 red = pixel_at(draw(view, {{s.view(), &look}}), view.camera, vec3{0.0f});
    EXPECT_GT(red.r, 250);
    EXPECT_LT(red.g, 3);
    EXPECT_LT(red.b, 3);
    EXPECT_EQ(color_at(look, s.view(), 0), vec3(1.0f, 0.0f, 0.0f));
    s.tint = {0x8000ff00u};  // green, alpha 128
    const Rgba8 green = pixel_at(draw(view, {{s.view(), &look}}), view.camera, vec3{0.0f});
    const float alpha = 128.0f / 255.0f;
    EXPECT_NEAR(opacity_at(look, s.view(), 0), alpha, 1e-6f);
    EXPECT_NEAR(green.g, test::channel(alpha), 3);
    EXPECT_LT(green.r, 3);
}

// The shader's random axis is the CPU's: a long cube turned about
// random_spin_axis(id) by the look's random axis and by that axis given
// outright draw the same picture, unlike the unturned cube.
TEST(SpinPixels, TheShadersRandomAxisIsTheCpusOne) {
    RenderDesc look = opaque_look({1.0f, 1.0f, 1.0f}, Blending::alpha);
    look.shape = ParticleShape::cube;
    look.size.scale = {1.2f, 0.3f, 0.3f};
    Spun s;
    s.p.id = {7};
    s.rotation = {1.1f};
    const ViewDesc view = empty_view();
    look.orientation.random_spin_axis = true;
    const Image random = draw(view, {{s.view(), &look}});
    look.orientation.random_spin_axis = false;
    look.orientation.spin_axis = random_spin_axis(7);
    const Image given = draw(view, {{s.view(), &look}});
    s.rotation = {0.0f};
    const Image still = draw(view, {{s.view(), &look}});
    auto differing = [](const Image& a, const Image& b) {
        int count = 0;
        for (std::size_t k = 0; k < a.pixels.size(); k += 4) count += std::abs(int(a.pixels[k]) - int(b.pixels[k])) > 8;
        return count;
    };
    EXPECT_LT(differing(random, given), 20);  // a few edge pixels for sin and cos's last bits
    EXPECT_GT(differing(random, still), 300);
}

TEST(SpinLook, RandomSpinAxesAreUnitDeterministicAndSpread) {
    vec3 sum{0.0f};
    for (std::uint32_t id = 0; id < 2000; ++id) {
        const vec3 a = random_spin_axis(id);
        ASSERT_NEAR(glm::length(a), 1.0f, 1e-5f) << id;
        ASSERT_EQ(a, random_spin_axis(id));
        sum += a;
    }
    EXPECT_LT(glm::length(sum / 2000.0f), 0.06f);  // no preferred direction (about 0.022 expected)
    RenderDesc look;
    look.shape = ParticleShape::cube;
    look.orientation.random_spin_axis = true;
    Spun s;
    EXPECT_EQ(spin_axis_at(look, s.view(), 0), random_spin_axis(0));
    look.shape = ParticleShape::quad;
    EXPECT_EQ(spin_axis_at(look, s.view(), 0), vec3(0.0f, 0.0f, 1.0f));  // quads turn in their plane
}

TEST(SpinLook, TheReachCoversThePerAxisAndSpeedPeaksAndTheSizeMultiplier) {
    RenderDesc look;
    look.size.scale = vec3{0.2f};
    const float base = drawn_reach(look, nullptr, 0.0f);
    EXPECT_NEAR(base, 0.1f * std::sqrt(3.0f), 1e-6f);
    look.size.over_lifetime_y.keys = {{0.0f, 1.0f}, {0.5f, 4.0f}, {1.0f, 0.0f}};
    EXPECT_NEAR(drawn_reach(look, nullptr, 0.0f), 4.0f * base, 1e-5f);
    look.size.by_speed.keys = {{0.0f, 0.5f}, {1.0f, 2.0f}};
    EXPECT_NEAR(drawn_reach(look, nullptr, 0.0f), 8.0f * base, 1e-5f);
    EmitterDesc emitter;
    emitter.instantiation.size.enabled = true;
    emitter.instantiation.size.value = FloatValue::random(0.5f, 3.0f);
    EXPECT_NEAR(drawn_reach(look, &emitter, 0.0f), 24.0f * base, 1e-4f);
}

TEST(SpinLook, ValidationNamesTheNewFields) {
    auto has = [](const RenderDesc& look, const std::string& path) {
        const std::vector<Problem> problems = validate(look);
        return std::any_of(problems.begin(), problems.end(),
                           [&](const Problem& p) { return p.path.starts_with(path); });
    };
    RenderDesc look;
    EXPECT_TRUE(validate(look).empty());
    look.orientation.spin_axis = vec3{0.0f};
    EXPECT_TRUE(has(look, "orientation.spin_axis"));
    look.orientation.random_spin_axis = true;  // the axis is not used
    EXPECT_FALSE(has(look, "orientation.spin_axis"));
    look.size.over_lifetime_y.keys = {{0.0f, -1.0f}};
    EXPECT_TRUE(has(look, "size.over_lifetime_y"));
    look.size.over_lifetime_y.keys.clear();
    look.size.speed_range = {2.0f, 2.0f};
    EXPECT_FALSE(has(look, "size.speed_range"));  // no by_speed keys: the range is not used
    look.size.by_speed.keys = {{0.0f, 1.0f}};
    EXPECT_TRUE(has(look, "size.speed_range"));
}

}  // namespace
}  // namespace mote::render
