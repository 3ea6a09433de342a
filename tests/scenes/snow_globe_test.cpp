// snow_globe.scene.json: flakes shaken onto a shell, kept in a glass sphere.

#include <algorithm>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

TEST(SnowGlobe, FlakesStartOnTheShellAndNeverLeaveTheGlobe) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("snow_globe.scene.json");
    ASSERT_TRUE(run);
    const SceneEmitter& e = run->emitter("snow");
    const EmitterDesc& d = *e.emitter;
    ASSERT_EQ(d.instantiation.shape.type, ShapeType::hollow_sphere);
    ASSERT_EQ(d.physics.boundary.type, BoundaryType::sphere);
    ASSERT_EQ(d.physics.boundary.effect, BoundaryEffect::contain);
    const vec3 centre = d.physics.boundary.sphere_center;
    const float glass = d.physics.boundary.sphere_radius;
    const vec3 shell_centre = e.transform.position + d.instantiation.shape.position;
    const float outer = d.instantiation.shape.radius;
    const float inner = outer - d.instantiation.shape.thickness;

    run->step();
    const ParticleView first = run->particles("snow");
    ASSERT_EQ(first.size(), d.spawning.count);  // one shake: every flake at once
    float nearest = 1e9f, farthest = 0.0f;
    for (std::size_t i = 0; i < first.size(); ++i) {
        const float r = glm::length(spawn_position(first, i, run->dt()) - shell_centre);
        nearest = std::min(nearest, r);
        farthest = std::max(farthest, r);
    }
    // Flakes spawned touching each other are pushed apart in their first
    // update, so a flake may start up to about a radius off the shell.
    const float slack = d.physics.collider.radius.highest();
    EXPECT_GE(nearest, inner - slack);
    EXPECT_LE(farthest, outer + slack);
    EXPECT_LT(nearest, inner + 0.02f);  // the shell is filled across its thickness
    EXPECT_GT(farthest, outer - 0.02f);

    float start_height = mean_world_position(first).y;
    std::uint64_t pairs = 0;
    while (run->frame() < 240) {
        run->step();
        const ParticleView p = run->particles("snow");
        ASSERT_EQ(count_non_finite(p), 0u);
        ASSERT_EQ(p.size(), d.spawning.count) << "a flake was lost or added";
        for (std::size_t i = 0; i < p.size(); ++i) {
            ASSERT_LE(glm::length(p.position(i) - centre), glass - p.radius[i] + 1e-4f)
                << "a flake outside the glass at frame " << run->frame();
        }
        pairs += run->stats("snow").inter_collisions;
    }
    EXPECT_EQ(run->stats("snow").total_spawned, d.spawning.count);
    EXPECT_GT(pairs, 0u);
    // The snow falls and gathers in the bottom of the globe.
    const vec3 mean = mean_world_position(run->particles("snow"));
    EXPECT_LT(mean.y, start_height - 0.5f);
    EXPECT_LT(mean.y, centre.y - 0.8f * glass + 0.5f);
}

}  // namespace
}  // namespace mote::scenes_test
