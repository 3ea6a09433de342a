// Fast pairs do not pass through each other: an update with inter-collisions
// takes enough substeps for its fastest particles to meet (docs/physics.md,
// "Fast pairs"). Two spheres of r = 1 cm closing head-on at 1/60 s collide
// in every phase of their approach up to 100 m/s; without the extra substeps
// most phases miss at that speed.

#include <cmath>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mote {
namespace {

constexpr float kR = 0.01f;
constexpr int kPhases = 24;

// Two spheres closing at `speed` from a gap that puts their meeting at the
// `phase`-th of kPhases points of one update: whether they bounced.
bool collides(float speed, int phase, std::uint32_t max_substeps, EmitterStats* stats = nullptr) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.max_particles = 2;
    d.physics.collider.type = ColliderType::sphere;
    d.physics.collider.radius = FloatValue::fixed(kR);
    d.physics.collider.restitution = FloatValue::fixed(1.0f);
    d.physics.collider.inter_collisions = true;
    WorldDesc w;
    w.max_collision_substeps = max_substeps;
    World world(w);
    EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    const float dt = 1.0f / 60.0f;
    const float gap = 2.0f * speed * dt + speed * dt * float(phase) / float(kPhases);  // meet in the third update
    const float half = 0.5f * (gap + 2.0f * kR);
    id = test::inject(world, id,
                      {{vec3{-half, 0.0f, 0.0f}, vec3{0.5f * speed, 0.0f, 0.0f}},
                       {vec3{half, 0.0f, 0.0f}, vec3{-0.5f * speed, 0.0f, 0.0f}}});
    test::run(world, 5, dt);
    if (stats != nullptr) *stats = world.stats(id);
    const ParticleView p = world.particles(id);
    const std::size_t left = p.id[0] == 0 ? 0 : 1;  // the one that started on the left
    return p.velocity(left).x < 0.0f;               // bounced back (passing through, it would go on)
}

int collisions(float speed, std::uint32_t max_substeps) {
    int n = 0;
    for (int phase = 0; phase < kPhases; ++phase) n += collides(speed, phase, max_substeps) ? 1 : 0;
    return n;
}

TEST(FastPairs, CollideInEveryPhaseUpToAHundredMetresPerSecond) {
    for (float speed : {10.0f, 50.0f, 100.0f}) EXPECT_EQ(collisions(speed, 64), kPhases) << speed << " m/s";
}

TEST(FastPairs, WithoutExtraSubstepsMostPhasesMissAtAHundred) {
    EXPECT_EQ(collisions(10.0f, 1), kPhases);
    EXPECT_LT(collisions(100.0f, 1), kPhases / 2);
}

TEST(FastPairs, StatsReportTheSubstepsAndTheSafeSpeed) {
    EmitterStats stats;
    collides(100.0f, 0, 64, &stats);
    // Each particle moves at 50 m/s: ceil(2 x 50 x dt / (2 x 0.02)) = 42.
    EXPECT_EQ(stats.substeps, 42u);
    EXPECT_NEAR(stats.safe_closing_speed, 2.0f * 2.0f * kR * 42.0f * 60.0f, 1e-2f);
    collides(100.0f, 0, 16, &stats);
    EXPECT_EQ(stats.substeps, 16u);
    EXPECT_LT(stats.safe_closing_speed, 100.0f) << "a capped update reports that its fastest pair may tunnel";
}

}  // namespace
}  // namespace mote
