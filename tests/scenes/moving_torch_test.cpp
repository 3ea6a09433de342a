// moving_torch.scene.json: a torch circling 1.5 m up, its flame a cone
// spawning along its side with crackling bursts, prewarmed, and sparks left
// behind by rate over distance: the same count per metre of its path.

#include <cmath>

#include <gtest/gtest.h>

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

TEST(MovingTorch, FlameIsPrewarmedAndSparksFollowThePath) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("moving_torch.scene.json");
    ASSERT_TRUE(run);
    const EmitterDesc& flame = *run->emitter("flame").emitter;
    const EmitterDesc& sparks = *run->emitter("sparks").emitter;
    ASSERT_TRUE(flame.playback.prewarm);
    ASSERT_EQ(flame.instantiation.shape.type, ShapeType::cone);
    ASSERT_FALSE(flame.spawning.bursts.empty());
    const double per_metre = sparks.spawning.rate_over_distance;
    ASSERT_GT(per_metre, 0.0);
    // Prewarmed: the flame burns before the first step.
    EXPECT_GT(run->stats("flame").alive, 20u);
    EXPECT_EQ(run->stats("sparks").alive, 0u);

    run->step();  // the sparks note where the torch starts
    double path = 0.0;
    vec3 last = run->stats("sparks").parent_position;
    while (run->frame() < 240) {
        run->step();
        const vec3 now = run->stats("sparks").parent_position;
        path += glm::length(glm::dvec3(now) - glm::dvec3(last));
        last = now;
        ASSERT_EQ(count_non_finite(run->particles("sparks")), 0u);
    }
    // 120 degrees a second at 1.5 m for 239 frames of 1/60 s: about 12.5 m.
    EXPECT_NEAR(path, 1.5 * 2.0944 * 239.0 / 60.0, 0.05);
    EXPECT_NEAR(double(run->stats("sparks").total_spawned), per_metre * path, 1.0);
}

}  // namespace
}  // namespace mote::scenes_test
