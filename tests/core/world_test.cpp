// Handles, instance lifetime and misuse checks.

#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "mote/validate_state.hpp"

#include "test_support.hpp"

namespace mote {
namespace {

class ThrowingChecks : public ::testing::Test {
protected:
    void SetUp() override {
        previous_ = set_check_handler([](const char* message) { throw std::logic_error(message); });
    }
    void TearDown() override { set_check_handler(previous_); }

private:
    CheckHandler previous_ = nullptr;
};

TEST_F(ThrowingChecks, StaleHandlesAreRecognised) {
    World world;
    const auto desc = std::make_shared<EmitterDesc>();
    const EmitterId a = world.create_emitter(desc);
    world.destroy_emitter(a);
    EXPECT_FALSE(world.is_valid(a));
    const EmitterId b = world.create_emitter(desc);  // reuses the slot
    EXPECT_EQ(b.index, a.index);
    EXPECT_NE(b.generation, a.generation);
    EXPECT_TRUE(world.is_valid(b));
    EXPECT_THROW(world.stats(a), std::logic_error);
    EXPECT_THROW(world.play(a), std::logic_error);
    EXPECT_THROW(world.play(EmitterId{}), std::logic_error);
}

TEST_F(ThrowingChecks, BadFrameTimesAreRefused) {
    World world;
    EXPECT_THROW(world.step(-0.1f), std::logic_error);
    EXPECT_THROW(world.step(std::numeric_limits<float>::quiet_NaN()), std::logic_error);
}

TEST(World, EmittersAreListedInCreationOrder) {
    World world;
    const auto desc = std::make_shared<EmitterDesc>();
    const EmitterId a = world.create_emitter(desc);
    const EmitterId b = world.create_emitter(desc);
    const EmitterId c = world.create_emitter(desc);
    world.destroy_emitter(b);
    const EmitterId d = world.create_emitter(desc);
    EXPECT_EQ(world.emitters(), (std::vector<EmitterId>{a, c, d}));
    EXPECT_EQ(desc.use_count(), 4);
}

TEST(World, InvalidSettingsAreRefusedAndKept) {
    World world;
    WorldDesc bad;
    bad.fixed_dt = -1.0f;
    EXPECT_EQ(world.set_desc(bad).size(), 1u);
    EXPECT_EQ(world.desc().fixed_dt, WorldDesc{}.fixed_dt);
}

TEST(World, RestoreRefusesAnInconsistentState) {
    World world;
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>());
    world.play(id);
    world.step(0.5f);
    WorldState state = world.capture_state();
    state.emitters[0].particles.vy.pop_back();
    const std::vector<Problem> problems = world.restore_state(state);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].path, "emitters[0].particles.vy");
    EXPECT_TRUE(world.is_valid(id));  // nothing changed
}

TEST(World, RestoreRefusesAnInvalidActiveDesc) {
    World world;
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>());
    world.play(id);
    world.step(0.5f);
    WorldState state = world.capture_state();
    state.emitters[0].active.physics.collider.type = ColliderType::sphere;
    state.emitters[0].active.physics.collider.radius = FloatValue::fixed(-1.0f);
    const std::vector<Problem> problems = world.restore_state(state);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].message(), "emitters[0].active.physics.collider.radius.value: must be > 0, got -1");
    EXPECT_TRUE(world.is_valid(id));  // nothing changed
}

// restore_state keeps the rules of validate(WorldState), which `mote
// validate` reads snapshots with: a NaN position would spread through the
// next update.
TEST(World, RestoreRefusesImpossibleValues) {
    World world;
    EmitterDesc d;
    d.spawning.rate = 100.0f;
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    world.step(0.5f);
    WorldState state = world.capture_state();
    ASSERT_GT(state.emitters[0].particles.x.size(), 3u);
    state.emitters[0].particles.z[2] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(validate(state).size(), 1u);
    const std::vector<Problem> problems = world.restore_state(state);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].message(), "emitters[0].particles.z[2]: must be finite and in [-1e+15, 1e+15], got nan");
    EXPECT_TRUE(world.is_valid(id));  // nothing changed
    EXPECT_TRUE(validate(world.capture_state()).empty());
}

TEST(World, PhaseTimesAreMeasured) {
    World world;
    EmitterDesc d;
    d.spawning.rate = 1000.0f;
    d.spawning.max_particles = 2000;
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    for (int i = 0; i < 30; ++i) world.step(1.0f / 60.0f);
    const PhaseTimes& t = world.stats(id).phases;
    EXPECT_GT(t.total_ms(), 0.0);
    EXPECT_GE(t.integrate_ms, 0.0);
}

}  // namespace
}  // namespace mote
