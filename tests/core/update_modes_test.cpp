// The three update modes run the right number of updates for a given sequence of dts.

#include <vector>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mote {
namespace {

struct Counts {
    std::uint32_t updates = 0;
    double simulated = 0.0;
    double dropped = 0.0;
};

Counts run_mode(UpdateMode mode, const std::vector<float>& dts, float fixed = 0.02f, std::uint32_t cap = 8) {
    WorldDesc w;
    w.update_mode = mode;
    w.fixed_dt = fixed;
    w.max_substeps = cap;
    World world(w);
    EmitterDesc d = test::quiet_desc();
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    Counts c;
    for (float dt : dts) {
        const StepResult r = world.step(dt);
        c.updates += r.updates;
        c.simulated += r.simulated_time;
        c.dropped += r.dropped_time;
        EXPECT_EQ(world.stats(id).updates, r.updates);
    }
    EXPECT_NEAR(world.stats(id).total_time, c.simulated, 1e-6);
    return c;
}

const std::vector<float> kFrames = {0.005f, 0.005f, 0.005f, 0.005f, 0.05f, 0.0f, 0.031f, 0.009f};  // 0.11 s

TEST(UpdateModes, EngineParRunsOneUpdatePerNonZeroFrame) {
    const Counts c = run_mode(UpdateMode::engine_par, kFrames);
    EXPECT_EQ(c.updates, 7u);
    EXPECT_NEAR(c.simulated, 0.11, 1e-6);
}

TEST(UpdateModes, FixedTimeStepRunsOneUpdatePerWholeStep) {
    // Accumulated: 0.005 .. 0.02 -> 1 step; +0.05 -> 0.05 -> 2 steps (0.01 left);
    // 0 -> none; +0.031 -> 0.041 -> 2 steps (0.001); +0.009 -> 0.01 -> none. 5 in all.
    const Counts c = run_mode(UpdateMode::fixed_time_step, kFrames);
    EXPECT_EQ(c.updates, 5u);
    EXPECT_NEAR(c.simulated, 0.10, 1e-6);
}

TEST(UpdateModes, FixedUpdateMergesTheStepsOfAFrame) {
    // The same steps as above, but one update per frame that had any: 3 updates.
    const Counts c = run_mode(UpdateMode::fixed_update, kFrames);
    EXPECT_EQ(c.updates, 3u);
    EXPECT_NEAR(c.simulated, 0.10, 1e-6);
}

TEST(UpdateModes, SubstepCapDropsTheRestOfASlowFrame) {
    const Counts c = run_mode(UpdateMode::fixed_time_step, {1.0f}, 0.02f, 8);
    EXPECT_EQ(c.updates, 8u);
    EXPECT_NEAR(c.simulated, 0.16, 1e-6);
    EXPECT_NEAR(c.dropped, 0.84, 1e-5);
    const Counts merged = run_mode(UpdateMode::fixed_update, {1.0f}, 0.02f, 8);
    EXPECT_EQ(merged.updates, 1u);
    EXPECT_NEAR(merged.simulated, 0.16, 1e-6);
}

TEST(UpdateModes, FixedModesGiveTheSameTimeWhateverTheFrameRate) {
    std::vector<float> fast(600, 1.0f / 120.0f), slow(150, 1.0f / 30.0f);
    EXPECT_EQ(run_mode(UpdateMode::fixed_time_step, fast, 1.0f / 60.0f).updates, 300u);
    EXPECT_EQ(run_mode(UpdateMode::fixed_time_step, slow, 1.0f / 60.0f).updates, 300u);
}

// The work of one update is bounded whatever the time multiplier and period:
// at the largest a file may hold, a burst of 1e-4 s shots has 166,667 instants
// in one 1/60 s update; past kMaxShotsPerUpdate the rest of the update's
// emission time is skipped and reported, summed over the step's updates.
EmitterDesc fastest_burst() {
    EmitterDesc d = test::quiet_desc();
    d.spawning.mode = SpawnMode::burst;
    d.spawning.count = 1;
    d.spawning.burst_period = 1e-4f;
    d.spawning.max_particles = 1'000'000;
    d.playback.duration = kMaxDuration;
    d.playback.time_multiplier = kMaxTimeMultiplier;
    return d;
}

// Emitter time of one update of `dt` at the largest multiplier, less the
// instants the cap lets through.
double dropped_per_update(float dt, float period, std::uint64_t cap) {
    return double(dt) * double(kMaxTimeMultiplier) - double(cap) * double(period);
}

TEST(UpdateModes, ShotCapBoundsAnUpdateAndReportsTheDroppedTime) {
    const float dt = 1.0f / 60.0f;
    World world(test::engine_par_world());
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(fastest_burst()));
    world.play(id);
    world.step(dt);
    EXPECT_EQ(world.stats(id).spawned, kMaxShotsPerUpdate);
    EXPECT_NEAR(world.stats(id).dropped_time, dropped_per_update(dt, 1e-4f, kMaxShotsPerUpdate), 1e-6);
    EXPECT_NEAR(world.stats(id).total_time, double(dt) * kMaxTimeMultiplier, 1e-9);  // the clock is not held back
    world.step(dt);  // the skipped time is not owed to the next update
    EXPECT_EQ(world.stats(id).spawned, kMaxShotsPerUpdate);
    EXPECT_EQ(world.stats(id).total_spawned, 2 * kMaxShotsPerUpdate);
    world.step(0.0f);  // a step reports its own updates only
    EXPECT_EQ(world.stats(id).dropped_time, 0.0);
}

TEST(UpdateModes, ShotCapAppliesToEachFixedStep) {
    WorldDesc w;
    w.update_mode = UpdateMode::fixed_time_step;
    w.fixed_dt = 1.0f / 60.0f;
    World world(w);
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(fastest_burst()));
    world.play(id);
    world.step(2.5f / 60.0f);
    EXPECT_EQ(world.stats(id).updates, 2u);
    EXPECT_EQ(world.stats(id).spawned, 2 * kMaxShotsPerUpdate);
    // The second update's first instant is up to one period after its start.
    EXPECT_NEAR(world.stats(id).dropped_time, 2.0 * dropped_per_update(w.fixed_dt, 1e-4f, kMaxShotsPerUpdate), 1e-4);
}

TEST(UpdateModes, CycleCapBoundsAnUpdateAndReportsTheDroppedTime) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.count = 1;  // single: one shot per cycle
    d.spawning.max_particles = 1'000'000;
    d.playback.loop = true;
    d.playback.duration = 1e-4f;
    d.playback.time_multiplier = kMaxTimeMultiplier;
    World world(test::engine_par_world());
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    world.step(1.0f / 60.0f);
    EXPECT_EQ(world.stats(id).spawned, kMaxCyclesPerUpdate);
    EXPECT_NEAR(world.stats(id).dropped_time, dropped_per_update(1.0f / 60.0f, 1e-4f, kMaxCyclesPerUpdate), 1e-6);
}

// A host may step by any finite dt: one engine_par update of 1e30 s holds 1e13
// shot instants of the longest cycle, walked one by one before the cap; once
// the clock is past the cycle nothing is left to walk.
TEST(UpdateModes, HugeHostStepFinishesAtOnce) {
    EmitterDesc d = fastest_burst();
    d.playback.time_multiplier = 1.0f;
    World world(test::engine_par_world());
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    world.step(1e30f);
    EXPECT_EQ(world.stats(id).spawned, kMaxShotsPerUpdate);
    world.step(1e30f);
    EXPECT_EQ(world.stats(id).spawned, 0u);
    EXPECT_EQ(world.stats(id).dropped_time, 0.0);
}

}  // namespace
}  // namespace mote
