// The scene type's world building and scripted parent motions (mote/scene.hpp).

#include <cmath>

#include <gtest/gtest.h>

#include "mote/scene.hpp"

namespace mote {
namespace {

void expect_near(vec3 a, vec3 b, float tolerance = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(Motion, NoneKeepsTheRestPlacement) {
    const MotionSample s = evaluate_motion({}, {1, 2, 3}, {0, 1, 0}, 12.5);
    EXPECT_EQ(s.position, (vec3{1, 2, 3}));
    EXPECT_EQ(s.velocity, (vec3{0, 1, 0}));
}

TEST(Motion, CircleStartsOnXForAVerticalAxisAndTurnsCounterClockwise) {
    ParentMotion m;
    m.type = ParentMotion::Type::circle;
    m.center = {0, 1, 0};
    m.radius = 2.0f;
    m.angular_speed = static_cast<float>(M_PI / 2);  // a quarter turn a second
    const MotionSample start = evaluate_motion(m, {}, {}, 0.0);
    expect_near(start.position, {2, 1, 0});
    // About +y counter-clockwise (right hand): +x turns towards -z.
    expect_near(start.velocity, {0, 0, -static_cast<float>(M_PI)});
    expect_near(evaluate_motion(m, {}, {}, 1.0).position, {0, 1, -2});
    expect_near(evaluate_motion(m, {}, {}, 4.0).position, {2, 1, 0}, 1e-4f);
    m.phase = static_cast<float>(M_PI);
    expect_near(evaluate_motion(m, {}, {}, 0.0).position, {-2, 1, 0});
}

TEST(Motion, CircleVelocityIsThePositionsDerivative) {
    ParentMotion m;
    m.type = ParentMotion::Type::circle;
    m.axis = {1, 2, 3};
    m.radius = 1.5f;
    m.angular_speed = 2.0f;
    const double t = 0.7, h = 1e-4;
    const MotionSample s = evaluate_motion(m, {}, {}, t);
    const vec3 slope = (evaluate_motion(m, {}, {}, t + h).position - evaluate_motion(m, {}, {}, t - h).position) /
                       static_cast<float>(2 * h);
    expect_near(s.velocity, slope, 2e-2f);
    EXPECT_NEAR(glm::length(s.position - m.center), 1.5f, 1e-5f);
    EXPECT_NEAR(glm::dot(s.position - m.center, glm::normalize(m.axis)), 0.0f, 1e-5f);
}

TEST(Motion, LinePingPongsOrRepeats) {
    ParentMotion m;
    m.type = ParentMotion::Type::line;
    m.from = {0, 0, 0};
    m.to = {4, 0, 0};
    m.period = 2.0f;
    expect_near(evaluate_motion(m, {}, {}, 0.5).position, {1, 0, 0});
    expect_near(evaluate_motion(m, {}, {}, 0.5).velocity, {2, 0, 0});
    expect_near(evaluate_motion(m, {}, {}, 3.0).position, {2, 0, 0});
    expect_near(evaluate_motion(m, {}, {}, 3.0).velocity, {-2, 0, 0});
    expect_near(evaluate_motion(m, {}, {}, 4.0).position, {0, 0, 0});
    m.ping_pong = false;
    expect_near(evaluate_motion(m, {}, {}, 3.0).position, {2, 0, 0});
    expect_near(evaluate_motion(m, {}, {}, 3.0).velocity, {2, 0, 0});
}

TEST(SceneWorlds, BuildPlacesEveryInstanceInOrder) {
    auto desc = std::make_shared<EmitterDesc>();
    SceneDesc scene;
    scene.world.update_mode = UpdateMode::engine_par;
    scene.world.threads = 2;
    SceneEmitter still{"still", {{1, 2, 3}, {1, 0, 0, 0}}, {0, 5, 0}, {}, desc, ""};
    SceneEmitter moving{"moving", {}, {}, {}, desc, ""};
    moving.motion.type = ParentMotion::Type::line;
    moving.motion.from = {-1, 0, 0};
    scene.emitters = {still, moving};
    BuiltWorld built = build_world(scene);
    ASSERT_TRUE(built.problems.empty());
    ASSERT_EQ(built.ids.size(), 2u);
    EXPECT_EQ(built.world.desc().update_mode, UpdateMode::engine_par);
    EXPECT_EQ(built.world.desc().threads, 2u);
    EXPECT_EQ(built.world.transform(built.ids[0]).position, (vec3{1, 2, 3}));
    EXPECT_EQ(built.world.velocity(built.ids[0]), (vec3{0, 5, 0}));
    EXPECT_EQ(built.world.transform(built.ids[1]).position, (vec3{-1, 0, 0}));  // motion at time 0
    EXPECT_EQ(built.world.emitter_desc(built.ids[0]), built.world.emitter_desc(built.ids[1]));

    apply_motion(built.world, scene, built.ids, 1.0);
    expect_near(built.world.transform(built.ids[1]).position, {0, 0, 0});
    EXPECT_EQ(built.world.transform(built.ids[0]).position, (vec3{1, 2, 3}));  // no motion: untouched
}

// A collider's motion is set for the end of the step about to run: a kinematic
// one sweeps there over the step; a static one may not move at all.
TEST(SceneWorlds, CollidersFollowTheirMotionToTheEndOfEachStep) {
    SceneDesc scene;
    SceneCollider still;
    still.transform.position = {5, 0, 0};
    SceneCollider moving;
    moving.collider.kinematic = true;
    moving.transform = {{9, 9, 9}, glm::angleAxis(0.5f, vec3{0, 0, 1})};
    moving.motion.type = ParentMotion::Type::line;
    moving.motion.from = {-1, 0, 0};
    moving.motion.to = {1, 0, 0};
    moving.motion.period = 2.0f;
    scene.colliders = {still, moving};
    BuiltWorld built = build_world(scene);
    ASSERT_TRUE(built.problems.empty()) << built.problems[0].message();
    ASSERT_EQ(built.colliders.size(), 2u);
    expect_near(built.world.collider_transform(built.colliders[1]).position, {-1, 0, 0});  // at time 0
    EXPECT_EQ(built.world.collider_transform(built.colliders[1]).orientation, moving.transform.orientation);

    apply_collider_motion(built.world, scene, built.colliders, 1.0);
    expect_near(built.world.collider_transform(built.colliders[1]).position, {0, 0, 0});
    EXPECT_EQ(built.world.collider_transform(built.colliders[0]).position, (vec3{5, 0, 0}));  // no motion
    // Built later in the scene's time (a resumed snapshot), it starts there at rest.
    const std::vector<ColliderId> later = create_colliders(built.world, scene, 3.0);
    expect_near(built.world.collider_transform(later[1]).position, {0, 0, 0});  // on its way back

    scene.colliders[1].collider.kinematic = false;
    const std::vector<Problem> problems = validate(scene);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].path, "colliders[1].motion.type");
}

TEST(SceneWorlds, AnInvalidSceneBuildsNothing) {
    SceneDesc scene;
    scene.world.fixed_dt = -1.0f;
    scene.emitters.push_back({});
    const BuiltWorld built = build_world(scene);
    EXPECT_TRUE(built.ids.empty());
    ASSERT_EQ(built.problems.size(), 2u);
    EXPECT_EQ(built.problems[0].message(), "world.fixed_dt: must be > 0, got -1");
    EXPECT_EQ(built.problems[1].message(), "emitters[0].emitter: must be set, got null");
}

}  // namespace
}  // namespace mote
