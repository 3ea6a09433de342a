// Playback: states, start delay, duration and loop, time multiplier, scene play.

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mote {
namespace {

EmitterDesc steady_flow() {
    EmitterDesc d = test::quiet_desc();
    d.spawning.mode = SpawnMode::flow;
    d.spawning.rate = 100.0f;
    d.spawning.max_particles = 100'000;
    d.playback.loop = true;
    return d;
}

TEST(Playback, NothingHappensUntilPlay) {
    World world(test::engine_par_world());
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(steady_flow()));
    EXPECT_EQ(world.state(id), PlaybackState::stopped);
    test::run(world, 10, 0.1f);
    EXPECT_EQ(world.stats(id).alive, 0u);
    EXPECT_EQ(world.stats(id).total_time, 0.0);
}

TEST(Playback, PauseFreezesAndPlayResumes) {
    World world(test::engine_par_world());
    EmitterDesc d = steady_flow();
    d.physics.forces.mode = ForceMode::gravity;
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    test::run(world, 10, 0.05f);
    world.pause(id);
    EXPECT_EQ(world.state(id), PlaybackState::paused);
    const std::uint64_t hash = world.state_hash();
    const EmitterStats before = world.stats(id);
    test::run(world, 10, 0.05f);
    EXPECT_EQ(world.state_hash(), hash);
    EXPECT_EQ(world.stats(id).total_time, before.total_time);
    world.play(id);
    test::run(world, 10, 0.05f);
    EXPECT_NEAR(world.stats(id).total_time, 1.0, 1e-6);
    EXPECT_EQ(world.stats(id).total_spawned, 100u);
}

TEST(Playback, StopClearsAndRestartStartsOver) {
    World world(test::engine_par_world());
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(steady_flow()));
    world.play(id);
    test::run(world, 10, 0.1f);
    const std::uint64_t after_one_second = world.state_hash();
    world.stop(id);
    EXPECT_EQ(world.stats(id).alive, 0u);
    EXPECT_EQ(world.stats(id).total_time, 0.0);
    world.restart(id);
    test::run(world, 10, 0.1f);
    // Restarting replays the same random stream: the same particles again.
    EXPECT_EQ(world.state_hash(), after_one_second);
}

TEST(Playback, StartDelayHoldsTheFirstSpawn) {
    World world(test::engine_par_world());
    EmitterDesc d = steady_flow();
    d.playback.start_delay = 0.5f;
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    test::run(world, 5, 0.1f - 1e-4f);
    EXPECT_EQ(world.stats(id).total_spawned, 0u);
    EXPECT_FALSE(world.stats(id).emitting);
    test::run(world, 10, 0.1f);
    EXPECT_TRUE(world.stats(id).emitting);
    EXPECT_NEAR(double(world.stats(id).total_spawned), 100.0, 1.0);
}

TEST(Playback, NonLoopingEmissionEndsAfterItsDuration) {
    World world(test::engine_par_world());
    EmitterDesc d = steady_flow();
    d.playback.loop = false;
    d.playback.duration = 1.0f;
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    test::run(world, 30, 0.1f);
    EXPECT_EQ(world.stats(id).total_spawned, 100u);
    EXPECT_FALSE(world.stats(id).emitting);
    EXPECT_EQ(world.state(id), PlaybackState::playing);  // its particles live on
}

TEST(Playback, TimeMultiplierScalesTheClock) {
    World world(test::engine_par_world());
    EmitterDesc d = steady_flow();
    d.playback.time_multiplier = 2.0f;
    d.physics.forces.mode = ForceMode::gravity;
    d.spawning.mode = SpawnMode::single;
    d.spawning.count = 1;
    d.playback.loop = false;
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    test::run(world, 100, 0.005f);
    EXPECT_NEAR(world.stats(id).total_time, 1.0, 1e-5);
    // The particle fell for 1 s of emitter time.
    EXPECT_NEAR(world.particles(id).vy[0], -9.81f, 1e-3f);
}

TEST(Playback, ScenePlayStartsOnlyStartOnPlayInstances) {
    World world(test::engine_par_world());
    EmitterDesc manual = steady_flow();
    manual.playback.start_on_play = false;
    const EmitterId a = world.create_emitter(std::make_shared<EmitterDesc>(steady_flow()));
    const EmitterId b = world.create_emitter(std::make_shared<EmitterDesc>(manual));
    world.play();
    EXPECT_EQ(world.state(a), PlaybackState::playing);
    EXPECT_EQ(world.state(b), PlaybackState::stopped);
    world.pause();
    EXPECT_EQ(world.state(a), PlaybackState::paused);
    world.play();
    EXPECT_EQ(world.state(a), PlaybackState::playing);
    test::run(world, 5, 0.1f);
    world.stop();
    EXPECT_EQ(world.state(a), PlaybackState::stopped);
    EXPECT_EQ(world.stats(a).alive, 0u);
}

}  // namespace
}  // namespace mote
