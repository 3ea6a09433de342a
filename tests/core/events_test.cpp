// Gameplay events (mote/events.hpp) and kill and trigger volumes
// (mote/volume.hpp): what is recorded, how much, in which order, on both
// update paths and for any thread count.

#include <algorithm>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mote {
namespace {

constexpr float kG = 9.81f;
constexpr float kR = 0.05f;
constexpr float kDt = 1.0f / 60.0f;

EmitterDesc balls(bool inter) {
    EmitterDesc d = test::falling_balls(inter, kR, kG);
    d.physics.collider.mass = FloatValue::fixed(2.0f);
    d.events.hits = d.events.deaths = d.events.triggers = true;
    return d;
}

using Scene = test::InjectedScene;

ColliderDesc crate() {
    ColliderDesc c;
    c.shape = ColliderShape::box;
    c.half_extents = vec3{1.0f};
    c.restitution = 0.0f;
    return c;
}

using test::path_name;

// Every event of `steps` steps, concatenated.
struct Recorded {
    std::vector<HitEvent> hits;
    std::vector<DeathEvent> deaths;
    std::vector<TriggerEvent> triggers;
    std::uint64_t dropped = 0;
    std::uint64_t killed = 0;
};

Recorded record(World& world, EmitterId id, int steps) {
    Recorded r;
    for (int s = 0; s < steps; ++s) {
        world.step(kDt);
        const EmitterEvents e = world.events(id);
        r.hits.insert(r.hits.end(), e.hits.begin(), e.hits.end());
        r.deaths.insert(r.deaths.end(), e.deaths.begin(), e.deaths.end());
        r.triggers.insert(r.triggers.end(), e.triggers.begin(), e.triggers.end());
        r.dropped += e.hits_dropped + e.deaths_dropped + e.triggers_dropped;
        r.killed += world.stats(id).killed;
    }
    return r;
}

class HitEvents : public ::testing::TestWithParam<bool> {};

// Dropped from h above the crate, the particle meets it at sqrt(2 g h): one
// hit (the resting contacts after it are under the threshold), where and
// how the geometry says, with the impulse of a 2 kg particle that stops.
TEST_P(HitEvents, ADropOnABoxGivesOneHitAtTheAnalyticSpeed) {
    EmitterDesc d = balls(GetParam());
    d.events.hit_impulse_threshold = 1.0f;
    const float h = 1.0f;
    Scene s(d, {{{0.0f, 1.0f + kR + h, 0.0f}}});
    const ColliderId box = s.world.create_collider(crate());
    const Recorded r = record(s.world, s.id, 120);
    ASSERT_EQ(r.hits.size(), 1u);
    const HitEvent& e = r.hits[0];
    const float expected = std::sqrt(2.0f * kG * h);
    EXPECT_NEAR(e.normal_speed, expected, 0.03f * expected);
    EXPECT_NEAR(e.impulse, 2.0f * e.normal_speed, 0.05f * expected);
    EXPECT_NEAR(e.position.y, 1.0f + kR, 1e-3f);
    EXPECT_NEAR(e.position.x, 0.0f, 1e-5f);
    EXPECT_NEAR(e.normal.y, 1.0f, 1e-5f);
    EXPECT_TRUE(e.collider == box);
    EXPECT_TRUE(e.emitter == s.id);
    EXPECT_EQ(e.particle, 0u);
    EXPECT_EQ(e.other_particle, kNoParticle);
    EXPECT_EQ(r.dropped, 0u);
}

TEST_P(HitEvents, TheImpulseThresholdFilters) {
    for (const float factor : {0.9f, 1.1f}) {
        EmitterDesc d = balls(GetParam());
        const float impulse = 2.0f * std::sqrt(2.0f * kG * 1.0f);
        d.events.hit_impulse_threshold = factor * impulse;
        Scene s(d, {{{0.0f, 2.0f + kR, 0.0f}}});
        s.world.create_collider(crate());
        EXPECT_EQ(record(s.world, s.id, 120).hits.size(), factor < 1.0f ? 1u : 0u) << "threshold x" << factor;
    }
}

// 50 particles land in the same step; 10 fit: the first 10 in pool order,
// the other 40 counted.
TEST_P(HitEvents, TheCapacityBoundsAndTheOverflowIsExact) {
    EmitterDesc d = balls(GetParam());
    d.events.hit_impulse_threshold = 1.0f;
    d.events.capacity = 10;
    std::vector<test::Body> row;
    for (int k = 0; k < 50; ++k) row.push_back({{-3.0f + 0.12f * float(k), 0.5f + kR, 0.0f}});
    Scene s(d, row);
    ColliderDesc floor = crate();
    floor.shape = ColliderShape::plane;
    s.world.create_collider(floor);
    bool landed = false;
    for (int step = 0; step < 60 && !landed; ++step) {
        s.world.step(kDt);
        const EmitterEvents e = s.world.events(s.id);
        if (e.hits.empty()) {
            EXPECT_EQ(e.hits_dropped, 0u);
            continue;
        }
        landed = true;
        ASSERT_EQ(e.hits.size(), 10u);
        EXPECT_EQ(e.hits_dropped, 40u);
        for (std::uint32_t k = 0; k < 10; ++k) EXPECT_EQ(e.hits[k].particle, k);
    }
    EXPECT_TRUE(landed);
}

INSTANTIATE_TEST_SUITE_P(BothPaths, HitEvents, ::testing::Bool(), path_name);

class DeathEvents : public ::testing::TestWithParam<bool> {};

// A fountain whose particles live 0.5 s: every death by age is reported,
// as many as the stats count and the spawned minus the living.
TEST_P(DeathEvents, DeathsByAgeMatchTheExpired) {
    EmitterDesc d = balls(GetParam());
    d.spawning.mode = SpawnMode::flow;
    d.spawning.rate = 200.0f;
    d.playback.loop = true;
    d.instantiation.lifetime = {Lifetime::Mode::fixed, 0.5f, 0.5f, 0.5f};
    d.instantiation.velocity.mode = InitialVelocity::Mode::fixed;
    d.instantiation.velocity.fixed = {0.0f, 3.0f, 0.0f};
    World world;
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    const Recorded r = record(world, id, 120);
    ASSERT_GT(r.deaths.size(), 200u);
    EXPECT_EQ(r.deaths.size(), r.killed);
    EXPECT_EQ(r.deaths.size(), world.stats(id).total_spawned - world.stats(id).alive);
    for (const DeathEvent& e : r.deaths) EXPECT_EQ(e.cause, DeathCause::age);
    for (std::size_t k = 1; k < r.deaths.size(); ++k) EXPECT_LT(r.deaths[k - 1].particle, r.deaths[k].particle);
}

// A kill boundary's deaths name their cause.
TEST_P(DeathEvents, AKillBoundarysDeathsSayBoundary) {
    EmitterDesc d = balls(GetParam());
    d.physics.boundary.type = BoundaryType::plane;
    d.physics.boundary.effect = BoundaryEffect::kill;
    Scene s(d, {{{0.0f, 1.0f, 0.0f}}, {{1.0f, 2.0f, 0.0f}}});
    const Recorded r = record(s.world, s.id, 60);
    ASSERT_EQ(r.deaths.size(), 2u);
    EXPECT_EQ(r.deaths[0].particle, 0u);
    EXPECT_EQ(r.deaths[1].particle, 1u);
    for (const DeathEvent& e : r.deaths) {
        EXPECT_EQ(e.cause, DeathCause::boundary);
        EXPECT_LT(e.velocity.y, 0.0f);
    }
}

// Rain through a kill box: no centre is ever left inside it, and each
// death is reported with the volume.
TEST_P(DeathEvents, AKillVolumeLeavesNoParticleInside) {
    EmitterDesc d = balls(GetParam());
    std::vector<test::Body> rain;
    for (int k = 0; k < 40; ++k) rain.push_back({{-0.975f + 0.05f * float(k), 2.0f + 0.1f * float(k % 7), 0.0f}});
    Scene s(d, rain);
    VolumeDesc kill;
    kill.kind = VolumeKind::kill;
    kill.half_extents = {0.5f, 0.05f, 0.5f};  // thinner than a step's fall at the end
    const VolumeId volume = s.world.create_volume(kill, {{0.0f, 0.0f, 0.0f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
    ASSERT_FALSE(volume.is_null());
    std::uint64_t deaths = 0;
    for (int step = 0; step < 90; ++step) {
        s.world.step(kDt);
        const ParticleView p = s.world.particles(s.id);
        for (std::size_t i = 0; i < p.size(); ++i) {
            const vec3 x = p.position(i);
            EXPECT_FALSE(std::abs(x.x) <= 0.5f && std::abs(x.y) <= 0.05f && std::abs(x.z) <= 0.5f)
                << "particle " << p.id[i] << " inside at step " << step;
        }
        for (const DeathEvent& e : s.world.events(s.id).deaths) {
            EXPECT_EQ(e.cause, DeathCause::kill_volume);
            EXPECT_TRUE(e.volume == volume);
            ++deaths;
        }
        EXPECT_EQ(s.world.events(s.id).deaths.size(), s.world.stats(s.id).killed);
    }
    EXPECT_EQ(deaths, 20u);  // x in [-0.5, 0.5]: k = 10 .. 29
}

INSTANTIATE_TEST_SUITE_P(BothPaths, DeathEvents, ::testing::Bool(), path_name);

class TriggerEvents : public ::testing::TestWithParam<float> {};

// A particle flying through a trigger enters it once and leaves it once,
// slow (many updates inside) or fast (through it within one update).
TEST_P(TriggerEvents, AFlightThroughGivesOneEnterAndOneLeave) {
    EmitterDesc d = balls(false);
    d.physics.forces.mode = ForceMode::none;
    Scene s(d, {{{-3.0f, 0.0f, 0.0f}, {GetParam(), 0.0f, 0.0f}}});
    VolumeDesc trigger;
    trigger.kind = VolumeKind::trigger;
    trigger.half_extents = {0.5f, 0.5f, 0.5f};
    const VolumeId volume = s.world.create_volume(trigger);
    const Recorded r = record(s.world, s.id, 120);
    ASSERT_EQ(r.triggers.size(), 2u);
    EXPECT_EQ(r.triggers[0].change, TriggerChange::enter);
    EXPECT_EQ(r.triggers[1].change, TriggerChange::leave);
    for (const TriggerEvent& e : r.triggers) {
        EXPECT_TRUE(e.volume == volume);
        EXPECT_EQ(e.particle, 0u);
    }
    EXPECT_LE(r.triggers[0].position.x, -0.5f + GetParam() * kDt);
    EXPECT_LE(r.triggers[0].time, r.triggers[1].time);
}

INSTANTIATE_TEST_SUITE_P(Speeds, TriggerEvents, ::testing::Values(5.0f, 200.0f));

// A particle that dies inside a trigger leaves it: every enter has its leave.
TEST(TriggerEvents, DyingInsideCountsAsLeaving) {
    EmitterDesc d = balls(false);
    d.physics.forces.mode = ForceMode::none;
    Scene s(d, {{{-3.0f, 0.0f, 0.0f}, {5.0f, 0.0f, 0.0f}}});
    VolumeDesc trigger;
    trigger.half_extents = vec3{1.0f};
    s.world.create_volume(trigger);
    VolumeDesc kill;
    kill.kind = VolumeKind::kill;
    kill.shape = VolumeShape::sphere;
    kill.radius = 0.2f;
    s.world.create_volume(kill);
    const Recorded r = record(s.world, s.id, 60);
    ASSERT_EQ(r.triggers.size(), 2u);
    EXPECT_EQ(r.triggers[0].change, TriggerChange::enter);
    EXPECT_EQ(r.triggers[1].change, TriggerChange::leave);
    ASSERT_EQ(r.deaths.size(), 1u);
    EXPECT_EQ(r.deaths[0].cause, DeathCause::kill_volume);
    EXPECT_NEAR(r.deaths[0].position.x, -0.2f, 1e-3f);  // where it entered
}

// Volumes outside the emitter's mask do nothing.
TEST(Volumes, TheMaskSelectsLayers) {
    EmitterDesc d = balls(false);
    d.physics.forces.mode = ForceMode::none;
    d.events.volume_mask = 1u << 3;
    Scene s(d, {{{-3.0f, 0.0f, 0.0f}, {5.0f, 0.0f, 0.0f}}});
    VolumeDesc kill;
    kill.kind = VolumeKind::kill;
    kill.layer = 2;
    s.world.create_volume(kill);
    test::run(s.world, 120, kDt);
    EXPECT_EQ(s.world.particles(s.id).size(), 1u);
}

TEST(Volumes, HandlesAreGenerationalAndBadDescsRefused) {
    World world;
    VolumeDesc v;
    const VolumeId a = world.create_volume(v);
    EXPECT_TRUE(world.is_valid(a));
    world.set_volume_transform(a, {{1.0f, 2.0f, 3.0f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
    EXPECT_EQ(world.volume_transform(a).position, (vec3{1.0f, 2.0f, 3.0f}));
    world.destroy_volume(a);
    EXPECT_FALSE(world.is_valid(a));
    const VolumeId b = world.create_volume(v);
    EXPECT_EQ(b.index, a.index);
    EXPECT_FALSE(world.is_valid(a));
    EXPECT_EQ(world.volumes().size(), 1u);
    v.shape = VolumeShape::sphere;
    v.radius = -1.0f;
    v.layer = 40;
    std::vector<Problem> problems;
    EXPECT_TRUE(world.create_volume(v, {}, &problems).is_null());
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].message(), "radius: must be > 0, got -1");
    EXPECT_EQ(problems[1].path, "layer");
}

TEST(EventSettings, BadValuesAreRefusedWithTheirRules) {
    EmitterDesc d;
    d.events.capacity = 0;
    d.events.hit_impulse_threshold = -1.0f;
    const std::vector<Problem> problems = validate(d);
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].message(), "events.hit_impulse_threshold: must be >= 0, got -1");
    EXPECT_EQ(problems[1].message(), "events.capacity: must be in [1, 1048576], got 0");
}

// Bits of every event of a busy scene: many ranges of the contacts, both
// paths, volumes; the same for 1 and 3 threads.
std::vector<unsigned char> event_bits(std::uint32_t threads) {
    WorldDesc w;
    w.threads = threads;
    World world(w);
    ColliderDesc floor;
    floor.shape = ColliderShape::plane;
    world.create_collider(floor);
    world.create_collider(crate(), {{2.0f, 0.0f, 0.0f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
    VolumeDesc kill;
    kill.kind = VolumeKind::kill;
    kill.shape = VolumeShape::sphere;
    world.create_volume(kill, {{-1.5f, 1.0f, 0.0f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
    VolumeDesc trigger;
    trigger.shape = VolumeShape::capsule;
    world.create_volume(trigger, {{0.5f, 2.0f, 0.0f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
    std::vector<EmitterId> ids;
    for (const bool inter : {false, true}) {
        EmitterDesc d = balls(inter);
        d.spawning.mode = SpawnMode::flow;
        d.spawning.rate = inter ? 1500.0f : 30000.0f;
        d.spawning.max_particles = inter ? 2000 : 40000;
        d.playback.loop = true;
        d.physics.collider.radius = FloatValue::random(0.02f, 0.04f);
        d.physics.collider.mass = FloatValue::random(0.5f, 2.0f);
        d.instantiation.lifetime = {Lifetime::Mode::random, 1.0f, 0.6f, 1.2f};
        d.instantiation.shape.type = ShapeType::box;
        d.instantiation.shape.position = {0.0f, 3.0f, 0.0f};
        d.instantiation.shape.box_size = {4.0f, 0.5f, 1.0f};
        d.instantiation.velocity.mode = InitialVelocity::Mode::per_axis;
        d.instantiation.velocity.per_axis = {FloatValue::random(-2.0f, 2.0f), FloatValue::random(0.0f, 3.0f),
                                             FloatValue::random(-1.0f, 1.0f)};
        d.events.capacity = 5000;
        ids.push_back(world.create_emitter(std::make_shared<EmitterDesc>(d)));
        world.play(ids.back());
    }
    std::vector<unsigned char> bits;
    const auto add = [&](const void* p, std::size_t n) {
        bits.insert(bits.end(), static_cast<const unsigned char*>(p), static_cast<const unsigned char*>(p) + n);
    };
    std::size_t counts[3] = {0, 0, 0};
    for (int step = 0; step < 90; ++step) {
        world.step(kDt);
        for (const EmitterId id : ids) {
            const EmitterEvents e = world.events(id);
            for (const HitEvent& h : e.hits) add(&h, sizeof h);  // no padding: floats, doubles, ids
            for (const DeathEvent& x : e.deaths) add(&x.position, sizeof x.position), add(&x.particle, 4);
            for (const TriggerEvent& t : e.triggers) add(&t.position, sizeof t.position), add(&t.particle, 4);
            add(&e.hits_dropped, 4), add(&e.deaths_dropped, 4), add(&e.triggers_dropped, 4);
            counts[0] += e.hits.size(), counts[1] += e.deaths.size(), counts[2] += e.triggers.size();
        }
    }
    EXPECT_GT(counts[0], 1000u);
    EXPECT_GT(counts[1], 1000u);
    EXPECT_GT(counts[2], 100u);
    return bits;
}

TEST(EventOrder, TheSameForOneAndThreeThreads) { EXPECT_TRUE(event_bits(1) == event_bits(3)); }

// Recording changes nothing: the same bits with every kind on or off.
TEST(EventSettings, RecordingChangesNoParticle) {
    std::uint64_t hashes[2];
    for (const bool on : {false, true}) {
        World world;
        world.create_collider(crate());
        VolumeDesc trigger;
        world.create_volume(trigger, {{0.0f, 2.0f, 0.0f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
        for (const bool inter : {false, true}) {
            EmitterDesc d = balls(inter);
            d.spawning.mode = SpawnMode::flow;
            d.spawning.rate = 300.0f;
            d.playback.loop = true;
            d.instantiation.lifetime = {Lifetime::Mode::fixed, 1.0f, 1.0f, 1.0f};
            d.instantiation.shape.type = ShapeType::box;
            d.instantiation.shape.position = {0.0f, 3.0f, 0.0f};
            d.events.hits = d.events.deaths = d.events.triggers = on;
            world.play(world.create_emitter(std::make_shared<EmitterDesc>(d)));
        }
        test::run(world, 120, kDt);
        hashes[on ? 1 : 0] = world.state_hash();
    }
    EXPECT_EQ(hashes[0], hashes[1]);
}

// Events off, nothing is recorded even where things happen.
TEST(EventSettings, OffByDefault) {
    EmitterDesc d = balls(false);
    d.events = {};
    Scene s(d, {{{0.0f, 2.0f, 0.0f}}});
    s.world.create_collider(crate());
    const Recorded r = record(s.world, s.id, 60);
    EXPECT_TRUE(r.hits.empty() && r.deaths.empty() && r.triggers.empty());
}

}  // namespace
}  // namespace mote
