// campfire.scene.json: issue 15's looks together. Flames and embers glow past
// 1 into an HDR view tone-mapped with ACES; smoke is a 4 x 4 flipbook sheet,
// blended between frames and soft against the ground, like the flames; the
// embers light the ground as unique lights and leave short trails.

#include <gtest/gtest.h>

#include "mote/render/particle_look.hpp"

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

TEST(CampfireScene, TheLooksAreWhatTheSceneSays) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("campfire.scene.json");
    ASSERT_TRUE(run);
    const render::ViewDesc& view = run->file().view;
    EXPECT_TRUE(view.output.srgb);
    EXPECT_TRUE(view.output.hdr);
    EXPECT_EQ(view.output.tone_map, render::ToneMap::aces);
    const render::RenderDesc& smoke = run->look("smoke");
    EXPECT_EQ(render::flipbook_frames(smoke.texture.flipbook), 16u);
    EXPECT_TRUE(smoke.texture.flipbook.blend);
    EXPECT_TRUE(smoke.soft.enabled);
    EXPECT_TRUE(run->look("flames").soft.enabled);
    // Past 1: only HDR output keeps it from clipping.
    EXPECT_GT(run->look("embers").color.gradient.keys[0].color.x, 1.0f);
    EXPECT_EQ(run->look("embers").light.mode, render::LightMode::unique);
    EXPECT_EQ(run->look("embers").trail.mode, render::TrailMode::trail);
}

// Smoke lives 3 to 4 s and plays its 16 frames once: a particle's frame is
// its age's sixteenth, so the young are in the first row and the old in the
// last; it rises, and the embers stay above the ground.
TEST(CampfireScene, SmokeRisesThroughItsFramesAndEmbersStayAboveTheGround) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("campfire.scene.json");
    ASSERT_TRUE(run);
    const render::RenderDesc& smoke = run->look("smoke");
    while (run->frame() < 360) {
        run->step();
        const ParticleView embers = run->particles("embers");
        for (std::size_t i = 0; i < embers.size(); ++i) ASSERT_GE(embers.y[i], -1e-4f) << i;
    }
    const ParticleView p = run->particles("smoke");
    ASSERT_GT(p.size(), 30u);
    bool young = false, old = false;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const float life = p.age(i) / p.lifetime[i];
        const std::uint32_t frame = render::flipbook_frame(smoke, p, i).first;
        EXPECT_EQ(frame, static_cast<std::uint32_t>(life * 16.0f)) << i;
        young = young || frame < 4;
        old = old || frame >= 12;
        EXPECT_GT(p.y[i], 0.69f) << i;
    }
    EXPECT_TRUE(young && old);
    EXPECT_GT(run->particles("flames").size(), 30u);
    EXPECT_GT(run->particles("embers").size(), 30u);
}

}  // namespace
}  // namespace mote::scenes_test
