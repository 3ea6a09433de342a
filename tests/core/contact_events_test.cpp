// Particle-particle contact events (events.contacts): a HitEvent naming the
// other particle, with the impulse the velocity pass applied, for an emitter
// alone and across a collision group; bounded, counted, and the same records
// whatever the thread count.

#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "mote/mote.hpp"

#include "test_support.hpp"

namespace mote {
namespace {

using test::Body;

constexpr float kDt = 1.0f / 60.0f;

EmitterDesc balls(std::uint32_t group, bool contacts, float threshold = 0.0f) {
    EmitterDesc d = test::falling_balls(true, 0.1f, 0.0f);
    d.physics.forces.mode = ForceMode::none;
    d.physics.collider.restitution = FloatValue::fixed(1.0f);
    d.physics.collider.collision_group = group;
    d.events.contacts = contacts;
    d.events.hit_impulse_threshold = threshold;
    return d;
}

std::vector<HitEvent> every_hit(World& world, EmitterId id, int frames) {
    std::vector<HitEvent> all;
    for (int f = 0; f < frames; ++f) {
        world.step(kDt);
        const EmitterEvents e = world.events(id);
        all.insert(all.end(), e.hits.begin(), e.hits.end());
    }
    return all;
}

// Two balls of 1 kg head on at 2 m/s each, restitution 1: each takes an
// impulse of 4 N s (from -2 to +2 m/s, or the reverse), closing at 4 m/s.
TEST(ContactEvents, AHeadOnPairReportsItsImpulseOnce) {
    test::InjectedScene s(
        balls(0, true), {Body{{-0.5f, 0.0f, 0.0f}, {2.0f, 0.0f, 0.0f}}, Body{{0.5f, 0.0f, 0.0f}, {-2.0f, 0.0f, 0.0f}}});
    const std::vector<HitEvent> hits = every_hit(s.world, s.id, 30);
    ASSERT_EQ(hits.size(), 1u);
    const HitEvent& e = hits[0];
    EXPECT_NEAR(e.impulse, 4.0f, 1e-3f);
    EXPECT_NEAR(e.normal_speed, 4.0f, 1e-3f);
    EXPECT_TRUE(e.collider.is_null());
    EXPECT_EQ(e.emitter, s.id);
    EXPECT_EQ(e.other_emitter, s.id);
    EXPECT_NE(e.particle, e.other_particle);
    EXPECT_NE(e.other_particle, kNoParticle);
    // The normal points from the other particle to this one.
    const float side = e.particle == 0 ? -1.0f : 1.0f;
    EXPECT_NEAR(e.normal.x, side, 1e-4f);
    EXPECT_NEAR(std::abs(e.position.x), 0.1f, 0.05f);  // where the centres met, 2 r apart
}

TEST(ContactEvents, BelowTheThresholdOrOffNothingIsRecorded) {
    for (const auto& [on, threshold] : {std::pair{true, 4.5f}, std::pair{false, 0.0f}}) {
        test::InjectedScene s(balls(0, on, threshold), {Body{{-0.5f, 0.0f, 0.0f}, {2.0f, 0.0f, 0.0f}},
                                                        Body{{0.5f, 0.0f, 0.0f}, {-2.0f, 0.0f, 0.0f}}});
        EXPECT_TRUE(every_hit(s.world, s.id, 30).empty()) << on << " " << threshold;
    }
}

// Across a collision group, each emitter that asks gets its own particle's
// side of the contact.
TEST(ContactEvents, GroupMembersEachReportTheirSide) {
    for (const bool second_asks : {false, true}) {
        World world;
        world.create_emitter(std::make_shared<EmitterDesc>(balls(1, true)));
        world.create_emitter(std::make_shared<EmitterDesc>(balls(1, second_asks)));
        world.play();
        const std::vector<EmitterId> ids = test::inject_all(
            world, {{Body{{-0.5f, 0.0f, 0.0f}, {2.0f, 0.0f, 0.0f}}}, {Body{{0.5f, 0.0f, 0.0f}, {-2.0f, 0.0f, 0.0f}}}});
        std::vector<HitEvent> a, b;
        for (int f = 0; f < 30; ++f) {
            world.step(kDt);
            for (const HitEvent& e : world.events(ids[0]).hits) a.push_back(e);
            for (const HitEvent& e : world.events(ids[1]).hits) b.push_back(e);
        }
        ASSERT_EQ(a.size(), 1u);
        EXPECT_EQ(a[0].emitter, ids[0]);
        EXPECT_EQ(a[0].other_emitter, ids[1]);
        EXPECT_NEAR(a[0].normal.x, -1.0f, 1e-4f);
        EXPECT_NEAR(a[0].impulse, 4.0f, 1e-3f);
        if (!second_asks) {
            EXPECT_TRUE(b.empty());
            continue;
        }
        ASSERT_EQ(b.size(), 1u);
        EXPECT_EQ(b[0].other_emitter, ids[0]);
        EXPECT_NEAR(b[0].normal.x, 1.0f, 1e-4f);
        EXPECT_EQ(b[0].impulse, a[0].impulse);
        EXPECT_EQ(b[0].time, a[0].time);
    }
}

EmitterDesc crowd(std::uint32_t capacity) {
    EmitterDesc d = balls(0, true);
    d.physics.forces.mode = ForceMode::gravity;
    d.physics.collider.radius = FloatValue::fixed(0.05f);
    d.physics.collider.restitution = FloatValue::fixed(0.5f);
    d.physics.boundary.type = BoundaryType::box;
    d.physics.boundary.box_min = vec3{-0.5f, 0.0f, -0.5f};
    d.physics.boundary.box_max = vec3{0.5f, 2.0f, 0.5f};
    d.spawning.mode = SpawnMode::flow;
    d.spawning.rate = 900.0f;
    d.spawning.max_particles = 900;
    d.instantiation.shape.type = ShapeType::sphere;
    d.instantiation.shape.radius = 0.3f;
    d.instantiation.shape.position = vec3{0.0f, 1.2f, 0.0f};
    d.events.capacity = capacity;
    d.events.hit_impulse_threshold = 0.01f;
    return d;
}

struct Record {
    std::uint32_t kept = 0, dropped = 0;
    std::vector<std::uint32_t> particles;
};

Record crowd_events(std::uint32_t threads, std::uint32_t capacity) {
    WorldDesc w;
    w.threads = threads;
    World world(w);
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(crowd(capacity)));
    world.play();
    Record r;
    for (int f = 0; f < 90; ++f) {
        world.step(kDt);
        const EmitterEvents e = world.events(id);
        r.kept += static_cast<std::uint32_t>(e.hits.size());
        r.dropped += e.hits_dropped;
        EXPECT_LE(e.hits.size(), capacity);
        for (const HitEvent& h : e.hits) {
            EXPECT_GE(h.impulse, 0.01f);
            EXPECT_TRUE(std::isfinite(h.position.x) && std::isfinite(h.normal.y));
            r.particles.push_back(h.particle);
        }
    }
    return r;
}

TEST(ContactEvents, BoundedCountedAndTheSameOnAnyNumberOfThreads) {
    const Record wide = crowd_events(1, 100000);
    EXPECT_GT(wide.kept, 200u);
    EXPECT_EQ(wide.dropped, 0u);
    const Record narrow = crowd_events(1, 8);
    EXPECT_GT(narrow.dropped, 0u);
    EXPECT_EQ(narrow.kept + narrow.dropped, wide.kept);  // every contact kept or counted
    const Record two = crowd_events(2, 8);
    EXPECT_EQ(two.particles, narrow.particles);
    EXPECT_EQ(two.dropped, narrow.dropped);
}

}  // namespace
}  // namespace mote
