// rain_roof.scene.json: rain on a pitched roof (a two-sided triangle mesh
// read from scenes/meshes/roof.obj): no drop passes through the roof, the
// drops slide down its slopes and fall from its eaves onto the ground, and
// the game hears each drop hit the roof (hit events on its slopes).

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

// The roof of roof.obj: eaves at local y 0 and x = +-1.5, the ridge at y 1
// above x = 0, 4 m deep along z.
constexpr float kHalfWidth = 1.5f, kRidge = 1.0f, kHalfDepth = 2.0f;

TEST(RainRoof, NoDropPassesThroughTheRoofAndTheyFallFromItsEaves) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("rain_roof.scene.json");
    ASSERT_TRUE(run);
    const SceneCollider& roof = run->scene().colliders.at(1);
    ASSERT_EQ(roof.collider.shape, ColliderShape::mesh);
    ASSERT_EQ(roof.collider.mesh->triangle_count(), 4u);
    const vec3 at = roof.transform.position;
    const ColliderId roof_id = run->world().colliders().at(1);
    std::size_t most_below_eaves = 0, roof_hits = 0, hits_dropped = 0;
    while (run->frame() < 180) {
        run->step();
        const EmitterEvents events = run->world().events(run->id("rain"));
        hits_dropped += events.hits_dropped;
        for (const HitEvent& hit : events.hits) {
            if (!(hit.collider == roof_id)) continue;
            ++roof_hits;
            const vec3 q = hit.position - at;
            ASSERT_LE(std::abs(q.x), kHalfWidth + 0.02f) << "a roof hit off the roof";
            if (std::abs(q.x) > kHalfWidth - 0.05f || std::abs(q.z) > kHalfDepth - 0.05f) continue;  // at an edge
            ASSERT_NEAR(q.y, kRidge * (1.0f - std::abs(q.x) / kHalfWidth), 0.05f) << "a roof hit off its slopes";
            ASSERT_GT(hit.normal.y, 0.5f) << "the slopes face up";
            ASSERT_GT(hit.normal_speed, 0.0f);
        }
        const ParticleView p = run->particles("rain");
        ASSERT_EQ(count_non_finite(p), 0u);
        std::size_t below_eaves = 0, on_roof = 0;
        float outward = 0.0f;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const vec3 q = p.position(i) - at;
            const float r = p.radius[i];
            ASSERT_GE(p.position(i).y, r - 1e-3f) << "a drop under the ground at frame " << run->frame();
            const bool over = std::abs(q.x) < kHalfWidth - 0.02f && std::abs(q.z) < kHalfDepth - 0.02f;
            const float roof_height = kRidge * (1.0f - std::abs(q.x) / kHalfWidth);
            // Over the roof, every drop is above it (the vertical gap is never less than the distance).
            if (over) {
                ASSERT_GE(q.y - roof_height, r - 2e-3f) << "a drop through the roof at frame " << run->frame();
            }
            // Rain falls only onto the roof, so a drop below the eaves came off one of them.
            if (q.y < -0.02f) {
                ASSERT_GT(std::abs(q.x), kHalfWidth - 0.01f) << "a drop under the roof at frame " << run->frame();
                ++below_eaves;
            }
            if (over && q.y - roof_height < 2.0f * r) {  // on a slope: sliding down it, away from the ridge
                ++on_roof;
                outward += q.x > 0.0f ? p.velocity(i).x : -p.velocity(i).x;
            }
        }
        most_below_eaves = std::max(most_below_eaves, below_eaves);
        if (run->frame() == 120) {
            ASSERT_GT(on_roof, 200u);
            EXPECT_GT(outward / float(on_roof), 0.5f) << "drops on the roof slide towards the eaves";
        }
    }
    EXPECT_GT(most_below_eaves, 500u) << "the drops fall from the eaves";
    // 2000 drops a second for 3 s, most of them onto the roof: each its first hit at least.
    EXPECT_GT(roof_hits, 2000u) << "the roof's hit events";
    EXPECT_EQ(hits_dropped, 0u);
}

}  // namespace
}  // namespace mote::scenes_test
