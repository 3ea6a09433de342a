// Version 7's initial values per particle (rotation, angular velocity, size,
// colour) and the spin's integration: the draws stay in their intervals and
// are spread evenly, fixed values are exact, the angle follows the analytic
// integral, and the columns stay with their particles through the grid
// solver's reorders, removals, snapshots and any thread count.

#include <algorithm>
#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "random.hpp"
#include "test_support.hpp"

namespace mote {
namespace {

using detail::ExtraStream;
using detail::random_extra;

constexpr float kDt = 1.0f / 60.0f;

// `count` particles at once at the origin, living forever, nothing moving them.
EmitterDesc burst(std::uint32_t count) {
    EmitterDesc d = test::quiet_desc();
    d.seed = 11;
    d.spawning.count = count;
    d.spawning.max_particles = count;
    return d;
}

const EmitterState& only_emitter(const WorldState& s) { return s.emitters.at(0); }

// Every value in [lo, hi), and each quarter of the interval holds a quarter
// of them within 3 points (4,000 draws: the standard error is 0.7 points).
void expect_uniform(const std::vector<float>& values, float lo, float hi, const char* what) {
    ASSERT_FALSE(values.empty()) << what;
    std::array<int, 4> bins{};
    for (float v : values) {
        ASSERT_GE(v, lo) << what;
        ASSERT_LT(v, hi) << what;
        const auto bin = static_cast<std::size_t>(std::min(3.0f, std::floor(4.0f * (v - lo) / (hi - lo))));
        ++bins[bin];
    }
    for (int b : bins) EXPECT_NEAR(double(b) / double(values.size()), 0.25, 0.03) << what;
}

TEST(InitialValues, RandomDrawsStayInTheirIntervalsAndSpreadEvenly) {
    EmitterDesc d = burst(4000);
    d.instantiation.rotation.enabled = true;
    d.instantiation.rotation.angle = FloatValue::random(-1.0f, 2.0f);
    d.instantiation.rotation.angular_velocity = FloatValue::random(3.0f, 5.0f);
    d.instantiation.size.enabled = true;
    d.instantiation.size.value = FloatValue::random(0.5f, 1.5f);
    d.instantiation.color.enabled = true;
    d.instantiation.color.min = {0.0f, 1.0f, 0.2f, 1.0f};
    d.instantiation.color.max = {1.0f, 0.0f, 0.2f, 0.5f};
    World world;
    world.play(world.create_emitter(std::make_shared<EmitterDesc>(d)));
    world.step(kDt);
    const WorldState state = world.capture_state();
    const ParticleState& p = only_emitter(state).particles;
    ASSERT_EQ(p.x.size(), 4000u);
    ASSERT_TRUE(p.rotation.stored && p.angular_velocity.stored && p.size.stored && p.color.stored);
    expect_uniform(p.angular_velocity.values, 3.0f, 5.0f, "angular velocity");
    expect_uniform(p.size.values, 0.5f, 1.5f, "size");
    // The angle has turned by one step of its own spin.
    std::vector<float> start(p.x.size());
    for (std::size_t i = 0; i < start.size(); ++i) start[i] = p.rotation.values[i] - p.angular_velocity.values[i] * kDt;
    for (float& a : start) a = std::clamp(a, -1.0f, std::nextafter(2.0f, 0.0f));  // rounding at the ends
    expect_uniform(start, -1.0f, 2.0f, "angle");
    // One blend for the four channels: red climbs as green falls, blue stays.
    std::vector<float> blend;
    const ParticleView view = world.particles(world.emitters().at(0));
    for (std::size_t i = 0; i < view.size(); ++i) {
        const vec4 c = view.color_at(i);
        EXPECT_NEAR(c.x + c.y, 1.0f, 2.5f / 255.0f);
        EXPECT_NEAR(c.z, 0.2f, 0.5f / 255.0f);
        EXPECT_NEAR(c.w, 1.0f - 0.5f * c.x, 1.5f / 255.0f);
        blend.push_back(std::min(c.x, 0.999f));
    }
    expect_uniform(blend, 0.0f, 1.0f, "colour blend");
}

TEST(InitialValues, FixedValuesAreExactAndAFixedSpinIsNotStored) {
    EmitterDesc d = burst(50);
    d.instantiation.rotation.enabled = true;
    d.instantiation.rotation.angle = FloatValue::fixed(0.5f);
    d.instantiation.size.enabled = true;
    d.instantiation.size.value = FloatValue::fixed(2.0f);
    d.instantiation.color.enabled = true;
    d.instantiation.color.min = d.instantiation.color.max = {1.0f, 0.0f, 0.2f, 0.6f};
    World world;
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    world.step(kDt);
    const ParticleView p = world.particles(id);
    ASSERT_EQ(p.size(), 50u);
    ASSERT_FALSE(p.rotation.is_constant());
    ASSERT_FALSE(p.scale.is_constant());
    ASSERT_EQ(p.color.size(), 50u);
    const std::uint32_t packed = 255u | (0u << 8) | (51u << 16) | (153u << 24);  // 0.2 * 255 = 51, 0.6 * 255 = 153
    for (std::size_t i = 0; i < p.size(); ++i) {
        EXPECT_EQ(p.rotation[i], 0.5f);
        EXPECT_EQ(p.scale[i], 2.0f);
        EXPECT_EQ(p.color[i], packed);
    }
    EXPECT_FALSE(only_emitter(world.capture_state()).particles.angular_velocity.stored);
}

TEST(InitialValues, OffModulesStoreNothing) {
    World world;
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(burst(10)));
    world.play(id);
    world.step(kDt);
    const ParticleView p = world.particles(id);
    EXPECT_TRUE(p.rotation.is_constant());
    EXPECT_EQ(p.rotation[0], 0.0f);
    EXPECT_TRUE(p.scale.is_constant());
    EXPECT_EQ(p.scale[0], 1.0f);
    EXPECT_TRUE(p.color.empty());
    EXPECT_EQ(p.color_at(0), vec4{1.0f});
    const WorldState captured = world.capture_state();  // kept: s refers into it
    const ParticleState& s = only_emitter(captured).particles;
    EXPECT_FALSE(s.rotation.stored || s.angular_velocity.stored || s.size.stored || s.color.stored);
}

// angle(t) = a0 + w t with no curve (the pass adds w dt each update).
TEST(InitialValues, ConstantSpinTurnsTheAngleLinearly) {
    EmitterDesc d = burst(1);
    d.instantiation.rotation.enabled = true;
    d.instantiation.rotation.angle = FloatValue::fixed(0.3f);
    d.instantiation.rotation.angular_velocity = FloatValue::fixed(2.0f);
    World world;
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    for (int frame = 1; frame <= 120; ++frame) {
        world.step(kDt);
        const ParticleView p = world.particles(id);
        ASSERT_EQ(p.size(), 1u);
        EXPECT_NEAR(p.rotation[0], 0.3 + 2.0 * p.time, 1e-4) << "frame " << frame;
    }
}

// With over_lifetime falling linearly from 1 to 0 over a 2 s life:
// angle(age) = a0 + w (age - age^2 / (2 L)); the curve read at each update's
// middle age makes it exact up to rounding.
TEST(InitialValues, SpinOverLifetimeIntegratesTheCurve) {
    EmitterDesc d = burst(200);
    const float life = 2.0f;
    d.instantiation.lifetime = {Lifetime::Mode::fixed, life, life, life};
    d.instantiation.rotation.enabled = true;
    d.instantiation.rotation.angle = FloatValue::fixed(-0.25f);
    d.instantiation.rotation.angular_velocity = FloatValue::random(1.0f, 6.0f);
    d.instantiation.rotation.over_lifetime.keys = {{0.0f, 1.0f}, {1.0f, 0.0f}};
    World world;
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    test::run(world, 90, kDt);  // 1.5 s
    const WorldState state = world.capture_state();
    const ParticleState& p = only_emitter(state).particles;
    ASSERT_EQ(p.x.size(), 200u);
    for (std::size_t i = 0; i < p.x.size(); ++i) {
        const double age = only_emitter(state).clock - double(p.birth_time[i]);
        const double w = p.angular_velocity.values[i];
        EXPECT_NEAR(p.rotation.values[i], -0.25 + w * (age - age * age / (2.0 * life)), 2e-4) << i;
    }
    // Past half its life a constant-curve particle would have turned by w age: the curve slowed it.
    EXPECT_LT(p.rotation.values[0], -0.25f + p.angular_velocity.values[0] * 1.5f * 0.95f);
}

// Spheres of random values colliding in a box and dying at random ages: the
// grid solver reorders the pool (above 4,096 particles) and removals close the gaps, and every
// particle's columns must still be those of its spawn index.
EmitterDesc spinning_spheres(std::uint64_t seed, float rate = 600.0f, std::uint32_t most = 800) {
    EmitterDesc d = test::boxed_spheres(seed, rate, most);
    d.instantiation.rotation.enabled = true;
    d.instantiation.rotation.angle = FloatValue::random(0.0f, 6.0f);
    d.instantiation.rotation.angular_velocity = FloatValue::random(-4.0f, 4.0f);
    d.instantiation.size.enabled = true;
    d.instantiation.size.value = FloatValue::random(0.5f, 3.0f);
    d.instantiation.color.enabled = true;
    d.instantiation.color.min = {0.0f, 0.0f, 0.0f, 0.0f};
    d.instantiation.color.max = {1.0f, 1.0f, 1.0f, 1.0f};
    return d;
}

void expect_columns_match_spawn_draws(const EmitterState& e) {
    const ParticleState& p = e.particles;
    const Instantiation& in = e.active.instantiation;
    for (std::size_t i = 0; i < p.x.size(); ++i) {
        const std::uint64_t id = p.id[i];
        const float w = in.rotation.angular_velocity.at(random_extra(e.stream_key, id, ExtraStream::angular_velocity));
        ASSERT_EQ(p.angular_velocity.values[i], w) << "particle " << id;
        ASSERT_EQ(p.size.values[i], in.size.value.at(random_extra(e.stream_key, id, ExtraStream::size)));
        const std::uint32_t grey = p.color.values[i] & 0xffu;  // one blend: all four channels alike
        ASSERT_EQ(p.color.values[i], grey | grey << 8 | grey << 16 | grey << 24);
        EXPECT_NEAR(float(grey) / 255.0f, random_extra(e.stream_key, id, ExtraStream::color), 0.6f / 255.0f);
        const double age = e.clock - double(p.birth_time[i]);
        const float a0 = in.rotation.angle.at(random_extra(e.stream_key, id, ExtraStream::rotation));
        ASSERT_NEAR(p.rotation.values[i], a0 + w * age, 2e-4) << "particle " << id;
    }
}

TEST(InitialValues, ColumnsStayWithTheirParticlesThroughReordersAndRemovals) {
    World world;
    world.play(world.create_emitter(std::make_shared<EmitterDesc>(spinning_spheres(3, 12000.0f, 6000))));
    bool reordered = false;
    for (int frame = 0; frame < 150; ++frame) {
        world.step(kDt);
        if (frame % 30 != 29) continue;
        const WorldState state = world.capture_state();
        const EmitterState& e = only_emitter(state);
        ASSERT_GT(e.particles.x.size(), 4096u);
        reordered = reordered || !std::is_sorted(e.particles.id.begin(), e.particles.id.end());
        expect_columns_match_spawn_draws(e);
    }
    EXPECT_TRUE(reordered) << "the grid solver never reordered the pool: the test proves nothing";
    EXPECT_GT(world.stats(world.emitters().at(0)).killed, 0u);
}

TEST(InitialValues, SnapshotsRestoreTheColumnsBitForBit) {
    World world;
    world.play(world.create_emitter(std::make_shared<EmitterDesc>(spinning_spheres(5))));
    test::run(world, 60, kDt);
    const WorldState saved = world.capture_state();
    World copy;
    ASSERT_TRUE(copy.restore_state(saved).empty());
    EXPECT_EQ(copy.capture_state().emitters.at(0).particles, saved.emitters.at(0).particles);
    EXPECT_EQ(copy.state_hash(), world.state_hash());
    test::run(world, 30, kDt);
    test::run(copy, 30, kDt);
    EXPECT_EQ(copy.state_hash(), world.state_hash());
}

TEST(InitialValues, SnapshotsWhoseColumnsDisagreeWithTheDescAreRefused) {
    World world;
    world.play(world.create_emitter(std::make_shared<EmitterDesc>(spinning_spheres(5))));
    test::run(world, 10, kDt);
    auto mentions = [](const std::vector<Problem>& problems, const std::string& path, const std::string& rule) {
        return std::any_of(problems.begin(), problems.end(), [&](const Problem& p) {
            return p.path.find(path) != std::string::npos && p.rule.find(rule) != std::string::npos;
        });
    };
    WorldState short_column = world.capture_state();
    short_column.emitters[0].particles.size.values.pop_back();
    EXPECT_TRUE(mentions(World{}.restore_state(short_column), "particles.size", "as many values as x"));
    WorldState dropped = world.capture_state();
    dropped.emitters[0].particles.color = {};
    EXPECT_TRUE(mentions(World{}.restore_state(dropped), "particles.color", "must be stored"));
    WorldState broken = world.capture_state();
    broken.emitters[0].particles.size.values[0] = -1.0f;
    EXPECT_TRUE(mentions(World{}.restore_state(broken), "particles.size", "> 0"));
}

TEST(InitialValues, TheSpinIsTheSameWhateverTheThreadCount) {
    auto hash = [](std::uint32_t threads) {
        WorldDesc w;
        w.threads = threads;
        World world(w);
        for (std::uint64_t k = 0; k < 4; ++k) {
            EmitterDesc d = spinning_spheres(k + 1);
            d.instantiation.rotation.over_lifetime.keys = {{0.0f, 2.0f}, {0.5f, -1.0f}, {1.0f, 0.5f}};
            const vec3 at{3.0f * float(k), 0.0f, 0.0f};
            d.physics.boundary.box_min += at, d.physics.boundary.box_max += at;
            world.play(world.create_emitter(std::make_shared<EmitterDesc>(d), {at, quat{1, 0, 0, 0}}));
        }
        test::run(world, 90, kDt);
        return world.state_hash();
    };
    const std::uint64_t one = hash(1);
    EXPECT_EQ(hash(3), one);
}

// Turning the modules on while particles live: they keep their look (no
// angle, size 1, white) and new ones draw theirs; off again drops the columns.
TEST(InitialValues, LiveEditsAddAndDropTheColumns) {
    auto desc = std::make_shared<EmitterDesc>(burst(20));
    World world;
    const EmitterId id = world.create_emitter(desc);
    world.play(id);
    world.step(kDt);
    desc->instantiation.rotation.enabled = true;
    desc->instantiation.rotation.angular_velocity = FloatValue::fixed(1.0f);
    desc->instantiation.size.enabled = true;
    desc->instantiation.color.enabled = true;
    world.step(kDt);
    ParticleView p = world.particles(id);
    ASSERT_FALSE(p.rotation.is_constant());
    EXPECT_NEAR(p.rotation[0], kDt * 1.0f, 1e-6f);
    EXPECT_EQ(p.scale[0], 1.0f);
    EXPECT_EQ(p.color[0], 0xffffffffu);
    desc->instantiation.rotation.enabled = false;
    desc->instantiation.size.enabled = false;
    desc->instantiation.color.enabled = false;
    world.step(kDt);
    p = world.particles(id);
    EXPECT_TRUE(p.rotation.is_constant());
    EXPECT_TRUE(p.scale.is_constant());
    EXPECT_TRUE(p.color.empty());
}

}  // namespace
}  // namespace mote
