// stress.scene.json: the benchmark scene. A short run: both emitters reach
// their intended counts within half a second and nothing turns NaN.

#include <gtest/gtest.h>

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

TEST(Stress, ReachesItsParticleCountsQuicklyWithoutNaN) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("stress.scene.json");
    ASSERT_TRUE(run);
    const EmitterDesc& spray = *run->emitter("spray").emitter;
    const EmitterDesc& pile = *run->emitter("pile").emitter;
    ASSERT_GE(spray.spawning.max_particles, 100'000u);  // it is meant to be heavy
    ASSERT_TRUE(pile.physics.collider.inter_collisions);

    run->step();
    EXPECT_EQ(run->stats("pile").alive, pile.spawning.max_particles);  // one shot
    int full_at = -1;
    while (run->frame() < 36) {
        run->step();
        for (const char* name : {"spray", "pile"}) {
            ASSERT_EQ(count_non_finite(run->particles(name)), 0u) << name << " at frame " << run->frame();
        }
        if (full_at < 0 && run->stats("spray").alive == spray.spawning.max_particles) full_at = run->frame();
    }
    EXPECT_GT(full_at, 0);
    EXPECT_LE(full_at, 31);                                              // within about half a second
    EXPECT_EQ(run->stats("spray").alive, spray.spawning.max_particles);  // held at the cap
    EXPECT_EQ(run->stats("pile").alive, pile.spawning.max_particles);
    EXPECT_GT(run->stats("pile").inter_collisions, 0u);
}

}  // namespace
}  // namespace mote::scenes_test
