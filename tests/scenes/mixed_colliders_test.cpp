// mixed_colliders.scene.json: bursts of balls whose mass, radius and
// restitution are drawn from intervals, colliding in the air and in a box.

#include <algorithm>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "mote/diagnostics.hpp"

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

/// Every value lies in [value.min, value.max], and the values span it.
void expect_spans(const std::vector<float>& values, const FloatValue& value, const char* what) {
    SCOPED_TRACE(what);
    ASSERT_TRUE(value.is_random());
    ASSERT_FALSE(values.empty());
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    const float slack = 1e-5f * value.max, margin = 0.03f * (value.max - value.min);
    EXPECT_GE(*lo, value.min - slack);
    EXPECT_LE(*hi, value.max + slack);
    EXPECT_LT(*lo, value.min + margin);
    EXPECT_GT(*hi, value.max - margin);
}

/// Total momentum and mass of the scene's one emitter (unit: kg m/s, kg).
struct Momentum {
    glm::dvec3 p{0.0};
    double mass = 0.0;
};
Momentum momentum(const World& world) {
    const WorldState state = world.capture_state();
    const ParticleState& s = state.emitters.front().particles;
    Momentum m;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
        const double mass = 1.0 / static_cast<double>(s.inv_mass.values[i]);
        m.p += mass * glm::dvec3(s.vx[i], s.vy[i], s.vz[i]);
        m.mass += mass;
    }
    return m;
}

TEST(MixedColliders, ValuesSpanTheirIntervalsAndCollisionsConserveWhatTheyMust) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("mixed_colliders.scene.json");
    ASSERT_TRUE(run);
    ASSERT_EQ(run->scene().emitters.size(), 1u);
    const EmitterDesc& d = *run->emitter("balls").emitter;
    const Collider& c = d.physics.collider;
    ASSERT_EQ(c.type, ColliderType::sphere);
    ASSERT_TRUE(c.inter_collisions);
    ASSERT_LE(c.restitution.highest(), 1.0f);
    ASSERT_LE(d.physics.boundary.restitution, 1.0f);
    const EmitterId id = run->id("balls");
    const double g = d.physics.forces.gravity;

    // In free flight (no spawn, no wall, no death in the frame) pair impulses
    // and separations are internal: momentum changes by gravity's pull alone.
    int free_frames_with_pairs = 0;
    std::uint64_t pairs = 0, wall_hits = 0;
    double energy_after_spawning = 0.0, previous_energy = 0.0;
    const int last_burst_frame = static_cast<int>((d.playback.duration - d.spawning.burst_period) / run->dt()) + 1;
    while (run->frame() < 420) {
        const Momentum before = momentum(run->world());
        run->step();
        const EmitterStats& s = run->stats("balls");
        ASSERT_EQ(count_non_finite(run->particles("balls")), 0u);
        pairs += s.inter_collisions;
        wall_hits += s.boundary_collisions;
        if (s.spawned == 0 && s.killed == 0 && s.boundary_collisions == 0) {
            const Momentum after = momentum(run->world());
            ASSERT_NEAR(after.mass, before.mass, 1e-9 * before.mass);
            const glm::dvec3 expected = before.p + glm::dvec3(0.0, -before.mass * g * run->dt(), 0.0);
            const double scale = glm::length(before.p) + before.mass * 1.0;  // kg m/s
            ASSERT_LT(glm::length(after.p - expected), 1e-5 * scale) << "frame " << run->frame();
            if (s.inter_collisions > 0) ++free_frames_with_pairs;
        }
        // Once the last burst has settled its spawn overlaps, energy only
        // leaves: every pair restitution and the walls' are <= 1.
        const double energy = energy_stats(run->world(), id).total();
        if (run->frame() == last_burst_frame + 20) energy_after_spawning = energy;
        if (run->frame() > last_burst_frame + 20) {
            ASSERT_LE(energy, previous_energy + 1e-5 * energy_after_spawning)
                << "energy grew at frame " << run->frame();
        }
        previous_energy = energy;
    }
    EXPECT_GT(free_frames_with_pairs, 5);
    EXPECT_GT(pairs, 1000u);
    EXPECT_GT(wall_hits, 1000u);
    EXPECT_LT(energy_stats(run->world(), id).total(), 0.5 * energy_after_spawning);   // most of it lost in bounces
    EXPECT_LT(energy_stats(run->world(), id).kinetic, 1e-3 * energy_after_spawning);  // at rest in the box

    // Per-particle values drawn from their intervals (stored columns).
    EXPECT_EQ(run->stats("balls").alive, d.spawning.max_particles);
    const WorldState captured = run->world().capture_state();
    const ParticleState& state = captured.emitters.front().particles;
    ASSERT_TRUE(state.inv_mass.stored);
    ASSERT_TRUE(state.radius.stored);
    ASSERT_TRUE(state.restitution.stored);
    std::vector<float> masses;
    for (float w : state.inv_mass.values) masses.push_back(1.0f / w);
    expect_spans(masses, c.mass, "mass");
    expect_spans(state.radius.values, c.radius, "radius");
    expect_spans(state.restitution.values, c.restitution, "restitution");
}

}  // namespace
}  // namespace mote::scenes_test
