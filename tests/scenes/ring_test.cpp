// ring.scene.json: flames born on a ring's band, rising.

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

TEST(Ring, FlamesAreBornOnTheBandAroundTheAxisAndRise) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("ring.scene.json");
    ASSERT_TRUE(run);
    const SceneEmitter& e = run->emitter("ring of fire");
    const EmitterDesc& d = *e.emitter;
    const SpawnShape& ring = d.instantiation.shape;
    ASSERT_EQ(ring.type, ShapeType::ring);
    ASSERT_EQ(ring.normal, (vec3{0.0f, 1.0f, 0.0f}));
    ASSERT_EQ(e.transform.orientation, (quat{1.0f, 0.0f, 0.0f, 0.0f}));
    const vec3 centre = e.transform.position + ring.position;
    // The band is ring_width wide, centred on the circle of the radius.
    const float inner = ring.radius - 0.5f * ring.ring_width, outer = ring.radius + 0.5f * ring.ring_width;

    float nearest = 1e9f, farthest = 0.0f;
    std::uint64_t first_new = 0, born = 0;
    while (run->frame() < 180) {
        run->step();
        const ParticleView p = run->particles("ring of fire");
        ASSERT_EQ(count_non_finite(p), 0u);
        for (std::size_t i : spawned_since(p, first_new)) {
            const vec3 o = spawn_position(p, i, run->dt()) - centre;
            ASSERT_NEAR(o.y, 0.0f, 1e-5f) << "off the ring's plane";
            const float r = std::hypot(o.x, o.z);
            ASSERT_GE(r, inner - 1e-4f);
            ASSERT_LE(r, outer + 1e-4f);
            nearest = std::min(nearest, r);
            farthest = std::max(farthest, r);
            ++born;
        }
        first_new = run->stats("ring of fire").total_spawned;
        for (std::size_t i = 0; i < p.size(); ++i) {
            ASSERT_GE(p.vy[i], d.instantiation.velocity.per_axis.y.lowest() - 1e-5f) << "buoyant flames only rise";
            ASSERT_GE(p.y[i], centre.y);
        }
    }
    EXPECT_EQ(born, run->stats("ring of fire").total_spawned);
    EXPECT_LT(nearest, inner + 0.01f);  // the whole width is used
    EXPECT_GT(farthest, outer - 0.01f);
    // A steady ring: rate times the mean lifetime alive, spread around the
    // circle so their mean sits on the axis.
    const ParticleView p = run->particles("ring of fire");
    const float expected = d.spawning.rate * 0.5f * (d.instantiation.lifetime.min + d.instantiation.lifetime.max);
    EXPECT_NEAR(static_cast<float>(p.size()), expected, 0.05f * expected);
    const vec3 mean = mean_world_position(p);
    EXPECT_LT(std::hypot(mean.x - centre.x, mean.z - centre.z), 0.1f);
    EXPECT_GT(mean.y, centre.y + 0.3f);
}

}  // namespace
}  // namespace mote::scenes_test
