// Version 7's spawning over time: the burst list, rate over distance and
// prewarm. Counts are exact, shots do not depend on how time is cut, and
// prewarm is the cycle it stands for.

#include <cmath>

#include <gtest/gtest.h>

#include "emission.hpp"
#include "test_support.hpp"

namespace mote {
namespace {

EmitterDesc with_bursts(std::vector<Burst> bursts, float duration = 10.0f, bool loop = false) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.bursts = std::move(bursts);
    d.spawning.max_particles = 1'000'000;
    d.playback.duration = duration;
    d.playback.loop = loop;
    return d;
}

Burst burst(float time, std::uint32_t count, std::uint32_t cycles = 1, float interval = 1.0f) {
    Burst b;
    b.time = time;
    b.count_min = b.count_max = count;
    b.cycles = cycles;
    b.interval = interval;
    return b;
}

struct Played {
    explicit Played(const EmitterDesc& d, WorldDesc w = test::engine_par_world())
        : world(w), desc(std::make_shared<EmitterDesc>(d)) {
        id = world.create_emitter(desc);
        world.play(id);
    }
    std::uint64_t spawned() const { return world.stats(id).total_spawned; }
    World world;
    std::shared_ptr<EmitterDesc> desc;
    EmitterId id;
};

TEST(Bursts, FireAtTheirTimesWithTheirCounts) {
    Played r(with_bursts({burst(0.5f, 7), burst(1.25f, 3, 3, 0.5f)}));
    // Shots at 0.5 (7) and 1.25, 1.75, 2.25 (3 each); steps of 0.25 s end on each.
    const std::uint64_t expected[] = {0, 0, 7, 7, 7, 10, 10, 13, 13, 16, 16, 16};
    for (std::uint64_t want : expected) {
        r.world.step(0.25f);
        EXPECT_EQ(r.spawned(), want) << r.world.stats(r.id).total_time;
    }
}

TEST(Bursts, RepeatEveryCycleAndUntilItEndsWithCyclesZero) {
    // Looping cycles of 2 s; shots at 0.5 + k 0.4 < 2: 0.5, 0.9, 1.3, 1.7 (4 a cycle).
    Played r(with_bursts({burst(0.5f, 2, 0, 0.4f)}, 2.0f, true));
    test::run(r.world, 600, 0.01f);  // 6 s: three cycles
    EXPECT_EQ(r.spawned(), 3u * 4u * 2u);
    EXPECT_EQ(detail::burst_shots_per_cycle(burst(0.5f, 2, 0, 0.4f), 2.0), 4.0);
    EXPECT_EQ(detail::burst_shots_per_cycle(burst(0.5f, 2, 2, 0.4f), 2.0), 2.0);
    EXPECT_EQ(detail::burst_shots_per_cycle(burst(2.5f, 2, 1, 0.4f), 2.0), 0.0);  // after the cycle's end
}

TEST(Bursts, RandomCountsLieInTheirRangeAndCoverIt) {
    Burst b = burst(0.0f, 0, 0, 0.01f);
    b.count_min = 2, b.count_max = 5;
    const EmitterDesc d = with_bursts({b}, 1000.0f);
    std::uint64_t seen[6] = {};
    double sum = 0;
    for (double t = 0.0; t < 10.0; t += 0.01) {
        // Shots one at a time: [t, t + 0.01) holds exactly shot round(t / 0.01).
        const auto e = detail::burst_particles(d, 99, t - 0.001, t + 0.009);
        ASSERT_GE(e.particles, 2u);
        ASSERT_LE(e.particles, 5u);
        ++seen[e.particles];
        sum += double(e.particles);
    }
    for (int k = 2; k <= 5; ++k) EXPECT_GT(seen[k], 150u) << k;  // a quarter of 1000 each, roughly
    EXPECT_NEAR(sum / 1000.0, 3.5, 0.1);
}

TEST(Bursts, ProbabilityFiresThatShareOfShots) {
    Burst b = burst(0.0f, 1, 0, 0.001f);
    b.probability = 0.3f;
    const EmitterDesc d = with_bursts({b}, 1000.0f);
    const auto e = detail::burst_particles(d, 5, 0.0, 20.0);  // 20000 shots
    EXPECT_NEAR(double(e.particles) / 20000.0, 0.3, 0.015);
    b.probability = 0.0f;
    EXPECT_EQ(detail::burst_particles(with_bursts({b}, 1000.0f), 5, 0.0, 20.0).particles, 0u);
}

TEST(Bursts, CutIntoAnyStepsGivesTheSameShots) {
    Burst a = burst(0.1f, 0, 0, 0.07f);
    a.count_min = 1, a.count_max = 9;
    a.probability = 0.6f;
    Burst b = burst(0.35f, 4, 5, 0.33f);
    const EmitterDesc d = with_bursts({a, b}, 3.0f, true);
    std::uint64_t reference = 0;
    for (int steps : {1, 7, 60, 600, 997}) {
        Played r(d);
        test::run(r.world, steps, 6.0f / float(steps));
        if (steps == 1) reference = r.spawned();
        EXPECT_EQ(r.spawned(), reference) << steps << " steps";
    }
    // And the exact sum of the shots, one by one.
    std::uint64_t by_shot = 0;
    for (int k = 0; k < 6000; ++k) by_shot += detail::burst_particles(d, 0, k * 0.001, (k + 1) * 0.001).particles;
    EXPECT_EQ(by_shot, detail::burst_particles(d, 0, 0.0, 6.0).particles);
    EXPECT_GT(reference, 0u);
}

TEST(Bursts, AddToTheModesParticlesAndRespectTheDelay) {
    EmitterDesc d = with_bursts({burst(0.5f, 10)});
    d.spawning.mode = SpawnMode::flow;
    d.spawning.rate = 4.0f;
    d.playback.start_delay = 1.0f;
    Played r(d);
    test::run(r.world, 100, 0.01f);  // 1 s: all delay
    EXPECT_EQ(r.spawned(), 0u);
    test::run(r.world, 110, 0.01f);  // 1.1 s of emission: 4 of flow, 10 of the burst
    EXPECT_EQ(r.spawned(), 14u);
}

TEST(Bursts, CapTheShotsOfOneUpdate) {
    Burst b = burst(0.0f, 1, 0, 1e-4f);
    const EmitterDesc d = with_bursts({b}, 1e6f);
    const auto e = detail::burst_particles(d, 1, 0.0, 100.0);  // a million instants
    EXPECT_EQ(e.particles, kMaxShotsPerUpdate);
    EXPECT_GT(e.dropped_time, 80.0);
}

// An emitter moving along +x at `speed` m/s for `metres`, steps of 1/60 s.
std::uint64_t trail(float speed, float metres, float per_metre) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.rate_over_distance = per_metre;
    d.spawning.max_particles = 1'000'000;
    Played r(d);
    const float dt = 1.0f / 60.0f;
    const int steps = static_cast<int>(std::lround(metres / (speed * dt)));
    r.world.step(dt);  // notes the start
    for (int k = 1; k <= steps; ++k) {
        r.world.set_transform(r.id, {vec3{speed * dt * float(k), 0.0f, 0.0f}, quat{1, 0, 0, 0}});
        r.world.step(dt);
    }
    return r.spawned();
}

TEST(RateOverDistance, SameCountPerMetreAtAnySpeed) {
    // 100 m at 1, 10 and 100 m/s (6000, 600 and 60 steps): 7.5 per metre is 750.
    for (float speed : {1.0f, 10.0f, 100.0f}) {
        EXPECT_NEAR(double(trail(speed, 100.0f, 7.5f)), 750.0, 1.0) << speed << " m/s";
    }
    EXPECT_EQ(trail(10.0f, 100.0f, 0.0f), 0u);
}

TEST(RateOverDistance, TrailIsEvenlySpacedAlongThePath) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.rate_over_distance = 4.0f;  // one every 0.25 m
    Played r(d);
    r.world.step(0.01f);
    // Three big jumps of 1.3 m: the trail's spacing does not see the steps.
    for (int k = 1; k <= 3; ++k) {
        r.world.set_transform(r.id, {vec3{1.3f * float(k), 0.0f, 0.0f}, quat{1, 0, 0, 0}});
        r.world.step(0.01f);
    }
    const ParticleView p = r.world.particles(r.id);
    ASSERT_EQ(p.size(), 15u);  // floor(3.9 * 4)
    std::vector<float> xs(p.x.begin(), p.x.end());
    std::sort(xs.begin(), xs.end());
    for (std::size_t i = 0; i < xs.size(); ++i) EXPECT_NEAR(xs[i], 0.25f * float(i + 1), 1e-4f) << i;
    // Born along the update too: earlier on the path, older.
    EXPECT_LT(p.birth_time[0], p.birth_time[4]);
}

TEST(RateOverDistance, NoTrailWhileStillOrBeforeTheFirstUpdate) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.rate_over_distance = 10.0f;
    Played r(d);
    r.world.set_transform(r.id, {vec3{5, 0, 0}, quat{1, 0, 0, 0}});  // before any update: no path yet
    test::run(r.world, 10, 0.1f);
    EXPECT_EQ(r.spawned(), 0u);
}

TEST(RateOverDistance, SnapshotKeepsTheCarry) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.rate_over_distance = 3.0f;
    Played a(d);
    a.world.step(0.01f);
    a.world.set_transform(a.id, {vec3{0.5f, 0, 0}, quat{1, 0, 0, 0}});  // 1.5 owed: one spawned, 0.5 carried
    a.world.step(0.01f);
    const WorldState state = a.world.capture_state();
    ASSERT_EQ(state.emitters.size(), 1u);
    EXPECT_NEAR(state.emitters[0].distance_carry, 0.5, 1e-6);
    EXPECT_TRUE(state.emitters[0].has_last_position);
    World b(test::engine_par_world());
    std::vector<EmitterId> ids;
    ASSERT_TRUE(b.restore_state(state, &ids).empty());
    for (World* w : {&a.world, static_cast<World*>(&b)}) {
        const EmitterId id = w == &b ? ids[0] : a.id;
        w->set_transform(id, {vec3{1.0f, 0, 0}, quat{1, 0, 0, 0}});  // 0.5 + 1.5: two more
        w->step(0.01f);
        EXPECT_EQ(w->stats(id).total_spawned, 3u);
    }
    EXPECT_EQ(a.world.state_hash(), b.state_hash());
}

EmitterDesc campfire_like() {
    EmitterDesc d;
    d.seed = 17;
    d.spawning.rate = 40.0f;
    d.spawning.bursts = {burst(0.2f, 5, 0, 0.3f)};
    d.playback.duration = 2.0f;
    d.instantiation.shape.type = ShapeType::cone;
    d.instantiation.velocity.mode = InitialVelocity::Mode::along_shape;
    d.instantiation.velocity.randomize = 0.2f;
    d.instantiation.lifetime = {Lifetime::Mode::random, 1.0f, 0.5f, 1.5f};
    return d;
}

TEST(Prewarm, EqualsACycleRunByHand) {
    for (float delay : {0.0f, 0.25f}) {
        EmitterDesc d = campfire_like();
        d.playback.start_delay = delay;
        d.playback.prewarm = false;
        Played by_hand(d);
        int steps = 0;
        while (by_hand.world.stats(by_hand.id).total_time < double(delay) + 2.0) {
            by_hand.world.step(kPrewarmStep);
            ++steps;
        }
        d.playback.prewarm = true;
        Played warm(d);
        EXPECT_EQ(warm.world.state_hash(), by_hand.world.state_hash()) << delay;
        EXPECT_EQ(warm.world.stats(warm.id).total_time, by_hand.world.stats(by_hand.id).total_time);
        EXPECT_EQ(steps, static_cast<int>(std::ceil((delay + 2.0) / double(kPrewarmStep) - 1e-6)));
        EXPECT_GT(warm.world.stats(warm.id).alive, 0u);
        // And the steps after it go on alike.
        test::run(warm.world, 30, 0.02f);
        test::run(by_hand.world, 30, 0.02f);
        EXPECT_EQ(warm.world.state_hash(), by_hand.world.state_hash());
    }
}

TEST(Prewarm, OnlyFromStopAndBounded) {
    EmitterDesc d = campfire_like();
    d.playback.prewarm = true;
    Played r(d);
    const double after = r.world.stats(r.id).total_time;
    EXPECT_GE(after, 2.0);
    r.world.pause(r.id);
    r.world.play(r.id);  // from paused: no second prewarm
    EXPECT_EQ(r.world.stats(r.id).total_time, after);
    // A cycle of a year prewarms kMaxPrewarmSteps steps only.
    d.playback.duration = 3.15e7f;
    d.spawning.bursts.clear();
    d.spawning.rate = 0.0f;
    Played long_cycle(d);
    EXPECT_NEAR(long_cycle.world.stats(long_cycle.id).total_time, 100000.0 * double(kPrewarmStep), 1e-3);
}

std::uint64_t threaded_hash(std::uint32_t threads) {
    WorldDesc w = test::engine_par_world();
    w.threads = threads;
    World world(w);
    EmitterDesc d = campfire_like();
    d.playback.prewarm = true;
    d.spawning.rate_over_distance = 20.0f;
    d.spawning.max_particles = 50'000;
    d.spawning.rate = 20000.0f;  // above the threads' sharing threshold
    d.instantiation.shape.type = ShapeType::box;
    d.instantiation.shape.emit_from = EmitFrom::edge;
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    for (int k = 0; k < 40; ++k) {
        world.set_transform(id, {vec3{std::sin(0.2f * float(k)), 0.0f, 0.1f * float(k)}, quat{1, 0, 0, 0}});
        world.step(1.0f / 60.0f);
    }
    return world.state_hash();
}

TEST(Prewarm, SameBitsWithOneAndThreeThreads) { EXPECT_EQ(threaded_hash(1), threaded_hash(3)); }

}  // namespace
}  // namespace mote
