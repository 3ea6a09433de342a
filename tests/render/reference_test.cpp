// Reference images: a few example scenes simulated by the core and rendered
// at 128x128, compared with PNGs committed under tests/data/render/.
//
// Tolerance: the mean absolute difference per channel must stay within
// kMeanTolerance and no channel of any pixel may differ by more than
// kMaxTolerance (both out of 255). llvmpipe is deterministic for one Mesa
// build on one CPU, so these normally compare equal; the margins absorb what
// differs between machines: llvmpipe's SIMD width (LP_NATIVE_VECTOR_WIDTH
// 128 vs 256 rounds blending and interpolation differently by a level or
// two) and edge pixels of one-pixel lines that flip between neighbours. A
// missing or misplaced particle, a wrong colour or a lost debug line changes
// dozens of levels over many pixels and fails both.
//
// To update after an intended change: MOTE_UPDATE_REFERENCES=1 ctest -R Reference,
// look at the new images, and say why they changed in the commit message.
// On failure the rendered image is written next to the system's temporary
// files (the message says where) for a look.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "mote/world.hpp"

#include "render_support.hpp"

namespace mote::render {
namespace {

constexpr double kMeanTolerance = 0.5;
constexpr int kMaxTolerance = 48;
constexpr int kShift = 1;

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
    test::match_reference(c.name, image, kMeanTolerance, kMaxTolerance, kShift);
}

INSTANTIATE_TEST_SUITE_P(Scenes, Reference,
                         ::testing::Values(Case{"fountain", fountain}, Case{"spheres", spheres},
                                           Case{"local_lights", local_lights}),
                         [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace mote::render
