// capsule_sparks.scene.json: sparks rain onto a kinematic capsule that a
// scripted motion (the collider's `motion`, a line) sweeps back and forth.
// A kinematic collider gives the particles it meets its velocity, so the
// sparks beside it move the way it moves; nothing else gives them any
// horizontal speed (they fall straight down, no wind).

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

// How far p is from the capsule's surface (negative inside), from the
// shape's definition in mote/collider.hpp.
float outside_capsule(const ColliderDesc& d, const Transform& pose, vec3 p) {
    const vec3 q = glm::inverse(pose.orientation) * (p - pose.position);
    return glm::length(q - vec3{0.0f, std::clamp(q.y, -d.half_height, d.half_height), 0.0f}) - d.radius;
}

TEST(CapsuleSparks, TheSweepingCapsuleFlingsSparksAlongItsMotion) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("capsule_sparks.scene.json");
    ASSERT_TRUE(run);
    const SceneDesc& scene = run->scene();
    ASSERT_EQ(scene.colliders.size(), 2u);
    const SceneCollider& capsule = scene.colliders[1];
    ASSERT_EQ(capsule.name, "capsule");
    ASSERT_TRUE(capsule.collider.kinematic);
    ASSERT_EQ(capsule.motion.type, ParentMotion::Type::line);
    const float speed = glm::length(capsule.motion.to - capsule.motion.from) / capsule.motion.period;
    const ColliderId id = run->world().colliders().at(1);

    double along = 0.0;  // the sparks' horizontal velocity beside the capsule, along its motion
    std::size_t beside = 0, falling = 0;
    while (run->frame() < 300) {
        run->step();
        // After the step the capsule is where its motion has it at the scene time.
        const Transform pose = run->world().collider_transform(id);
        EXPECT_EQ(pose.position, collider_pose(capsule, run->time()).position) << "frame " << run->frame();
        const float direction = evaluate_motion(capsule.motion, {}, {}, run->time() - run->dt() / 2).velocity.x;
        // Just after a turn the sparks still carry the last sweep's velocity.
        const bool sweeping = direction * evaluate_motion(capsule.motion, {}, {}, run->time() - 0.2).velocity.x > 0;
        const ParticleView p = run->particles("sparks");
        ASSERT_EQ(count_non_finite(p), 0u);
        for (std::size_t i = 0; i < p.size(); ++i) {
            const vec3 x = p.position(i);
            const float gap = outside_capsule(capsule.collider, pose, x) - p.radius[i];
            // Pushed, never run over: a kinematic collider sweeps its particles along.
            ASSERT_GT(gap, -0.02f) << "a spark inside the capsule at frame " << run->frame();
            if (sweeping && gap < 0.05f && run->time() > 1.0) {
                along += p.velocity(i).x * (direction > 0 ? 1.0 : -1.0);
                ++beside;
            }
            // Sparks not yet down to the capsule fall straight: no sideways speed at all.
            if (x.y > pose.position.y + 0.6f) {
                ASSERT_EQ(p.velocity(i).x, 0.0f) << "frame " << run->frame();
                ++falling;
            }
        }
    }
    EXPECT_GT(falling, 10000u);
    ASSERT_GT(beside, 1000u) << "too few sparks met the capsule to say anything";
    // A capsule that jumped (a static one) or stood still would leave them at
    // about 0; carried, they move with it at a good part of its speed.
    EXPECT_GT(along / static_cast<double>(beside), 0.5 * speed)
        << "mean velocity along the sweep " << along / static_cast<double>(beside) << " m/s, capsule " << speed;
}

}  // namespace
}  // namespace mote::scenes_test
