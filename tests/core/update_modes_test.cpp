// The three update modes run the right number of updates for a given sequence of dts.

#include <gtest/gtest.h>

#include <vector>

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

}  // namespace
}  // namespace mote
