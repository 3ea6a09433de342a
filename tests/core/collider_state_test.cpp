// A captured WorldState keeps where the host put the world's colliders
// (World::set_collider_transform): restored, a world whose host moves a
// kinematic paddle and jumps a static ball carries on bit for bit; a state
// for another set of colliders, or with a broken pose, is refused.

#include <cmath>

#include <gtest/gtest.h>

#include "mote/validate_state.hpp"
#include "mote/world.hpp"

namespace mote {
namespace {

// Particles raining in a box with friction, bouncing between a paddle and a ball.
std::shared_ptr<EmitterDesc> rain() {
    auto d = std::make_shared<EmitterDesc>();
    d->seed = 31;
    d->spawning.rate = 400.0f;
    d->spawning.max_particles = 600;
    d->instantiation.lifetime.mode = Lifetime::Mode::infinite;
    d->instantiation.shape.type = ShapeType::box;
    d->instantiation.shape.position = vec3{0.0f, 0.8f, 0.0f};
    d->instantiation.shape.box_size = vec3{1.6f, 0.1f, 1.6f};
    d->physics.collider.type = ColliderType::sphere;
    d->physics.collider.radius = FloatValue::fixed(0.04f);
    d->physics.collider.inter_collisions = true;
    d->physics.boundary.type = BoundaryType::box;
    d->physics.boundary.box_min = vec3{-1.0f};
    d->physics.boundary.box_max = vec3{1.0f};
    return d;
}

struct Scene {
    World world;
    EmitterId emitter;
    ColliderId paddle, ball;
};

// The paddle (kinematic) and the ball (static) where `Scene` creates them;
// the host moves them from there.
void build(Scene& s) {
    s.emitter = s.world.create_emitter(rain());
    ColliderDesc paddle;
    paddle.kinematic = true;
    paddle.half_extents = {0.3f, 0.05f, 0.3f};
    s.paddle = s.world.create_collider(paddle, {{0.0f, -0.5f, 0.0f}, {1, 0, 0, 0}});
    ColliderDesc ball;
    ball.shape = ColliderShape::sphere;
    ball.radius = 0.2f;
    s.ball = s.world.create_collider(ball, {{0.5f, -0.7f, 0.5f}, {1, 0, 0, 0}});
    s.world.play();
}

// What the host does before frame `f`: sweeps the paddle, tilting it, and
// every 40 frames jumps the ball to another corner.
void host(Scene& s, int f) {
    const float t = float(f) / 60.0f;
    const float angle = 0.3f * std::sin(2.0f * t);
    s.world.set_collider_transform(
        s.paddle, {{0.6f * std::sin(3.0f * t), -0.5f, 0.0f}, {std::cos(angle / 2), 0.0f, 0.0f, std::sin(angle / 2)}});
    if (f % 40 == 0) {
        const float side = (f / 40) % 2 == 0 ? 1.0f : -1.0f;
        s.world.set_collider_transform(s.ball, {{0.5f * side, -0.7f, -0.5f * side}, {1, 0, 0, 0}});
    }
}

void run(Scene& s, int from, int frames) {
    for (int f = from; f < from + frames; ++f) {
        host(s, f);
        s.world.step(1.0f / 60.0f);
    }
}

TEST(ColliderState, HostMovedCollidersRestoreAndTheRunCarriesOnBitForBit) {
    Scene straight;
    build(straight);
    run(straight, 0, 100);
    host(straight, 100);  // set for the next step, not taken yet: the state holds both poses
    const WorldState half = straight.world.capture_state();
    ASSERT_EQ(half.colliders.size(), 2u);
    EXPECT_EQ(half.colliders[0].to, straight.world.collider_transform(straight.paddle));
    EXPECT_NE(half.colliders[0].from, half.colliders[0].to) << "the paddle is mid-sweep";
    EXPECT_EQ(half.colliders[1].from, half.colliders[1].to) << "a static collider jumps";
    straight.world.step(1.0f / 60.0f);
    run(straight, 101, 99);

    Scene resumed;
    build(resumed);  // its colliders where the scene put them, not where the host did
    ASSERT_TRUE(resumed.world.restore_state(half).empty());
    EXPECT_EQ(resumed.world.collider_transform(resumed.paddle), half.colliders[0].to);
    EXPECT_EQ(resumed.world.collider_transform(resumed.ball), half.colliders[1].to);
    EXPECT_EQ(resumed.world.capture_state().colliders, half.colliders);
    resumed.world.step(1.0f / 60.0f);
    run(resumed, 101, 99);
    EXPECT_EQ(resumed.world.state_hash(), straight.world.state_hash());

    // Without the poses the paddle starts its sweep from where it was built:
    // the particles it meets go elsewhere.
    WorldState posed_nowhere = half;
    posed_nowhere.colliders.clear();
    Scene unposed;
    build(unposed);
    ASSERT_TRUE(unposed.world.restore_state(posed_nowhere).empty());
    EXPECT_EQ(unposed.world.collider_transform(unposed.paddle).position, (vec3{0.0f, -0.5f, 0.0f}))
        << "a state without poses leaves the colliders as they are";
    unposed.world.step(1.0f / 60.0f);
    run(unposed, 101, 99);
    EXPECT_NE(unposed.world.state_hash(), straight.world.state_hash());
}

TEST(ColliderState, PosesForAnotherSetOfCollidersAreRefused) {
    Scene s;
    build(s);
    run(s, 0, 10);
    WorldState state = s.world.capture_state();
    state.colliders.push_back(state.colliders.back());
    const std::uint64_t before = s.world.state_hash();
    const std::vector<Problem> problems = s.world.restore_state(state);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].message(), "colliders: must hold one pose per world collider (2), got 3 poses");
    EXPECT_EQ(s.world.state_hash(), before) << "nothing changed";
    EXPECT_EQ(s.world.emitters().size(), 1u);
}

TEST(ColliderState, PosesAreFiniteWithUnitOrientations) {
    WorldState state;
    state.colliders.resize(2);
    state.colliders[0].to.orientation = {2.0f, 0.0f, 0.0f, 0.0f};
    state.colliders[1].from.position.y = std::nanf("");
    const std::vector<Problem> problems = validate(state, "state");
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].path, "state.colliders[0].to.orientation");
    EXPECT_EQ(problems[0].rule, "must be a unit quaternion");
    EXPECT_EQ(problems[1].path, "state.colliders[1].from.position");
    World world;
    ColliderDesc box;
    world.create_collider(box);
    world.create_collider(box);
    EXPECT_EQ(world.restore_state(state).size(), 2u) << "restore asks the same rules";
}

}  // namespace
}  // namespace mote
