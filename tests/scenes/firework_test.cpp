// firework.scene.json: issue 16's sub-emitters. Rockets climb for 1.5 s and
// die high up; each death bursts 150 to 220 sparks of the "sparks" emitter,
// which spawns nothing of its own, around where the rocket died; the sparks
// fall under gravity and fade over their lifetime.

#include <gtest/gtest.h>

#include "mote/render/render_desc.hpp"

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

TEST(FireworkScene, EachRocketDeathBurstsItsSparks) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("firework.scene.json");
    ASSERT_TRUE(run);
    const EmitterId rockets = run->id("rockets"), sparks = run->id("sparks");
    ASSERT_EQ(run->world().sub_emitters(rockets).size(), 1u);
    EXPECT_EQ(run->world().sub_emitters(rockets)[0].child, sparks);
    std::uint64_t deaths = 0;
    while (run->frame() < 300) {
        const std::uint64_t alive = run->particles("rockets").size();
        const std::uint64_t sparks_before = run->stats("sparks").total_spawned;
        run->step();
        // No rocket dies in the update it is born in: the deaths are those that left.
        const std::uint64_t died = alive + run->stats("rockets").spawned - run->particles("rockets").size();
        const std::uint64_t burst = run->stats("sparks").total_spawned - sparks_before;
        EXPECT_GE(burst, 150 * died) << "frame " << run->frame();
        EXPECT_LE(burst, 220 * died) << "frame " << run->frame();
        deaths += died;
        if (died == 0) continue;
        // The new sparks start high, where the rockets died (the sphere of 0.15 m and a step of motion around it).
        const ParticleView p = run->particles("sparks");
        for (std::size_t i : spawned_since(p, run->stats("sparks").total_spawned - burst)) {
            EXPECT_GT(p.y[i], 10.0f) << i;
        }
    }
    EXPECT_GE(deaths, 4u) << "a rocket every 0.7 s, each living 1.5 s";
    // The rockets' desc records no events: the link's deaths are not the host's.
    EXPECT_TRUE(run->world().events(rockets).deaths.empty());
}

TEST(FireworkScene, SparksFallAndFade) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("firework.scene.json");
    ASSERT_TRUE(run);
    while (run->frame() < 200) run->step();
    const ParticleView p = run->particles("sparks");
    ASSERT_GT(p.size(), 100u);
    EXPECT_LT(mean_velocity(p).y, 0.0f) << "gravity pulls them down";
    const render::RenderDesc& look = run->look("sparks");
    EXPECT_EQ(look.opacity.driver, render::Driver::lifetime);
    EXPECT_GT(look.opacity.curve.keys.front().value, look.opacity.curve.keys.back().value) << "they fade";
    EXPECT_EQ(run->look("rockets").trail.mode, render::TrailMode::trail);
}

}  // namespace
}  // namespace mote::scenes_test
