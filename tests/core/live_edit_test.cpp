// Editing a running instance's desc takes effect at its next update.

#include <algorithm>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mote {
namespace {

struct Running {
    Running() : world(test::engine_par_world()), desc(std::make_shared<EmitterDesc>(test::quiet_desc())) {
        desc->spawning.mode = SpawnMode::flow;
        desc->spawning.rate = 100.0f;
        desc->spawning.max_particles = 1000;
        desc->playback.loop = true;
        id = world.create_emitter(desc);
        world.play(id);
    }
    World world;
    std::shared_ptr<EmitterDesc> desc;
    EmitterId id;
};

TEST(LiveEdit, ForcesChangeAtOnce) {
    Running r;
    r.world.step(0.1f);
    r.desc->physics.forces.mode = ForceMode::wind;
    r.desc->physics.forces.wind = {1.0f, 0.0f, 0.0f};
    r.world.step(0.5f);
    const ParticleView p = r.world.particles(r.id);
    EXPECT_FLOAT_EQ(p.vx[0], 0.5f);  // the oldest particle felt the new wind for one update
}

TEST(LiveEdit, LoweringMaxParticlesDropsTheOldest) {
    Running r;
    for (int i = 0; i < 10; ++i) r.world.step(0.1f);
    ASSERT_EQ(r.world.stats(r.id).alive, 100u);
    r.desc->spawning.max_particles = 30;
    r.desc->spawning.rate = 0.0f;
    r.world.step(0.01f);
    const ParticleView p = r.world.particles(r.id);
    ASSERT_EQ(p.size(), 30u);
    EXPECT_EQ(r.world.stats(r.id).killed, 70u);
    for (std::size_t i = 0; i < p.size(); ++i) EXPECT_GE(p.id[i], 70u);  // the 30 newest survive

    r.desc->spawning.max_particles = 500;  // raising drops nothing
    r.world.step(0.01f);
    EXPECT_EQ(r.world.stats(r.id).alive, 30u);
}

TEST(LiveEdit, ColliderRadiusTurningRandomKeepsTheOldValueForLiveParticles) {
    Running r;
    r.desc->physics.collider.type = ColliderType::sphere;
    r.desc->physics.collider.radius = FloatValue::fixed(0.2f);
    r.world.step(0.1f);
    ASSERT_TRUE(r.world.particles(r.id).radius.is_constant());
    r.desc->physics.collider.radius = FloatValue::random(1.0f, 2.0f);
    r.world.step(0.1f);
    const ParticleView p = r.world.particles(r.id);
    ASSERT_FALSE(p.radius.is_constant());
    ASSERT_EQ(p.size(), 20u);
    for (std::size_t i = 0; i < 10; ++i) EXPECT_FLOAT_EQ(p.radius[i], 0.2f);
    for (std::size_t i = 10; i < 20; ++i) EXPECT_GE(p.radius[i], 1.0f);
    // Back to fixed: every live particle takes the fixed value at once.
    r.desc->physics.collider.radius = FloatValue::fixed(0.7f);
    r.world.step(0.1f);
    EXPECT_TRUE(r.world.particles(r.id).radius.is_constant());
    EXPECT_FLOAT_EQ(r.world.particles(r.id).radius[0], 0.7f);
}

TEST(LiveEdit, InvalidEditIsReportedAndTheLastValidDescKeepsRunning) {
    Running r;
    r.world.step(0.1f);
    r.desc->spawning.rate = -5.0f;
    r.world.step(0.1f);
    ASSERT_EQ(r.world.emitter_problems(r.id).size(), 1u);
    EXPECT_EQ(r.world.emitter_problems(r.id)[0].message(), "spawning.rate: must be in [0, 1000000000], got -5");
    EXPECT_EQ(r.world.stats(r.id).total_spawned, 20u);  // still spawning at the old rate
    r.desc->spawning.rate = 200.0f;
    r.world.step(0.1f);
    EXPECT_TRUE(r.world.emitter_problems(r.id).empty());
    EXPECT_EQ(r.world.stats(r.id).total_spawned, 40u);
}

TEST(LiveEdit, AnInstanceCanSwitchToAnotherDesc) {
    Running r;
    r.world.step(0.1f);
    auto other = std::make_shared<EmitterDesc>(*r.desc);
    other->spawning.rate = 1000.0f;
    r.world.set_emitter_desc(r.id, other);
    r.world.step(0.1f);
    EXPECT_EQ(r.world.stats(r.id).total_spawned, 110u);
    EXPECT_EQ(r.world.emitter_desc(r.id), other);
}

}  // namespace
}  // namespace mote
