// validate(): every problem, with the field path, the rule and the value.

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "mote/mote.hpp"

namespace mote {
namespace {

std::vector<std::string> messages(const EmitterDesc& d) {
    std::vector<std::string> out;
    for (const Problem& p : validate(d)) out.push_back(p.message());
    return out;
}

TEST(Validate, DefaultsAreValid) {
    EXPECT_TRUE(validate(EmitterDesc{}).empty());
    EXPECT_TRUE(validate(WorldDesc{}).empty());
}

TEST(Validate, ColliderValues) {
    EmitterDesc d;
    d.physics.collider.type = ColliderType::sphere;
    d.physics.collider.radius = FloatValue::fixed(-1.0f);
    d.physics.collider.mass = FloatValue::fixed(0.0f);
    d.physics.collider.restitution = FloatValue::random(0.5f, 1.5f);
    EXPECT_EQ(messages(d), (std::vector<std::string>{
                               "physics.collider.mass.value: must be > 0, got 0",
                               "physics.collider.radius.value: must be > 0, got -1",
                               "physics.collider.restitution.max: must be in [0, 1], got 1.5",
                           }));
}

TEST(Validate, IntervalWithMinAboveMax) {
    EmitterDesc d;
    d.physics.collider.type = ColliderType::point;
    d.physics.collider.mass = FloatValue::random(3.0f, 2.0f);
    d.instantiation.lifetime = {Lifetime::Mode::random, 1.0f, 4.0f, 1.0f};
    EXPECT_EQ(messages(d), (std::vector<std::string>{
                               "instantiation.lifetime: min must be <= max, got min 4, max 1",
                               "physics.collider.mass: min must be <= max, got min 3, max 2",
                           }));
}

TEST(Validate, NanAndInfinityAnywhere) {
    EmitterDesc d;
    d.physics.forces.wind = {0.0f, std::numeric_limits<float>::quiet_NaN(), 0.0f};
    d.instantiation.shape.box_size.x = std::numeric_limits<float>::infinity();  // box not even selected
    d.playback.duration = -std::numeric_limits<float>::infinity();
    EXPECT_EQ(messages(d), (std::vector<std::string>{
                               "playback.duration: must be finite, got -inf",
                               "instantiation.shape.box_size: must be finite, got [inf, 1, 1]",
                               "physics.forces.wind: must be finite, got [0, nan, 0]",
                           }));
}

TEST(Validate, MaxParticlesLimit) {
    EmitterDesc d;
    d.spawning.max_particles = kMaxParticlesLimit + 1;
    ASSERT_EQ(validate(d).size(), 1u);
    EXPECT_EQ(validate(d)[0].message(), "spawning.max_particles: must be in [1, 100000000], got 100000001");
    d.spawning.max_particles = 0;
    EXPECT_EQ(validate(d).size(), 1u);
}

TEST(Validate, ShapesAndIntervals) {
    EmitterDesc d;
    d.instantiation.shape.type = ShapeType::ring;
    d.instantiation.shape.radius = 1.0f;
    d.instantiation.shape.ring_width = 3.0f;
    d.instantiation.shape.normal = vec3{0.0f};
    d.spawning.interval.mode = IntervalMode::custom;
    d.spawning.interval.durations = {1.0f, -2.0f, 0.5f};
    EXPECT_EQ(messages(d), (std::vector<std::string>{
                               "spawning.interval.durations: must hold an even number (2 to 1024) of on, off "
                               "durations, got 3 values",
                               "spawning.interval.durations[1]: must be >= 0, got -2",
                               "instantiation.shape.normal: must not be zero, got [0, 0, 0]",
                               "instantiation.shape.ring_width: must be in [0, 2], got 3",
                           }));
}

TEST(Validate, BoundaryAndPrefix) {
    EmitterDesc d;
    d.physics.boundary.type = BoundaryType::box;
    d.physics.boundary.box_min = vec3{0.0f};
    d.physics.boundary.box_max = vec3{1.0f, 0.0f, 1.0f};
    d.physics.boundary.restitution = 2.0f;
    const std::vector<Problem> problems = validate(d, "emitters[2].emitter");
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].message(), "emitters[2].emitter.physics.boundary.restitution: must be in [0, 1], got 2");
    EXPECT_EQ(problems[1].path, "emitters[2].emitter.physics.boundary.box_max");
    EXPECT_EQ(problems[1].rule, "must be > box_min on every axis");
}

TEST(Validate, HiddenFieldsDoNotBlock) {
    EmitterDesc d;  // collider none: its values are not checked beyond finiteness
    d.physics.collider.radius = FloatValue::fixed(-5.0f);
    d.physics.boundary.sphere_radius = -1.0f;  // boundary none
    EXPECT_TRUE(validate(d).empty());
}

// A file that validates never hangs an update: a cycle so long that its shot
// counter would pass 2^53, or a multiplier that turns a frame into days, is
// refused (the emitter: period 1e-4 s, duration 1e30 s, multiplier 1e8).
TEST(Validate, PlaybackRangesBoundTheWorkOfAnUpdate) {
    EmitterDesc d;
    d.spawning.mode = SpawnMode::burst;
    d.spawning.burst_period = 1e-4f;
    d.playback.duration = 1e30f;
    d.playback.time_multiplier = 1e8f;
    EXPECT_EQ(messages(d), (std::vector<std::string>{
                               "playback.duration: must be <= 1000000000, got 1e+30",
                               "playback.time_multiplier: must be in [0, 1000], got 100000000",
                           }));
    d.playback.duration = kMaxDuration;
    d.playback.time_multiplier = kMaxTimeMultiplier;
    EXPECT_TRUE(validate(d).empty());
}

SceneDesc scene_of(std::size_t emitters, std::uint32_t max_particles) {
    auto desc = std::make_shared<EmitterDesc>();
    desc->spawning.max_particles = max_particles;
    SceneDesc scene;
    scene.emitters.resize(emitters);
    for (SceneEmitter& e : scene.emitters) e.emitter = desc;  // shared, but each instance has its own pool
    return scene;
}

// 100 emitters of 1e8 particles each validated one by one and ended in
// std::bad_alloc; their total is refused with the field and the sum.
TEST(Validate, SceneParticleTotal) {
    const std::vector<Problem> problems = validate(scene_of(100, kMaxParticlesLimit));
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].message(),
              "emitters: spawning.max_particles summed over every emitter must be <= 100000000, "
              "got 10000000000 (100 emitters)");
    EXPECT_EQ(validate_totals(scene_of(100, kMaxParticlesLimit)), problems);
    EXPECT_TRUE(validate(scene_of(4, kMaxWorldParticles / 4)).empty());
    EXPECT_EQ(validate(scene_of(4, kMaxWorldParticles / 4 + 1)).size(), 1u);
    EXPECT_FALSE(build_world(scene_of(2, kMaxParticlesLimit)).problems.empty());
}

TEST(Validate, WorldSettings) {
    WorldDesc w;
    w.fixed_dt = 0.0f;
    w.max_substeps = 0;
    std::vector<std::string> out;
    for (const Problem& p : validate(w, "world")) out.push_back(p.message());
    EXPECT_EQ(out, (std::vector<std::string>{"world.fixed_dt: must be > 0, got 0",
                                             "world.max_substeps: must be in [1, 1000], got 0"}));
}

// Every validate() collects with one Checker: a NaN is reported once, though
// the field is checked for finiteness and then for its range.
TEST(Validate, AMotionsNanIsReportedOnce) {
    ParentMotion m;
    m.type = ParentMotion::Type::circle;
    m.radius = std::numeric_limits<float>::quiet_NaN();
    std::vector<std::string> out;
    for (const Problem& p : validate(m, "emitters[0].motion")) out.push_back(p.message());
    EXPECT_EQ(out, (std::vector<std::string>{"emitters[0].motion.radius: must be finite, got nan"}));
}

}  // namespace
}  // namespace mote
