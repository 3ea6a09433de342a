// sand_heightfield.scene.json: sand poured from a point onto a heightfield
// (a gentle hill with bumps) piles on it and comes to rest: no grain ever
// under the surface, none falls through or is lost. (The cone's angle waits
// for friction between particles.)

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

// The surface's height at local (x, z), from the grid as docs/file-format.md
// defines it (two triangles per cell split from (i, j) to (i + 1, j + 1)),
// independently of the core's code.
float surface_height(const HeightfieldShape& h, float x, float z) {
    const float fx = (x + h.half_x()) / h.cell_x(), fz = (z + h.half_z()) / h.cell_z();
    const auto i = std::uint32_t(std::clamp(std::floor(fx), 0.0f, float(h.columns() - 2)));
    const auto j = std::uint32_t(std::clamp(std::floor(fz), 0.0f, float(h.rows() - 2)));
    const float u = fx - float(i), w = fz - float(j);
    const float a = h.height(i, j), b = h.height(i + 1, j), c = h.height(i, j + 1), d = h.height(i + 1, j + 1);
    return u >= w ? a + u * (b - a) + w * (d - b) : a + w * (c - a) + u * (d - c);
}

TEST(SandHeightfield, SandRestsOnTheSurfaceAndNoneFallsThrough) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("sand_heightfield.scene.json");
    ASSERT_TRUE(run);
    const SceneCollider& hill = run->scene().colliders.at(0);
    ASSERT_EQ(hill.collider.shape, ColliderShape::heightfield);
    const HeightfieldShape& h = *hill.collider.heightfield;
    const auto gap = [&](vec3 p) {  // vertical: never less than the distance to the surface
        const vec3 q = glm::inverse(hill.transform.orientation) * (p - hill.transform.position);
        return q.y - surface_height(h, q.x, q.z);
    };
    std::uint64_t touching = 0;
    while (run->frame() < 300) {
        run->step();
        touching += run->stats("sand").collider_hits;
        const ParticleView p = run->particles("sand");
        ASSERT_EQ(count_non_finite(p), 0u);
        if (run->frame() % 10 != 0) continue;
        for (std::size_t i = 0; i < p.size(); ++i) {
            // Contacts end touching; the pile may press a grain a little past that.
            ASSERT_GT(gap(p.position(i)), p.radius[i] - 0.015f)
                << "a grain under the surface at frame " << run->frame();
        }
    }
    EXPECT_GT(touching, 200u * 100u);  // hundreds of grains on the hill every frame
    const ParticleView p = run->particles("sand");
    ASSERT_EQ(p.size(), 1600u);  // none lost
    EXPECT_EQ(run->stats("sand").killed, 0u);
    // At rest on the hill. (Without friction between grains the pile spreads
    // over the field; its cone's angle is asserted once that friction exists.)
    EXPECT_LT(glm::length(mean_velocity(p)), 0.02f);
    double speed = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) speed += glm::length(p.velocity(i));
    EXPECT_LT(speed / double(p.size()), 0.05);
}

}  // namespace
}  // namespace mote::scenes_test
