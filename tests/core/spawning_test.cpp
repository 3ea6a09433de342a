// Exact spawn counts for every spawn mode and interval.

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mote {
namespace {

struct Spawner {
    explicit Spawner(const EmitterDesc& d, WorldDesc w = test::engine_par_world())
        : world(w), desc(std::make_shared<EmitterDesc>(d)) {
        id = world.create_emitter(desc);
        world.play(id);
    }
    std::uint64_t spawned_after(int steps, float dt) {
        test::run(world, steps, dt);
        return world.stats(id).total_spawned;
    }
    World world;
    std::shared_ptr<EmitterDesc> desc;
    EmitterId id;
};

EmitterDesc flow(float rate) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.mode = SpawnMode::flow;
    d.spawning.rate = rate;
    d.spawning.max_particles = 1'000'000;
    d.playback.loop = true;
    d.playback.duration = 5.0f;
    return d;
}

TEST(Spawning, FlowCarriesFractionsExactly) {
    // 7.5 particles a second for 2 s is 15, with any step size.
    for (int steps : {1, 7, 60, 120, 1000}) {
        Spawner s(flow(7.5f));
        EXPECT_EQ(s.spawned_after(steps, 2.0f / float(steps)), 15u) << steps << " steps";
    }
}

TEST(Spawning, FlowCountsAreMonotonicAndNeverAhead) {
    Spawner s(flow(33.3f));
    std::uint64_t previous = 0;
    for (int i = 1; i <= 600; ++i) {
        s.world.step(1.0f / 60.0f);
        const std::uint64_t now = s.world.stats(s.id).total_spawned;
        EXPECT_GE(now, previous);
        EXPECT_LE(double(now), 33.3 * i / 60.0 + 1e-3);
        EXPECT_GE(double(now), 33.3 * i / 60.0 - 1.0);
        previous = now;
    }
}

TEST(Spawning, SingleShotFiresOncePerCycle) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.count = 25;
    d.playback.duration = 1.0f;
    d.playback.loop = false;
    EXPECT_EQ(Spawner(d).spawned_after(300, 0.01f), 25u);

    d.playback.loop = true;  // cycles start at 0, 1, 2: three shots within 2.5 s
    EXPECT_EQ(Spawner(d).spawned_after(250, 0.01f), 75u);
}

TEST(Spawning, BurstFiresEveryPeriod) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.mode = SpawnMode::burst;
    d.spawning.count = 4;
    d.spawning.burst_period = 0.25f;
    d.playback.loop = false;
    d.playback.duration = 1.0f;  // shots at 0, 0.25, 0.5, 0.75
    d.spawning.max_particles = 1000;
    EXPECT_EQ(Spawner(d).spawned_after(200, 1.0f / 64.0f), 16u);
    // The same total whatever the step size, even one step covering all shots.
    EXPECT_EQ(Spawner(d).spawned_after(1, 3.0f), 16u);
}

TEST(Spawning, IntermittentIntervalHalvesAFlow) {
    EmitterDesc d = flow(100.0f);
    d.spawning.interval.mode = IntervalMode::intermittent;
    d.spawning.interval.on = 0.5f;
    d.spawning.interval.off = 0.5f;
    // Over 4 s the emitter is on for 2 s.
    EXPECT_EQ(Spawner(d).spawned_after(256, 4.0f / 256), 200u);
}

TEST(Spawning, IntervalGatesBursts) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.mode = SpawnMode::burst;
    d.spawning.count = 1;
    d.spawning.burst_period = 0.25f;
    d.playback.loop = false;
    d.playback.duration = 2.0f;
    d.spawning.interval.mode = IntervalMode::intermittent;
    d.spawning.interval.on = 0.5f;  // shots at 0, 0.25 on; 0.5, 0.75 off; 1, 1.25 on; 1.5, 1.75 off
    d.spawning.interval.off = 0.5f;
    EXPECT_EQ(Spawner(d).spawned_after(320, 1.0f / 128.0f), 4u);
}

TEST(Spawning, CustomIntervalWithOffset) {
    EmitterDesc d = flow(10.0f);
    d.spawning.interval.mode = IntervalMode::custom;
    d.spawning.interval.durations = {1.0f, 2.0f, 0.5f, 0.5f};  // period 4 s, on 1.5 s of it
    d.spawning.interval.offset = 0.5f;                         // cycle starts half way through the first on
    d.playback.duration = 100.0f;
    // Pattern time runs 0.5 .. 8.5 over 8 s: on-time = (1.5 - 0.5) + ... computed by hand:
    // [0.5,1) on 0.5; [1,3) off; [3,3.5) on 0.5; [3.5,4) off; [4,5) on 1; [5,7) off; [7,7.5) on 0.5;
    // [7.5,8) off; [8,8.5) on 0.5. Total 3 s -> 30 particles.
    EXPECT_EQ(Spawner(d).spawned_after(480, 8.0f / 480), 30u);
}

TEST(Spawning, MaxParticlesCapsTheLiveCount) {
    EmitterDesc d = flow(1000.0f);
    d.spawning.max_particles = 50;
    Spawner s(d);
    test::run(s.world, 60, 1.0f / 60.0f);
    EXPECT_EQ(s.world.stats(s.id).alive, 50u);
    EXPECT_EQ(s.world.stats(s.id).total_spawned, 50u);
}

TEST(Spawning, LifetimeKillsOnTime) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.count = 10;
    d.instantiation.lifetime.mode = Lifetime::Mode::fixed;
    d.instantiation.lifetime.value = 0.5f;
    Spawner s(d);
    test::run(s.world, 24, 1.0f / 64.0f);  // age 0.375
    EXPECT_EQ(s.world.stats(s.id).alive, 10u);
    test::run(s.world, 8, 1.0f / 64.0f);  // age 0.5 exactly: dead
    EXPECT_EQ(s.world.stats(s.id).alive, 0u);
    EXPECT_EQ(s.world.stats(s.id).killed, 10u);
}

TEST(Spawning, RandomLifetimesStayInTheirInterval) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.count = 1000;
    d.spawning.max_particles = 1000;
    d.instantiation.lifetime = {Lifetime::Mode::random, 1.0f, 1.0f, 2.0f};
    Spawner s(d);
    s.world.step(0.01f);
    const ParticleView p = s.world.particles(s.id);
    ASSERT_FALSE(p.lifetime.is_constant());
    float lo = 10.0f, hi = 0.0f;
    for (std::size_t i = 0; i < p.size(); ++i) lo = std::min(lo, p.lifetime[i]), hi = std::max(hi, p.lifetime[i]);
    EXPECT_GE(lo, 1.0f);
    EXPECT_LT(hi, 2.0f);
    EXPECT_LT(lo, 1.05f);  // the interval is covered, not collapsed to a value
    EXPECT_GT(hi, 1.95f);
    // Everyone is dead after the longest lifetime, and about half after 1.5 s.
    test::run(s.world, 149, 0.01f);
    EXPECT_NEAR(double(s.world.stats(s.id).alive), 500.0, 60.0);
    test::run(s.world, 56, 0.01f);
    EXPECT_EQ(s.world.stats(s.id).alive, 0u);
}

}  // namespace
}  // namespace mote
