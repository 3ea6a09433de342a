// Reference images: a few example scenes simulated by the core and rendered
// at 128x128, compared with PNGs committed under tests/data/render/.
//
// Tolerances and updating: test::expect_reference in reference_support.hpp.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "mote/world.hpp"

#include "reference_support.hpp"
#include "render_support.hpp"

namespace mote::render {
namespace {

struct Scene {
    World world;
    std::vector<EmitterId> ids;
    std::vector<RenderDesc> looks;
    ViewDesc view;

    std::vector<EmitterDraw> draws() const {
        std::vector<EmitterDraw> d;
        for (std::size_t k = 0; k < ids.size(); ++k) d.push_back(emitter_draw(world, ids[k], looks[k]));
        return d;
    }
    void run(int frames) {
        world.play();
        for (int i = 0; i < frames; ++i) world.step(1.0f / 60.0f);
    }
    /// As run(), instance 0 placed at path(t) before each step and every frame
    /// drawn, as a game draws: trails remember what each frame showed.
    void run_drawn(int frames, vec3 (*path)(float)) {
        world.play();
        for (int i = 0; i < frames; ++i) {
            Transform t;
            t.position = path(static_cast<float>(i) / 60.0f);
            world.set_transform(ids[0], t);
            world.step(1.0f / 60.0f);
            test::renderer().render(view, draws());
        }
    }
};

// Sparks from a disc falling into a box: additive, colour over lifetime,
// ground grid, axes, boundary and spawn shape.
void fountain(Scene& s) {
    auto d = std::make_shared<EmitterDesc>();
    d->spawning.rate = 300.0f;
    d->instantiation.lifetime = {Lifetime::Mode::random, 1.5f, 1.0f, 2.0f};
    d->instantiation.shape.type = ShapeType::circle;
    d->instantiation.shape.radius = 0.2f;
    d->instantiation.velocity.mode = InitialVelocity::Mode::per_axis;
    d->instantiation.velocity.per_axis = {FloatValue::random(-1.0f, 1.0f), FloatValue::random(4.0f, 6.0f),
                                          FloatValue::random(-1.0f, 1.0f)};
    d->physics.boundary.type = BoundaryType::box;
    d->physics.boundary.box_min = {-2.0f, 0.0f, -2.0f};
    d->physics.boundary.box_max = {2.0f, 3.0f, 2.0f};
    d->physics.collider.type = ColliderType::point;
    s.ids.push_back(s.world.create_emitter(d));
    RenderDesc look;
    look.color.driver = Driver::lifetime;
    look.color.gradient = {{{0.0f, {1.0f, 0.9f, 0.5f}}, {0.5f, {1.0f, 0.4f, 0.1f}}, {1.0f, {0.3f, 0.05f, 0.0f}}}};
    look.opacity.driver = Driver::lifetime;
    look.opacity.curve = {{{0.0f, 1.0f}, {1.0f, 0.0f}}};
    look.size.scale = vec3{0.12f};
    s.looks.push_back(look);
    s.view.camera.target = {0.0f, 1.2f, 0.0f};
    s.run(60);
}

// Alpha-blended spheres sized by their colliders, coloured by speed, over a
// tilted plane boundary; collider outlines and simulation bounds drawn.
void spheres(Scene& s) {
    auto d = std::make_shared<EmitterDesc>();
    d->spawning.mode = SpawnMode::burst;
    d->spawning.count = 8;
    d->spawning.burst_period = 0.25f;
    d->instantiation.lifetime.mode = Lifetime::Mode::infinite;
    d->instantiation.shape.type = ShapeType::box;
    d->instantiation.shape.position = {0.0f, 2.5f, 0.0f};
    d->instantiation.shape.box_size = {2.0f, 0.5f, 2.0f};
    d->instantiation.velocity.mode = InitialVelocity::Mode::none;
    d->physics.boundary.type = BoundaryType::plane;
    d->physics.boundary.plane_normal = {0.2f, 1.0f, 0.0f};
    d->physics.collider.type = ColliderType::sphere;
    d->physics.collider.radius = FloatValue::random(0.08f, 0.2f);
    s.ids.push_back(s.world.create_emitter(d));
    RenderDesc look;
    look.shape = ParticleShape::sphere;
    look.blending = Blending::alpha;
    look.size.scale = vec3{1.0f};
    look.size.by_collider = true;
    look.color.driver = Driver::speed;
    look.color.range = {0.0f, 5.0f};
    look.color.gradient = {{{0.0f, {0.2f, 0.5f, 1.0f}}, {1.0f, {1.0f, 0.2f, 0.2f}}}};
    look.opacity.base = 0.85f;
    s.looks.push_back(look);
    s.view.debug.colliders = true;
    s.view.debug.bounds = true;
    s.view.debug.axes = false;
    s.view.camera.target = {0.0f, 1.0f, 0.0f};
    s.view.camera.distance = 7.0f;
    s.run(50);
}

// A local-space ring emitter turned on its side, quads facing the emitter's
// transform, lighting the ground with per-particle lights; sphere boundary.
void local_lights(Scene& s) {
    auto d = std::make_shared<EmitterDesc>();
    d->spawning.rate = 120.0f;
    d->instantiation.lifetime = {Lifetime::Mode::fixed, 1.2f, 1.0f, 2.0f};
    d->instantiation.shape.type = ShapeType::ring;
    d->instantiation.shape.radius = 0.8f;
    d->instantiation.velocity.mode = InitialVelocity::Mode::fixed;
    d->instantiation.velocity.fixed = {0.0f, 1.5f, 0.0f};
    d->physics.forces.mode = ForceMode::none;
    d->space.space = SimulationSpace::local;
    d->physics.boundary.type = BoundaryType::sphere;
    d->physics.boundary.sphere_radius = 1.6f;
    d->physics.collider.type = ColliderType::point;
    Transform t;
    t.position = {0.5f, 1.2f, 0.0f};
    t.orientation = glm::angleAxis(std::numbers::pi_v<float> / 2.0f, vec3{0.0f, 0.0f, 1.0f});
    s.ids.push_back(s.world.create_emitter(d, t));
    RenderDesc look;
    look.orientation.mode = Orientation::emitter;
    look.blending = Blending::additive;
    look.size.scale = vec3{0.2f};
    look.color.base = {0.3f, 0.8f, 1.0f};
    look.light.mode = LightMode::per_particle;
    look.light.color = {0.3f, 0.8f, 1.0f};
    look.light.intensity = 0.02f;
    look.light.subsample = 16;
    s.looks.push_back(look);
    s.view.camera.target = {0.0f, 0.8f, 0.0f};
    s.view.camera.distance = 7.0f;
    s.view.camera.pitch = 0.5f;
    s.view.debug.ground_grid = false;
    s.run(45);
}

// A comet: one local-space particle riding an emitter that sweeps across
// the view on an arc, leaving a world-space trail that narrows and fades.
constexpr int kCometFrames = 75;
vec3 comet_path(float t) { return {-1.4f + 2.0f * t, 0.3f * std::sin(2.5f * t), 0.0f}; }

void comet(Scene& s) {
    auto d = std::make_shared<EmitterDesc>();
    d->spawning.mode = SpawnMode::single;
    d->spawning.count = 1;
    d->instantiation.lifetime.mode = Lifetime::Mode::infinite;
    d->instantiation.velocity.mode = InitialVelocity::Mode::none;
    d->physics.forces.mode = ForceMode::none;
    d->physics.boundary.type = BoundaryType::none;
    d->space.space = SimulationSpace::local;
    s.ids.push_back(s.world.create_emitter(d, Transform{}));
    RenderDesc look = test::flat_look({0.4f, 0.8f, 1.0f}, Blending::additive, 0.2f);
    look.trail.mode = TrailMode::trail;
    look.trail.max_time = 0.8f;
    look.trail.max_points = 64;
    look.trail.width = 0.16f;
    look.trail.width_over_trail = {{{0.0f, 1.0f}, {1.0f, 0.3f}}};
    look.trail.color_over_trail = {{{0.0f, {1.0f, 1.0f, 1.0f}}, {1.0f, {1.0f, 0.4f, 0.2f}}}};
    look.trail.opacity_over_trail = {{{0.0f, 1.0f}, {1.0f, 0.0f}}};
    s.looks.push_back(look);
    s.view = test::empty_view();
    s.run_drawn(kCometFrames, comet_path);
}

// A ribbon through sparks rising from an emitter swaying side to side, the
// particles themselves not drawn.
vec3 sway_path(float t) { return {0.9f * std::sin(4.0f * t), -1.2f, 0.0f}; }

void ribbon(Scene& s) {
    auto d = std::make_shared<EmitterDesc>();
    d->spawning.rate = 40.0f;
    d->instantiation.lifetime = {Lifetime::Mode::fixed, 1.4f, 1.0f, 2.0f};
    d->instantiation.velocity.mode = InitialVelocity::Mode::fixed;
    d->instantiation.velocity.fixed = {0.0f, 1.8f, 0.0f};
    d->physics.forces.mode = ForceMode::none;
    d->physics.boundary.type = BoundaryType::none;
    s.ids.push_back(s.world.create_emitter(d, Transform{}));
    RenderDesc look = test::flat_look({1.0f, 0.7f, 0.3f});
    look.trail.mode = TrailMode::ribbon;
    look.trail.draw_particles = false;
    look.trail.width = 0.14f;
    look.trail.color_over_trail = {{{0.0f, {1.0f, 1.0f, 1.0f}}, {1.0f, {0.6f, 0.2f, 1.0f}}}};
    look.trail.opacity_over_trail = {{{0.0f, 1.0f}, {1.0f, 0.2f}}};
    s.looks.push_back(look);
    s.view = test::empty_view();
    s.run_drawn(90, sway_path);
}

struct Case {
    const char* name;
    void (*build)(Scene&);
};

class Reference : public ::testing::TestWithParam<Case> {};

TEST_P(Reference, MatchesTheCommittedImage) {
    const Case& c = GetParam();
    Scene scene;
    c.build(scene);
    const Image image = test::renderer().render(scene.view, scene.draws());
    test::expect_reference(c.name, image);
}

INSTANTIATE_TEST_SUITE_P(Scenes, Reference,
                         ::testing::Values(Case{"fountain", fountain}, Case{"spheres", spheres},
                                           Case{"local_lights", local_lights}, Case{"comet", comet},
                                           Case{"ribbon", ribbon}),
                         [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

int brightness(Rgba8 p) { return p.r + p.g + p.b; }

// What the comet's image shows, whatever the transfer curve the renderer
// writes with: the streak lies behind the emitter along its path, fading
// towards the tail and gone past max_time, with nothing ahead of it.
TEST(TrailImage, TheStreakLiesBehindTheMovingEmitterAndFades) {
    Scene scene;
    comet(scene);
    const Image image = test::renderer().render(scene.view, scene.draws());
    const RenderStats& stats = test::renderer().renderer().stats();
    EXPECT_EQ(stats.trail_draws, 1u);
    EXPECT_EQ(stats.trail_strips, 1u);
    EXPECT_EQ(stats.particle_draws, 1u);
    const OrbitCamera& camera = scene.view.camera;
    const float now = static_cast<float>(kCometFrames - 1) / 60.0f;  // where the last frame put the emitter
    const int background = brightness(test::pixel_at(image, camera, {0.0f, 1.8f, 0.0f}));
    const vec3 head = comet_path(now);
    EXPECT_EQ(brightness(test::pixel_at(image, camera, head + vec3{0.45f, 0.0f, 0.0f})), background) << "ahead";
    EXPECT_EQ(brightness(test::pixel_at(image, camera, comet_path(now - 1.0f))), background) << "past max_time";
    int last = brightness(test::pixel_at(image, camera, head));
    for (const float back : {0.2f, 0.4f, 0.6f}) {
        const int here = brightness(test::pixel_at(image, camera, comet_path(now - back)));
        EXPECT_GT(here, background) << back << " s behind";
        EXPECT_LT(here, last) << back << " s behind";
        last = here;
    }
}

// Stop and play start the emitter's clock and spawn ids over: the comet's
// new particle (id 0 again) must not be joined to the old streak.
TEST(TrailImage, StopAndPlayLeaveNoStaleStreak) {
    Scene scene;
    comet(scene);
    const OrbitCamera& camera = scene.view.camera;
    const float before = static_cast<float>(kCometFrames - 1) / 60.0f;
    scene.world.stop();
    scene.world.play();
    for (int i = 0; i < 3; ++i) {
        Transform t;
        t.position = comet_path(0.0f);
        scene.world.set_transform(scene.ids[0], t);
        scene.world.step(1.0f / 60.0f);
        test::renderer().render(scene.view, scene.draws());
    }
    const Image image = test::renderer().render(scene.view, scene.draws());
    const int background = brightness(test::pixel_at(image, camera, {0.0f, 1.8f, 0.0f}));
    EXPECT_GT(brightness(test::pixel_at(image, camera, comet_path(0.0f))), background) << "the new particle";
    for (const float back : {0.0f, 0.2f, 0.4f, 0.6f}) {
        EXPECT_EQ(brightness(test::pixel_at(image, camera, comet_path(before - back))), background)
            << "the old streak, " << back << " s behind where it ended";
    }
}

// The ribbon joins neighbours in spawn order: the pixels half-way between
// consecutive particles are lit, with the particles themselves not drawn.
TEST(TrailImage, TheRibbonJoinsNeighboursInSpawnOrder) {
    Scene scene;
    ribbon(scene);
    const Image image = test::renderer().render(scene.view, scene.draws());
    const RenderStats& stats = test::renderer().renderer().stats();
    EXPECT_EQ(stats.particle_draws, 0u);
    EXPECT_EQ(stats.trail_draws, 1u);
    EXPECT_EQ(stats.trail_strips, 1u);
    const ParticleView p = scene.world.particles(scene.ids[0]);
    ASSERT_GT(p.size(), 20u);
    const OrbitCamera& camera = scene.view.camera;
    const int background = brightness(test::pixel_at(image, camera, {-1.8f, 1.8f, 0.0f}));
    for (std::size_t i = 0; i + 1 < p.size(); i += 3) {
        const vec3 mid = 0.5f * (p.world_position(i) + p.world_position(i + 1));
        EXPECT_GT(brightness(test::pixel_at(image, camera, mid)), background) << i;
    }
}

}  // namespace
}  // namespace mote::render
