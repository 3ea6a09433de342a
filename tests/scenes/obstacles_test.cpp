// obstacles.scene.json: gravel poured onto a ramp (a tilted box collider)
// slides down it onto the floor (a plane collider) among a boulder, a post
// and a wall: the scene's world colliders, met by particles that also
// collide with each other.

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

// How far p is outside the collider (negative inside), from the shape's
// definition in mote/collider.hpp, independently of the core's code.
float outside(const SceneCollider& c, vec3 p) {
    const vec3 q = glm::inverse(c.transform.orientation) * (p - c.transform.position);
    const ColliderDesc& d = c.collider;
    switch (d.shape) {
        case ColliderShape::plane: return q.y;
        case ColliderShape::sphere: return glm::length(q) - d.radius;
        case ColliderShape::box: {
            const vec3 e = glm::abs(q) - d.half_extents;
            return glm::length(glm::max(e, vec3{0.0f})) + std::min(0.0f, std::max(e.x, std::max(e.y, e.z)));
        }
        case ColliderShape::capsule:
            return glm::length(q - vec3{0.0f, std::clamp(q.y, -d.half_height, d.half_height), 0.0f}) - d.radius;
        case ColliderShape::heightfield:
        case ColliderShape::mesh: break;  // none in this scene
    }
    return 0.0f;
}

TEST(Obstacles, GravelSlidesDownTheRampAndNeverEntersACollider) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("obstacles.scene.json");
    ASSERT_TRUE(run);
    const SceneDesc& scene = run->scene();
    ASSERT_EQ(scene.colliders.size(), 5u);
    const SceneCollider& ramp = scene.colliders[1];
    ASSERT_EQ(ramp.name, "ramp");
    // The ramp's lower end: where its top face meets its +x end.
    const vec3 lower_end =
        ramp.transform.position +
        ramp.transform.orientation * vec3{ramp.collider.half_extents.x, ramp.collider.half_extents.y, 0.0f};
    std::uint64_t touching = 0;
    while (run->frame() < 240) {
        run->step();
        touching += run->stats("gravel").collider_hits;
        const ParticleView p = run->particles("gravel");
        ASSERT_EQ(count_non_finite(p), 0u);
        if (run->frame() % 20 != 0) continue;
        for (std::size_t i = 0; i < p.size(); ++i) {
            for (const SceneCollider& c : scene.colliders) {
                // Contacts end touching; a pile may press a grain a little past that.
                ASSERT_GT(outside(c, p.position(i)), p.radius[i] - 0.02f)
                    << "a grain inside " << c.name << " at frame " << run->frame();
            }
        }
    }
    EXPECT_GT(touching, 240u * 100u);  // hundreds of grains on the colliders every frame
    const ParticleView p = run->particles("gravel");
    ASSERT_EQ(p.size(), 2000u);
    // Poured onto the ramp's upper half, most of it ends on the floor, much of
    // it beyond the ramp's lower end: it slid down (tan 25 degrees is above
    // the combined static friction, sqrt(0.3 x 0.5) = 0.39).
    std::size_t on_the_floor = 0, beyond = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        on_the_floor += p.position(i).y < 0.2f ? 1 : 0;
        beyond += p.position(i).x > lower_end.x ? 1 : 0;
    }
    EXPECT_GT(on_the_floor, p.size() * 3 / 4);
    EXPECT_GT(beyond, p.size() / 3) << "the gravel did not slide down the ramp";
}

}  // namespace
}  // namespace mote::scenes_test
