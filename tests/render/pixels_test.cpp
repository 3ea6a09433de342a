// Direct checks on rendered pixels: background where nothing is, the
// particle's colour where the simulation puts it, blending, local space,
// orientation, meshes and debug geometry where it belongs.

#include <cstdlib>
#include <memory>

#include <gtest/gtest.h>

#include "mote/render/debug_lines.hpp"
#include "mote/world.hpp"

#include "render_support.hpp"

namespace mote::render {
namespace {

using test::channel;
using test::draw;
using test::empty_view;
using test::flat_look;
using test::Particles;
using test::pixel_at;

// Colour channels within `tolerance` levels of an expected linear colour.
::testing::AssertionResult near_color(Rgba8 got, vec3 expected, int tolerance) {
    const int e[3] = {channel(expected.x), channel(expected.y), channel(expected.z)};
    const int g[3] = {got.r, got.g, got.b};
    for (int c = 0; c < 3; ++c) {
        if (std::abs(g[c] - e[c]) > tolerance) {
            return ::testing::AssertionFailure() << "got (" << g[0] << ", " << g[1] << ", " << g[2] << "), expected ("
                                                 << e[0] << ", " << e[1] << ", " << e[2] << ") within " << tolerance;
        }
    }
    return ::testing::AssertionSuccess();
}

// The soft disc's mipmapped centre is a little under 1, and llvmpipe rounds:
// a particle's centre pixel is its colour within this many levels.
constexpr int kCentreTolerance = 14;

TEST(Pixels, BackgroundWhereNothingIsDrawn) {
    ViewDesc view = empty_view();
    view.background = {0.2f, 0.4f, 0.6f};
    const Image image = draw(view, {});
    for (int y = 0; y < image.height; y += 7) {
        for (int x = 0; x < image.width; x += 7)
            ASSERT_TRUE(near_color(image.at(x, y), view.background, 1)) << x << "," << y;
    }
}

TEST(Pixels, ParticleColourAtItsPositionAndBackgroundAway) {
    Particles p;
    p.add({0.8f, 0.5f, 0.0f});
    const RenderDesc look = flat_look({1.0f, 0.5f, 0.25f});
    const ViewDesc view = empty_view();
    const Image image = draw(view, {{p.view(), &look}});
    EXPECT_TRUE(near_color(pixel_at(image, view.camera, {0.8f, 0.5f, 0.0f}), look.color.base, kCentreTolerance));
    EXPECT_TRUE(near_color(pixel_at(image, view.camera, {-0.8f, -0.5f, 0.0f}), vec3{0.0f}, 0));
}

// A fountain simulated by the core: every particle's world position is lit.
TEST(Pixels, ParticlesWhereTheSimulationPutsThem) {
    auto desc = std::make_shared<EmitterDesc>();
    desc->spawning.mode = SpawnMode::single;
    desc->spawning.count = 12;
    desc->playback.loop = false;
    desc->instantiation.lifetime.mode = Lifetime::Mode::infinite;
    desc->instantiation.shape.type = ShapeType::box;
    desc->instantiation.shape.box_size = {3.0f, 2.0f, 0.0f};
    desc->instantiation.velocity.mode = InitialVelocity::Mode::none;
    desc->physics.forces.mode = ForceMode::none;
    World world;
    const EmitterId id = world.create_emitter(desc);
    world.play();
    world.step(1.0f / 60.0f);
    ASSERT_EQ(world.stats(id).alive, 12u);

    const RenderDesc look = flat_look({0.2f, 1.0f, 0.4f}, Blending::additive, 0.15f);
    const ViewDesc view = empty_view();
    const Image image = draw(view, {emitter_draw(world, id, look)});
    const ParticleView particles = world.particles(id);
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const Rgba8 c = pixel_at(image, view.camera, particles.world_position(i));
        EXPECT_GT(c.g, 150) << "particle " << i;
        EXPECT_GT(c.g, c.r);
    }
}

TEST(Pixels, AdditiveAddsAndAlphaCoversInDepthOrder) {
    // Red behind green, both at the image centre.
    Particles back, front;
    back.add({0.0f, 0.0f, -1.0f});
    front.add({0.0f, 0.0f, 0.0f});
    Particles both;  // one emitter, listed front first: alpha sorting must reorder
    both.add({0.0f, 0.0f, 0.0f});
    both.add({0.0f, 0.0f, -1.0f});
    const ViewDesc view = empty_view();
    const vec3 centre{0.0f};

    RenderDesc red = flat_look({1.0f, 0.0f, 0.0f});
    RenderDesc green = flat_look({0.0f, 1.0f, 0.0f});
    const Image additive = draw(view, {{back.view(), &red}, {front.view(), &green}});
    EXPECT_TRUE(near_color(pixel_at(additive, view.camera, centre), {1.0f, 1.0f, 0.0f}, kCentreTolerance));

    red.blending = green.blending = Blending::alpha;
    red.opacity.base = green.opacity.base = 0.75f;
    const Image alpha = draw(view, {{back.view(), &red}, {front.view(), &green}});
    // green over (red over black): (0.75 * 0.25, 0.75, 0), the texture's alpha a little under 1.
    const Rgba8 c = pixel_at(alpha, view.camera, centre);
    EXPECT_TRUE(near_color(c, {0.1875f, 0.75f, 0.0f}, kCentreTolerance));
    EXPECT_GT(c.g, c.r + 80);  // 225 against 119 once sRGB-encoded

    // One emitter with mixed colours: a colour over distance makes the front
    // one green and the back one red; sorted, the front still wins.
    RenderDesc mixed = flat_look({1.0f, 1.0f, 1.0f}, Blending::alpha);
    mixed.opacity.base = 0.75f;
    mixed.color.driver = Driver::distance;
    mixed.color.range = {0.0f, 1.0f};
    mixed.color.gradient = {{{0.0f, {0.0f, 1.0f, 0.0f}}, {1.0f, {1.0f, 0.0f, 0.0f}}}};
    const Image sorted = draw(view, {{both.view(), &mixed}});
    EXPECT_TRUE(near_color(pixel_at(sorted, view.camera, centre), {0.1875f, 0.75f, 0.0f}, kCentreTolerance));
}

TEST(Pixels, LocalSpaceParticlesFollowTheTransform) {
    Particles p;
    p.add({0.0f, 0.0f, 0.0f});
    p.space = SimulationSpace::local;
    p.transform.position = {1.0f, -0.5f, 0.0f};
    const RenderDesc look = flat_look({1.0f, 1.0f, 1.0f});
    const ViewDesc view = empty_view();
    const Image image = draw(view, {{p.view(), &look}});
    EXPECT_TRUE(near_color(pixel_at(image, view.camera, {1.0f, -0.5f, 0.0f}), vec3{1.0f}, kCentreTolerance));
    EXPECT_TRUE(near_color(pixel_at(image, view.camera, {0.0f, 0.0f, 0.0f}), vec3{0.0f}, 0));
}

TEST(Pixels, CustomDirectionEdgeOnIsInvisibleAndFaceOnIsDrawn) {
    Particles p;
    p.add({0.0f, 0.0f, 0.0f});
    RenderDesc look = flat_look({1.0f, 1.0f, 1.0f});
    look.orientation.mode = Orientation::custom;
    look.orientation.direction = {1.0f, 0.0f, 0.0f};  // the camera looks along -z: the quad is edge-on
    const ViewDesc view = empty_view();
    EXPECT_LT(pixel_at(draw(view, {{p.view(), &look}}), view.camera, vec3{0.0f}).r, 40);
    look.orientation.direction = {0.0f, 0.0f, 1.0f};
    EXPECT_GT(pixel_at(draw(view, {{p.view(), &look}}), view.camera, vec3{0.0f}).r, 200);
}

TEST(Pixels, VelocityStretchLengthensAlongTheVelocity) {
    Particles p;
    p.add({0.0f, 0.0f, 0.0f}, {0.0f, 10.0f, 0.0f});
    RenderDesc look = flat_look({1.0f, 1.0f, 1.0f}, Blending::additive, 0.2f);
    look.orientation.mode = Orientation::velocity;
    look.orientation.stretch = 0.12f;  // 0.2 m + 1.2 m long
    const ViewDesc view = empty_view();
    const Image image = draw(view, {{p.view(), &look}});
    EXPECT_GT(pixel_at(image, view.camera, {0.0f, 0.35f, 0.0f}).r, 100);  // along the velocity
    EXPECT_LT(pixel_at(image, view.camera, {0.35f, 0.0f, 0.0f}).r, 10);   // across it
}

TEST(Pixels, MeshesAreSolidAndShaded) {
    Particles p;
    p.add({0.0f, 0.0f, 0.0f});
    RenderDesc look = flat_look({1.0f, 1.0f, 1.0f}, Blending::alpha, 1.0f);
    look.shape = ParticleShape::cube;
    const ViewDesc view = empty_view();
    const Image image = draw(view, {{p.view(), &look}});
    // A unit cube seen face-on fills the pixel 0.45 m off centre (a sprite's soft edge would not).
    const Rgba8 side = pixel_at(image, view.camera, {0.45f, 0.45f, 0.5f});
    EXPECT_GT(side.r, 60);
    EXPECT_EQ(side.r, side.g);
    look.shape = ParticleShape::sphere;
    const Image sphere = draw(view, {{p.view(), &look}});
    EXPECT_GT(pixel_at(sphere, view.camera, {0.0f, 0.0f, 0.5f}).r, 60);
    EXPECT_LT(pixel_at(sphere, view.camera, {0.45f, 0.45f, 0.5f}).r, 5);  // outside the ball
}

TEST(Pixels, DebugBoxBoundaryIsDrawnWhereTheBoundaryIs) {
    EmitterDesc desc;
    desc.physics.boundary.type = BoundaryType::box;
    desc.physics.boundary.box_min = {-1.0f, -1.0f, -1.0f};
    desc.physics.boundary.box_max = {1.0f, 1.0f, 1.0f};
    desc.instantiation.shape.type = ShapeType::point;
    Particles none;
    ViewDesc view = empty_view();
    view.camera.distance = 6.0f;
    view.camera.yaw = 0.3f;
    view.camera.pitch = 0.3f;
    view.debug.boundary = true;
    const Image image = draw(view, {{none.view(), nullptr, &desc, nullptr}});
    // Midpoints of edges: the line covers the pixel they project to, or a neighbour.
    auto lit_near = [&](vec3 world) {
        const vec3 q = project_to_pixel(view.camera, world, image.width, image.height);
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                const Rgba8 c = image.at(static_cast<int>(q.x) + dx, static_cast<int>(q.y) + dy);
                // Debug colours are display colours: drawn as they are whatever the output.
                const vec3 shown = debug_colors::boundary;
                if (std::abs(c.r - test::linear_channel(shown.x)) <= 2 &&
                    std::abs(c.g - test::linear_channel(shown.y)) <= 2 &&
                    std::abs(c.b - test::linear_channel(shown.z)) <= 2)
                    return true;
            }
        }
        return false;
    };
    EXPECT_TRUE(lit_near({0.0f, 1.0f, 1.0f}));
    EXPECT_TRUE(lit_near({1.0f, 0.0f, 1.0f}));
    EXPECT_TRUE(lit_near({-1.0f, -1.0f, 0.0f}));
    EXPECT_FALSE(lit_near({0.0f, 0.0f, 0.0f}));  // the inside stays empty
    // Switched off, the boundary is gone.
    view.debug.boundary = false;
    const Image off = draw(view, {{none.view(), nullptr, &desc, nullptr}});
    EXPECT_TRUE(near_color(pixel_at(off, view.camera, {0.0f, 1.0f, 1.0f}), vec3{0.0f}, 0));
}

TEST(Pixels, EmitterLightBrightensTheGroundUnderIt) {
    Particles p;
    p.add({0.0f, 1.0f, 0.0f});
    RenderDesc look = flat_look({1.0f, 1.0f, 1.0f}, Blending::additive, 0.01f);
    look.light.mode = LightMode::emitter;
    look.light.color = {1.0f, 0.5f, 0.2f};
    look.light.intensity = 2.0f;
    look.light.offset = {0.0f, 0.5f, 0.0f};
    ViewDesc view = empty_view();
    view.ground.visible = true;
    view.camera.pitch = 0.6f;
    view.camera.target = {0.0f, 0.0f, 0.0f};
    const Image lit = draw(view, {{p.view(), &look}});
    EXPECT_EQ(test::renderer().renderer().stats().lights, 1u);
    look.light.mode = LightMode::none;
    const Image unlit = draw(view, {{p.view(), &look}});
    const Rgba8 a = pixel_at(lit, view.camera, {0.0f, 0.0f, 0.0f});
    const Rgba8 b = pixel_at(unlit, view.camera, {0.0f, 0.0f, 0.0f});
    EXPECT_GT(a.r, b.r + 40);
    EXPECT_GT(a.r, a.b);  // warm light
    EXPECT_TRUE(near_color(b, view.ground.color * view.ground.ambient, 1));
}

TEST(Pixels, LightsPastTheFrameBudgetAreDropped) {
    Particles p;
    const std::uint32_t n = kMaxLights / 2 + 100;
    for (std::uint32_t i = 0; i < n; ++i) p.add({0.001f * static_cast<float>(i), 0.5f, 0.0f});
    RenderDesc look = flat_look({1.0f, 1.0f, 1.0f});
    look.light.mode = LightMode::unique;
    ViewDesc view = empty_view();
    view.ground.visible = true;
    draw(view, {{p.view(), &look}, {p.view(), &look}});
    const RenderStats& s = test::renderer().renderer().stats();
    EXPECT_EQ(s.lights, kMaxLights);
    EXPECT_EQ(s.lights_dropped, 2 * n - kMaxLights);
}

}  // namespace
}  // namespace mote::render
