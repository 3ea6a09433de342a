// explosion.scene.json: one burst from a sphere, every fragment killed by a
// sphere boundary.

#include <algorithm>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

TEST(Explosion, OneBurstFromTheSphereAllKilledByTheBoundary) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("explosion.scene.json");
    ASSERT_TRUE(run);
    const SceneEmitter& e = run->emitter("explosion");
    const EmitterDesc& d = *e.emitter;
    ASSERT_EQ(d.spawning.mode, SpawnMode::burst);
    ASSERT_EQ(d.instantiation.shape.type, ShapeType::sphere);
    ASSERT_EQ(d.physics.boundary.type, BoundaryType::sphere);
    ASSERT_EQ(d.physics.boundary.effect, BoundaryEffect::kill);
    ASSERT_EQ(d.instantiation.lifetime.mode, Lifetime::Mode::infinite);  // only the boundary kills
    const std::uint32_t count = d.spawning.count;
    const vec3 centre = d.physics.boundary.sphere_center;
    const float kill_radius = d.physics.boundary.sphere_radius;

    std::uint64_t killed = 0, boundary_hits = 0;
    run->step();
    {
        const EmitterStats& s = run->stats("explosion");
        killed += s.killed;
        boundary_hits += s.boundary_collisions;
        EXPECT_EQ(s.spawned, count);  // all at once
        EXPECT_EQ(s.alive, count);
        const ParticleView p = run->particles("explosion");
        ASSERT_EQ(p.size(), count);
        float farthest = 0.0f;
        for (std::size_t i = 0; i < p.size(); ++i) {
            farthest = std::max(farthest, glm::length(spawn_position(p, i, run->dt()) - e.transform.position));
        }
        EXPECT_LE(farthest, d.instantiation.shape.radius * 1.0001f);  // inside the spawn sphere
        EXPECT_GE(farthest, d.instantiation.shape.radius * 0.9f);     // and filling it
    }

    int emptied_at = -1;
    while (run->frame() < 300) {
        run->step();
        const EmitterStats& s = run->stats("explosion");
        ASSERT_EQ(s.spawned, 0u) << "frame " << run->frame();  // one burst only
        killed += s.killed;
        boundary_hits += s.boundary_collisions;
        const ParticleView p = run->particles("explosion");
        ASSERT_EQ(count_non_finite(p), 0u);
        for (std::size_t i = 0; i < p.size(); ++i) {
            ASSERT_LE(glm::length(p.position(i) - centre), kill_radius) << "alive outside the kill sphere";
        }
        if (s.alive == 0 && emptied_at < 0) emptied_at = run->frame();
    }
    EXPECT_EQ(run->stats("explosion").total_spawned, count);
    EXPECT_EQ(run->stats("explosion").alive, 0u);
    EXPECT_EQ(killed, count);
    EXPECT_EQ(boundary_hits, count);  // every death was the boundary's
    EXPECT_GT(emptied_at, 30);        // the fragments fly before they leave
    EXPECT_LT(emptied_at, 200);
}

}  // namespace
}  // namespace mote::scenes_test
