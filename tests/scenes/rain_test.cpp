// rain.scene.json: drops from a box, blown by the wind, landing on a plane.

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

TEST(Rain, DropsFromTheBoxDriftWithTheWindAndStayAboveThePlane) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("rain.scene.json");
    ASSERT_TRUE(run);
    const SceneEmitter& e = run->emitter("rain");
    const EmitterDesc& d = *e.emitter;
    ASSERT_EQ(d.instantiation.shape.type, ShapeType::box);
    ASSERT_EQ(d.physics.forces.mode, ForceMode::gravity_and_wind);
    ASSERT_EQ(d.physics.boundary.type, BoundaryType::plane);
    ASSERT_EQ(d.physics.boundary.plane_normal, (vec3{0.0f, 1.0f, 0.0f}));
    const vec3 wind = d.physics.forces.wind;
    ASSERT_GT(wind.x, 0.0f);
    ASSERT_GT(wind.z, 0.0f);
    const vec3 half = 0.5f * d.instantiation.shape.box_size;
    const vec3 box_centre = e.transform.position + d.instantiation.shape.position;
    const float floor = d.physics.boundary.plane_distance;

    std::uint64_t landed = 0, checked_spawns = 0;
    float lowest = 1e9f;
    std::uint64_t first_new = 0;
    while (run->frame() < 240) {
        run->step();
        const EmitterStats& s = run->stats("rain");
        const ParticleView p = run->particles("rain");
        ASSERT_EQ(count_non_finite(p), 0u);
        landed += s.boundary_collisions;
        for (std::size_t i : spawned_since(p, first_new)) {  // born this frame, none near the floor yet
            const vec3 o = spawn_position(p, i, run->dt()) - box_centre;
            ASSERT_LE(std::abs(o.x), half.x * 1.0001f);
            ASSERT_LE(std::abs(o.y), half.y * 1.0001f + 1e-5f);
            ASSERT_LE(std::abs(o.z), half.z * 1.0001f);
            ++checked_spawns;
        }
        first_new = s.total_spawned;
        for (std::size_t i = 0; i < p.size(); ++i) {
            ASSERT_GE(p.y[i], floor - 1e-4f) << "a drop below the plane";
            lowest = std::min(lowest, p.y[i]);
            // No friction: the wind's push is all the horizontal speed a drop has.
            const float age = p.age(i);
            ASSERT_NEAR(p.vx[i], wind.x * age, 1e-3f * wind.x * age + 1e-4f);
            ASSERT_NEAR(p.vz[i], wind.z * age, 1e-3f * wind.z * age + 1e-4f);
        }
    }
    EXPECT_EQ(checked_spawns, run->stats("rain").total_spawned);
    EXPECT_LT(lowest, floor + 0.01f);  // drops reach the plane
    EXPECT_GT(landed, 1000u);          // and hit it

    // Downwind of where they started (spawn offsets average out), moving in
    // the wind's direction.
    const ParticleView p = run->particles("rain");
    const vec3 drift = mean_world_position(p) - box_centre;
    EXPECT_GT(drift.x, 0.3f);
    EXPECT_GT(drift.z, 0.05f);
    const vec3 v = mean_velocity(p);
    EXPECT_GT(v.x, 1.0f);
    EXPECT_NEAR(v.x / v.z, wind.x / wind.z, 0.01f * wind.x / wind.z);
    // A steady shower: rate times lifetime drops alive.
    const float expected = d.spawning.rate * d.instantiation.lifetime.value;
    EXPECT_NEAR(static_cast<float>(p.size()), expected, 0.02f * expected);
}

}  // namespace
}  // namespace mote::scenes_test
