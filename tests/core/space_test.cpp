// Local versus global simulation space with a moving emitter, and inherited velocity.

#include <numbers>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mote {
namespace {

EmitterDesc one_shot(SimulationSpace space) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.count = 20;
    d.space.space = space;
    d.instantiation.shape.type = ShapeType::sphere;
    d.instantiation.shape.radius = 0.5f;
    return d;
}

std::vector<vec3> world_positions(const World& world, EmitterId id) {
    const ParticleView p = world.particles(id);
    std::vector<vec3> out;
    for (std::size_t i = 0; i < p.size(); ++i) out.push_back(p.world_position(i));
    return out;
}

TEST(Space, LocalParticlesFollowTheEmitter) {
    World world(test::engine_par_world());
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(one_shot(SimulationSpace::local)));
    world.play(id);
    world.step(0.01f);
    const std::vector<vec3> before = world_positions(world, id);
    const vec3 move{3.0f, -1.0f, 2.0f};
    world.set_transform(id, {move, quat{1, 0, 0, 0}});
    world.step(0.01f);
    const std::vector<vec3> after = world_positions(world, id);
    ASSERT_EQ(after.size(), 20u);
    for (std::size_t i = 0; i < after.size(); ++i) {
        EXPECT_NEAR(glm::distance(after[i], before[i] + move), 0.0f, 1e-5f);
    }
    // And they rotate with it.
    const quat quarter = glm::angleAxis(std::numbers::pi_v<float> / 2, vec3{0, 1, 0});
    world.set_transform(id, {vec3{0.0f}, quarter});
    const ParticleView p = world.particles(id);
    for (std::size_t i = 0; i < p.size(); ++i) {
        EXPECT_NEAR(glm::distance(p.world_position(i), quarter * p.position(i)), 0.0f, 1e-5f);
    }
}

TEST(Space, GlobalParticlesStayWhereTheyWereBorn) {
    World world(test::engine_par_world());
    EmitterDesc d = one_shot(SimulationSpace::global);
    d.spawning.mode = SpawnMode::burst;
    d.spawning.burst_period = 0.5f;
    d.spawning.count = 10;
    d.playback.loop = true;
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    world.step(0.25f);
    const std::vector<vec3> before = world_positions(world, id);
    world.set_transform(id, {vec3{10.0f, 0.0f, 0.0f}, quat{1, 0, 0, 0}});
    world.step(0.3f);  // the second burst, at 0.5 s, spawns at the new place
    const std::vector<vec3> after = world_positions(world, id);
    ASSERT_EQ(after.size(), 20u);
    for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(after[i], before[i]);
    for (std::size_t i = 10; i < 20; ++i) EXPECT_LE(glm::distance(after[i], vec3{10, 0, 0}), 0.5f + 1e-5f);
}

TEST(Space, GlobalInitialVelocityTurnsWithTheEmitter) {
    World world(test::engine_par_world());
    EmitterDesc d = one_shot(SimulationSpace::global);
    d.instantiation.velocity.mode = InitialVelocity::Mode::fixed;
    d.instantiation.velocity.fixed = {0, 5, 0};
    const quat tilt = glm::angleAxis(std::numbers::pi_v<float> / 2, vec3{0, 0, 1});  // +y -> -x
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d), {vec3{0.0f}, tilt});
    world.play(id);
    world.step(0.01f);
    const vec3 v = world.particles(id).velocity(0);
    EXPECT_NEAR(v.x, -5.0f, 1e-5f);
    EXPECT_NEAR(v.y, 0.0f, 1e-5f);
}

TEST(Space, LocalGravityStillPointsDownInTheWorld) {
    World world(test::engine_par_world());
    EmitterDesc d = one_shot(SimulationSpace::local);
    d.spawning.count = 1;
    d.instantiation.shape.type = ShapeType::point;
    d.physics.forces.mode = ForceMode::gravity;
    const quat upside_down = glm::angleAxis(std::numbers::pi_v<float>, vec3{0, 0, 1});
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d), {vec3{0.0f}, upside_down});
    world.play(id);
    world.step(0.5f);
    const ParticleView p = world.particles(id);
    EXPECT_LT(p.world_position(0).y, -1.0f);
    EXPECT_GT(p.position(0).y, 1.0f);  // in the flipped frame it goes "up"
}

TEST(Space, NewParticlesInheritTheParentVelocity) {
    for (SimulationSpace space : {SimulationSpace::global, SimulationSpace::local}) {
        World world(test::engine_par_world());
        EmitterDesc d = one_shot(space);
        d.spawning.count = 1;
        d.instantiation.velocity.mode = InitialVelocity::Mode::fixed;
        d.instantiation.velocity.fixed = {0, 1, 0};
        d.space.inherit_velocity = true;
        d.space.inherit_factor = 0.5f;
        const quat turn = glm::angleAxis(std::numbers::pi_v<float> / 2, vec3{0, 1, 0});
        const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d), {vec3{0.0f}, turn});
        world.set_velocity(id, {4.0f, 0.0f, 0.0f});
        world.play(id);
        world.step(0.01f);
        const ParticleView p = world.particles(id);
        // Expressed in the world, the particle moves with half the parent's velocity plus its own.
        const vec3 v_world = space == SimulationSpace::local ? turn * p.velocity(0) : p.velocity(0);
        EXPECT_NEAR(v_world.x, 2.0f, 1e-5f);
        EXPECT_NEAR(v_world.y, 1.0f, 1e-5f);
        EXPECT_NEAR(v_world.z, 0.0f, 1e-5f);
        EXPECT_EQ(world.stats(id).parent_velocity, (vec3{4.0f, 0.0f, 0.0f}));
    }
}

TEST(Space, StatsMeasureFromTheEmitter) {
    World world(test::engine_par_world());
    EmitterDesc d = one_shot(SimulationSpace::global);
    d.instantiation.velocity.mode = InitialVelocity::Mode::fixed;
    d.instantiation.velocity.fixed = {0, 2, 0};
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d), {vec3{5, 5, 5}, quat{1, 0, 0, 0}});
    world.play(id);
    world.step(0.5f);
    const EmitterStats& s = world.stats(id);
    EXPECT_NEAR(s.max_speed, 2.0f, 1e-5f);
    EXPECT_GT(s.max_distance, 0.9f);
    EXPECT_LE(s.max_distance, 1.5f + 1e-5f);
    EXPECT_GE(s.bounds.min.y, 5.0f + 1.0f - 0.5f - 1e-5f);
    EXPECT_LE(s.bounds.max.y, 5.0f + 1.0f + 0.5f + 1e-5f);
}

TEST(Space, BothBoundsMethodsEncloseEveryParticle) {
    for (BoundsMethod method : {BoundsMethod::exact, BoundsMethod::max_distance}) {
        WorldDesc w = test::engine_par_world();
        w.bounds_method = method;
        World world(w);
        EmitterDesc d = one_shot(SimulationSpace::local);
        d.spawning.count = 200;
        d.instantiation.velocity.mode = InitialVelocity::Mode::per_axis;
        const quat turn = glm::angleAxis(0.7f, glm::normalize(vec3{1, 2, 3}));
        const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d), {vec3{1, 2, 3}, turn});
        world.play(id);
        world.step(0.3f);
        const Aabb b = world.stats(id).bounds;
        const ParticleView p = world.particles(id);
        for (std::size_t i = 0; i < p.size(); ++i) {
            const vec3 q = p.world_position(i);
            EXPECT_TRUE(glm::all(glm::greaterThanEqual(q, b.min - 1e-4f)));
            EXPECT_TRUE(glm::all(glm::lessThanEqual(q, b.max + 1e-4f)));
        }
    }
}

}  // namespace
}  // namespace mote
