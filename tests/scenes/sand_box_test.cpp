// sand_box.scene.json: sphere grains poured into a box, colliding with each
// other, settling into a pile several grains deep.

#include <algorithm>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "mote/diagnostics.hpp"

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

TEST(SandBox, GrainsPourIntoTheBoxAndSettleIntoAPile) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("sand_box.scene.json");
    ASSERT_TRUE(run);
    const EmitterDesc& d = *run->emitter("sand").emitter;
    ASSERT_EQ(d.physics.collider.type, ColliderType::sphere);
    ASSERT_TRUE(d.physics.collider.inter_collisions);
    ASSERT_EQ(d.physics.boundary.type, BoundaryType::box);
    const vec3 lo = d.physics.boundary.box_min, hi = d.physics.boundary.box_max;
    const std::uint32_t grains = d.spawning.max_particles;
    const EmitterId id = run->id("sand");

    const int pour_frames = static_cast<int>(d.playback.duration / run->dt()) + 1;
    std::vector<double> kinetic;  // after the pour, every 20 frames
    while (run->frame() < 330) {
        run->step();
        const ParticleView p = run->particles("sand");
        ASSERT_EQ(count_non_finite(p), 0u);
        for (std::size_t i = 0; i < p.size(); ++i) {
            const vec3 x = p.position(i);
            const float r = p.radius[i] - 1e-4f;
            ASSERT_TRUE(x.x >= lo.x + r && x.y >= lo.y + r && x.z >= lo.z + r && x.x <= hi.x - r && x.y <= hi.y - r &&
                        x.z <= hi.z - r)
                << "a grain outside the box at frame " << run->frame();
        }
        if (run->frame() >= pour_frames + 20 && run->frame() % 20 == 0)
            kinetic.push_back(energy_stats(run->world(), id).kinetic);
    }
    const ParticleView p = run->particles("sand");
    ASSERT_EQ(p.size(), grains);                             // every grain poured, none lost
    EXPECT_GT(run->stats("sand").inter_collisions, grains);  // resting on each other

    // Settled: hardly moving, and less and less. Frictionless grains keep
    // creeping down the pile's sides at about 1 cm/s on average (0.007 to
    // 0.015 m/s between frames 300 and 600, depending on the order pairs are
    // solved in), a hundredth of the pour's speeds.
    double speed = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) speed += glm::length(p.velocity(i));
    speed /= static_cast<double>(p.size());
    EXPECT_LT(speed, 0.02);
    ASSERT_GE(kinetic.size(), 4u);
    EXPECT_LT(kinetic.back(), 0.1 * kinetic.front());
    // Never stirred up again: a frictionless pile may still let a grain slide
    // down its side (a few mJ), but nothing brings back a fifth of what the
    // pour left moving.
    for (std::size_t k = 1; k < kinetic.size(); ++k) {
        EXPECT_LT(kinetic[k], std::max(3.0 * kinetic[k - 1], 0.2 * kinetic.front())) << "stirred up again";
    }

    // Packed, not crushed: touching grains overlap by a few percent at most.
    const ContactStats contacts = contact_stats(run->world(), id);
    EXPECT_GT(contacts.touching_pairs, grains);
    EXPECT_LT(contacts.mean_overlap, 0.02);
    EXPECT_LT(contacts.max_overlap, 0.1);

    // A pile, not a layer: more grains than one layer on the floor holds.
    const float r = d.physics.collider.radius.highest();
    const float one_layer = (hi.x - lo.x) * (hi.z - lo.z) / (std::numbers::pi_v<float> * r * r);
    ASSERT_GT(static_cast<float>(grains), 2.0f * one_layer);
    float top = 0.0f, mean_y = 0.0f;
    for (std::size_t i = 0; i < p.size(); ++i) {
        top = std::max(top, p.y[i]);
        mean_y += p.y[i];
    }
    mean_y /= static_cast<float>(p.size());
    EXPECT_GT(top, lo.y + 8.0f * r);
    EXPECT_GT(mean_y, lo.y + 4.0f * r);
}

}  // namespace
}  // namespace mote::scenes_test
