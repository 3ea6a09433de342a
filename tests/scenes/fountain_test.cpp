// fountain.scene.json: a steady stream falling back into a box (whose floor
// stands in for the plane the issue asks of a fountain).

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

TEST(Fountain, ASteadyStreamContainedByItsBox) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("fountain.scene.json");
    ASSERT_TRUE(run);
    const EmitterDesc& d = *run->emitter("fountain").emitter;
    ASSERT_EQ(d.spawning.mode, SpawnMode::flow);
    ASSERT_EQ(d.physics.forces.mode, ForceMode::gravity);
    ASSERT_EQ(d.physics.boundary.type, BoundaryType::box);
    ASSERT_EQ(d.physics.boundary.effect, BoundaryEffect::contain);
    const vec3 lo = d.physics.boundary.box_min, hi = d.physics.boundary.box_max;
    const std::uint32_t per_frame = static_cast<std::uint32_t>(std::lround(d.spawning.rate * run->dt()));

    std::vector<std::uint32_t> alive;
    std::uint64_t floor_hits = 0, pairs = 0;
    while (run->frame() < 480) {
        run->step();
        const EmitterStats& s = run->stats("fountain");
        const ParticleView p = run->particles("fountain");
        ASSERT_EQ(count_non_finite(p), 0u);
        if (s.alive < d.spawning.max_particles && run->frame() < 200) {
            ASSERT_EQ(s.spawned, per_frame) << "an even stream, frame " << run->frame();
        }
        for (std::size_t i = 0; i < p.size(); ++i) {
            const vec3 x = p.position(i);
            const float r = p.radius[i] - 1e-4f;
            ASSERT_TRUE(x.x >= lo.x + r && x.y >= lo.y + r && x.z >= lo.z + r && x.x <= hi.x - r && x.y <= hi.y - r &&
                        x.z <= hi.z - r)
                << "outside the box at frame " << run->frame();
        }
        floor_hits += s.boundary_collisions;
        pairs += s.inter_collisions;
        alive.push_back(s.alive);
    }
    EXPECT_GT(floor_hits, 10'000u);
    EXPECT_GT(pairs, 10'000u);
    // The count rises while the first particles live, then plateaus where
    // deaths match births (or at the cap): over the last second it moves
    // by less than 3%.
    EXPECT_LT(alive[59], alive[239]);
    const auto [lo_alive, hi_alive] = std::minmax_element(alive.end() - 60, alive.end());
    EXPECT_GT(*lo_alive, 2000u);
    EXPECT_LT(static_cast<double>(*hi_alive - *lo_alive), 0.03 * *hi_alive);
    EXPECT_GT(run->stats("fountain").total_spawned, alive.back());  // it is a stream: old drops died
}

}  // namespace
}  // namespace mote::scenes_test
