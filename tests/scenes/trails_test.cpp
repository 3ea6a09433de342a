// trails.scene.json: a comet on a circling parent leaving a world-space
// trail, sparks with short trails, a ribbon through rising particles. The
// trails' history (render_data's TrailHistory, fed each frame as the
// renderer feeds it) lies where the scene says.

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "mote/render/trail_history.hpp"
#include "mote/render/trail_strips.hpp"

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

TEST(TrailsScene, TheCometsTrailLiesOnTheParentsCircleBehindIt) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("trails.scene.json");
    ASSERT_TRUE(run);
    const render::RenderDesc& look = run->look("comet");
    ASSERT_EQ(look.trail.mode, render::TrailMode::trail);
    const ParentMotion& motion = run->emitter("comet").motion;
    render::TrailHistory history;
    while (run->frame() < 150) {
        run->step();
        history.update(run->particles("comet"), look.trail);
    }
    const ParticleView p = run->particles("comet");
    ASSERT_EQ(p.size(), 1u);
    const std::size_t n = history.point_count(0);
    // 2 m radius at 120 degrees/s: 0.07 m a frame, over min_distance, so a
    // point a frame younger than max_time (1 s: 60 frames, a 61st where the
    // float clock rounds its age under 1 s) and the one the tail is cut from.
    EXPECT_GE(n, 61u);
    EXPECT_LE(n, 62u);
    const auto now = static_cast<float>(p.time);
    for (std::size_t k = 0; k < n; ++k) {
        const vec3 at = history.point(0, k).position;
        EXPECT_NEAR(glm::length(vec3{at.x, 0.0f, at.z} - vec3{motion.center.x, 0.0f, motion.center.z}), motion.radius,
                    1e-3f)
            << k;
        EXPECT_NEAR(at.y, motion.center.y, 1e-4f) << k;
        if (k + 1 < n) {
            EXPECT_LT(now - history.point(0, k).time, look.trail.max_time) << k;
        }
    }
    EXPECT_EQ(history.point(0, 0).position, p.world_position(0));
}

TEST(TrailsScene, SparksTrailsStayShortAndTheRibbonIsOneStrip) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("trails.scene.json");
    ASSERT_TRUE(run);
    const render::RenderDesc& sparks = run->look("sparks");
    const render::RenderDesc& ribbon = run->look("ribbon");
    ASSERT_EQ(ribbon.trail.mode, render::TrailMode::ribbon);
    render::TrailHistory history;
    while (run->frame() < 120) {
        run->step();
        history.update(run->particles("sparks"), sparks.trail);
    }
    const ParticleView p = run->particles("sparks");
    ASSERT_GT(p.size(), 50u);
    ASSERT_EQ(history.size(), p.size());
    const auto now = static_cast<float>(p.time);
    for (std::size_t i = 0; i < p.size(); ++i) {
        ASSERT_LE(history.point_count(i), sparks.trail.max_points - 1u);
        for (std::size_t k = 0; k + 1 < history.point_count(i); ++k) {
            ASSERT_LT(now - history.point(i, k).time, sparks.trail.max_time);
        }
    }
    render::TrailStrips strips;
    strips.build_ribbons(run->particles("ribbon"), ribbon, vec3{0.0f, 3.0f, 7.0f});
    EXPECT_EQ(strips.strips(), 1u);
    EXPECT_EQ(strips.vertices().size(), 2u * run->particles("ribbon").size());
}

}  // namespace
}  // namespace mote::scenes_test
