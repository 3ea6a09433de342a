// two_hoppers.scene.json: red and blue sand poured from two hoppers towards
// each other into one box. The two emitters share a collision group, so the
// grains of one pile on the grains of the other and the two mix where the
// streams meet, instead of sinking through each other.

#include <algorithm>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

TEST(TwoHoppers, TwoEmittersOfOneGroupPileOnEachOtherAndMix) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("two_hoppers.scene.json");
    ASSERT_TRUE(run);
    const EmitterDesc& red = *run->emitter("red_sand").emitter;
    const EmitterDesc& blue = *run->emitter("blue_sand").emitter;
    ASSERT_NE(red.physics.collider.collision_group, 0u);
    ASSERT_EQ(red.physics.collider.collision_group, blue.physics.collider.collision_group);
    const vec3 lo = red.physics.boundary.box_min, hi = red.physics.boundary.box_max;
    const EmitterId blue_id = run->id("blue_sand"), red_id = run->id("red_sand");

    std::size_t contacts_with_blue = 0;  // red's contact events naming a blue grain
    while (run->frame() < 300) {
        run->step();
        for (const char* name : {"red_sand", "blue_sand"}) {
            const ParticleView p = run->particles(name);
            ASSERT_EQ(count_non_finite(p), 0u);
            for (std::size_t i = 0; i < p.size(); ++i) {
                const vec3 x = p.position(i);
                const float r = p.radius[i] - 1e-4f;
                ASSERT_TRUE(x.x >= lo.x + r && x.y >= lo.y + r && x.z >= lo.z + r && x.x <= hi.x - r &&
                            x.y <= hi.y - r && x.z <= hi.z - r)
                    << name << " outside the box at frame " << run->frame();
            }
        }
        for (const HitEvent& e : run->world().events(red_id).hits) {
            ASSERT_TRUE(e.collider.is_null());
            contacts_with_blue += e.other_emitter == blue_id ? 1u : 0u;
        }
    }
    const ParticleView r = run->particles("red_sand"), b = run->particles("blue_sand");
    ASSERT_EQ(r.size(), red.spawning.max_particles);  // every grain poured, none lost
    ASSERT_EQ(b.size(), blue.spawning.max_particles);
    EXPECT_GT(contacts_with_blue, 20u);

    // Piled on each other: no red grain sunk into a blue one (an emitter
    // alone would leave them overlapping wherever the streams cross).
    float worst = 0.0f;
    for (std::size_t i = 0; i < r.size(); ++i) {
        for (std::size_t j = 0; j < b.size(); ++j) {
            const float reach = r.radius[i] + b.radius[j];
            worst = std::max(worst, (reach - glm::distance(r.position(i), b.position(j))) / reach);
        }
    }
    EXPECT_LT(worst, 0.1f) << "the deepest overlap of a red and a blue grain, as a share of their reach";

    // Mixed: each colour reaches well into the other's half of the box.
    const auto share_beyond = [](const ParticleView& p, float side) {
        std::size_t n = 0;
        for (std::size_t i = 0; i < p.size(); ++i) n += side * p.x[i] > 0.0f ? 1u : 0u;
        return double(n) / double(p.size());
    };
    EXPECT_GT(share_beyond(r, 1.0f), 0.15);
    EXPECT_GT(share_beyond(b, -1.0f), 0.15);

    // At rest.
    double speed = 0.0;
    for (const ParticleView* p : {&r, &b}) {
        for (std::size_t i = 0; i < p->size(); ++i) speed += glm::length(p->velocity(i));
    }
    EXPECT_LT(speed / double(r.size() + b.size()), 0.05);
}

}  // namespace
}  // namespace mote::scenes_test
