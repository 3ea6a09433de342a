// World colliders against mechanics: a particle on a slope sticks below
// atan(mu_s) and slides with g (sin - mu_d cos) above it, nothing passes a
// thin wall at 100 m/s, a kinematic platform carries what rests on it, a
// bounce never adds energy, layers select colliders; with and without
// inter-collisions (the two update paths). Plus the rules of a ColliderDesc.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "collider_grid.hpp"
#include "simd.hpp"
#include "test_support.hpp"

namespace mote {
namespace {

constexpr float kG = 9.81f;
constexpr float kR = 0.05f;

EmitterDesc balls(bool inter, float friction) {
    EmitterDesc d = test::falling_balls(inter, kR, kG);
    d.physics.collider.static_friction = friction;
    d.physics.collider.dynamic_friction = friction;
    return d;
}

using Scene = test::InjectedScene;

using test::path_name;

quat tilt_about_z(float radians) { return glm::angleAxis(radians, vec3{0.0f, 0.0f, 1.0f}); }

ColliderDesc plane(float friction, float restitution = 0.0f) {
    ColliderDesc c;
    c.shape = ColliderShape::plane;
    c.static_friction = friction;
    c.dynamic_friction = friction;
    c.restitution = restitution;
    return c;
}

// A particle resting on a plane through the origin tilted by `angle` about z
// (the slope falls towards +x... or -x: measured along the slope itself).
struct Slope {
    Slope(float angle, float mu, bool inter)
        : scene(balls(inter, mu), {{tilt_about_z(angle) * vec3{0.0f, kR, 0.0f}, vec3{0.0f}}}) {
        ColliderDesc c = plane(mu);
        c.dynamic_friction = mu;
        scene.world.create_collider(c, {vec3{0.0f}, tilt_about_z(angle)});
        down = tilt_about_z(angle) * vec3{-1.0f, 0.0f, 0.0f};
    }
    float travelled() const { return glm::dot(scene.position() - origin, down); }
    Scene scene;
    vec3 origin{0.0f};
    vec3 down{0.0f};
};

class OnASlope : public ::testing::TestWithParam<bool> {};

TEST_P(OnASlope, StaysPutBelowTheAngleOfFriction) {
    const float mu = 0.5f;
    const float angle = 0.9f * std::atan(mu);
    Slope s(angle, mu, GetParam());
    s.origin = s.scene.position();
    test::run(s.scene.world, 120, 1.0f / 60.0f);
    EXPECT_LT(std::abs(s.travelled()), 1e-3f) << "moved " << s.travelled() << " m in 2 s";
    EXPECT_LT(glm::length(s.scene.velocity()), 1e-3f);
    EXPECT_NEAR(glm::dot(s.scene.position(), tilt_about_z(angle) * vec3{0.0f, 1.0f, 0.0f}), kR, 2e-3f);
}

TEST_P(OnASlope, SlidesWithTheDynamicDecelerationAboveIt) {
    const float mu = 0.3f;
    const float angle = 30.0f * std::numbers::pi_v<float> / 180.0f;
    Slope s(angle, mu, GetParam());
    s.origin = s.scene.position();
    const float seconds = 1.0f;
    test::run(s.scene.world, 60, 1.0f / 60.0f);
    const float a = kG * (std::sin(angle) - mu * std::cos(angle));
    const float expected = 0.5f * a * seconds * seconds;
    EXPECT_NEAR(s.travelled(), expected, 0.03f * expected);
    EXPECT_NEAR(glm::dot(s.scene.velocity(), s.down), a * seconds, 0.03f * a * seconds);
}

TEST_P(OnASlope, WithoutFrictionSlidesAsOnIce) {
    const float angle = 0.3f;
    Slope s(angle, 0.0f, GetParam());
    s.origin = s.scene.position();
    test::run(s.scene.world, 60, 1.0f / 60.0f);
    const float expected = 0.5f * kG * std::sin(angle);
    EXPECT_NEAR(s.travelled(), expected, 0.03f * expected);
}

INSTANTIATE_TEST_SUITE_P(Paths, OnASlope, ::testing::Values(false, true), path_name);

class ThinWall : public ::testing::TestWithParam<bool> {};

// 100 m/s is 1.67 m per 1/60 s update, 0.21 m per substep: a 1 cm wall is
// crossed in one step and caught only by the sweep.
TEST_P(ThinWall, StopsAParticleAtAHundredMetresPerSecond) {
    EmitterDesc d = balls(GetParam(), 0.0f);
    d.physics.forces.mode = ForceMode::none;
    Scene s(d, {{vec3{-0.5f, 0.0f, 0.0f}, vec3{100.0f, 0.0f, 0.0f}}});
    ColliderDesc wall;
    wall.shape = ColliderShape::box;
    wall.half_extents = {0.005f, 1.0f, 1.0f};
    wall.restitution = 0.5f;
    s.world.create_collider(wall, {vec3{0.0f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
    for (int frame = 0; frame < 30; ++frame) {
        s.world.step(1.0f / 60.0f);
        ASSERT_LE(s.position().x, -0.005f - kR + 1e-3f) << "frame " << frame;
    }
    EXPECT_NEAR(s.velocity().x, -50.0f, 1.0f);  // bounced with e = 0.5
}

INSTANTIATE_TEST_SUITE_P(Paths, ThinWall, ::testing::Values(false, true), path_name);

// A kinematic box moved by the host at 1 m/s under a resting particle takes
// it along by friction; a static one that jumps does not.
TEST(WorldColliders, AKinematicPlatformCarriesWhatRestsOnIt) {
    Scene s(balls(false, 1.0f), {{vec3{0.0f, 0.5f + kR, 0.0f}, vec3{0.0f}}});
    ColliderDesc platform;
    platform.shape = ColliderShape::box;
    platform.half_extents = {2.0f, 0.5f, 2.0f};
    platform.kinematic = true;
    platform.static_friction = platform.dynamic_friction = 1.0f;
    const ColliderId id = s.world.create_collider(platform);
    const float dt = 1.0f / 60.0f;
    for (int frame = 1; frame <= 60; ++frame) {
        s.world.set_collider_transform(id, {vec3{float(frame) * dt, 0.0f, 0.0f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
        s.world.step(dt);
    }
    EXPECT_NEAR(s.velocity().x, 1.0f, 0.01f);
    EXPECT_NEAR(s.position().x, 1.0f, 0.08f);  // it lags while friction brings it up to speed
    EXPECT_NEAR(s.position().y, 0.5f + kR, 2e-3f);
}

// A paddle swung into a resting particle flicks it off with the paddle's speed.
TEST(WorldColliders, AKinematicPaddleGivesItsSpeed) {
    EmitterDesc d = balls(false, 0.0f);
    d.physics.forces.mode = ForceMode::none;
    Scene s(d, {{vec3{0.3f, 0.0f, 0.0f}, vec3{0.0f}}});
    ColliderDesc paddle;
    paddle.shape = ColliderShape::box;
    paddle.half_extents = {0.1f, 0.5f, 0.5f};
    paddle.kinematic = true;
    paddle.restitution = 0.0f;
    const ColliderId id = s.world.create_collider(paddle);
    const float dt = 1.0f / 60.0f;
    for (int frame = 1; frame <= 30; ++frame) {
        s.world.set_collider_transform(id, {vec3{2.0f * float(frame) * dt, 0.0f, 0.0f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
        s.world.step(dt);
    }
    EXPECT_NEAR(s.velocity().x, 2.0f, 0.05f);  // inelastic: it leaves with the paddle
    EXPECT_GE(s.position().x, 2.0f * 30.0f * dt + 0.1f + kR - 1e-3f);
}

class Bounces : public ::testing::TestWithParam<bool> {};

// Dropped onto a sphere, a box and a capsule with restitution 1 and no
// friction: the energy never grows, and nothing ends inside them.
TEST_P(Bounces, NeverAddEnergyAndNeverEndInside) {
    EmitterDesc d = balls(GetParam(), 0.0f);
    std::vector<test::Body> bodies;
    for (int k = 0; k < 9; ++k)
        bodies.push_back({vec3{-2.0f + 0.5f * float(k), 1.5f + 0.1f * float(k), 0.05f}, vec3{0.0f}});
    Scene s(d, bodies, [] {
        WorldDesc w;
        w.restitution_threshold = 0.0f;
        return w;
    }());
    ColliderDesc ball;
    ball.shape = ColliderShape::sphere;
    ball.radius = 0.4f;
    ball.restitution = 1.0f;
    ball.static_friction = ball.dynamic_friction = 0.0f;
    ColliderDesc box = ball, capsule = ball;
    box.shape = ColliderShape::box;
    box.half_extents = {0.4f, 0.3f, 0.4f};
    capsule.shape = ColliderShape::capsule;
    capsule.half_height = 0.3f;
    const quat lying = glm::angleAxis(1.2f, glm::normalize(vec3{1.0f, 0.0f, 1.0f}));
    s.world.create_collider(ball, {vec3{-1.5f, 0.0f, 0.0f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
    s.world.create_collider(box, {vec3{0.0f}, glm::angleAxis(0.4f, vec3{0.0f, 1.0f, 0.0f})});
    s.world.create_collider(capsule, {vec3{1.5f, 0.0f, 0.0f}, lying});
    const double start = test::energy(s.world.particles(s.id), 1.0f, kG).total();
    std::uint32_t hits = 0;
    for (int frame = 0; frame < 120; ++frame) {
        s.world.step(1.0f / 60.0f);
        hits += s.world.stats(s.id).collider_hits;
        const ParticleView p = s.world.particles(s.id);
        ASSERT_TRUE(test::all_finite(p));
        ASSERT_LE(test::energy(p, 1.0f, kG).total(), start * 1.001 + 1e-4) << "frame " << frame;
    }
    EXPECT_GT(hits, 5u);
}

INSTANTIATE_TEST_SUITE_P(Paths, Bounces, ::testing::Values(false, true), path_name);

TEST(WorldColliders, LayersOutsideTheMaskAreIgnored) {
    EmitterDesc d = balls(false, 0.5f);
    d.physics.collider.layer_mask = ~(1u << 3);
    Scene s(d, {{vec3{0.0f, 1.0f, 0.0f}, vec3{0.0f}}});
    ColliderDesc floor = plane(0.5f);
    floor.layer = 3;
    s.world.create_collider(floor);
    test::run(s.world, 60, 1.0f / 60.0f);
    EXPECT_LT(s.position().y, -2.0f);  // fell through
    floor.layer = 2;
    s.world.set_collider_desc(s.world.colliders().front(), floor);
    EmitterDesc again = d;
    Scene t(again, {{vec3{0.0f, 1.0f, 0.0f}, vec3{0.0f}}});
    t.world.create_collider(floor);
    test::run(t.world, 60, 1.0f / 60.0f);
    EXPECT_NEAR(t.position().y, kR, 2e-3f);  // landed
}

TEST(WorldColliders, HandlesAreGenerational) {
    World world;
    const ColliderId a = world.create_collider(plane(0.5f));
    ASSERT_TRUE(world.is_valid(a));
    world.destroy_collider(a);
    EXPECT_FALSE(world.is_valid(a));
    const ColliderId b = world.create_collider(plane(0.5f));
    EXPECT_EQ(b.index, a.index);
    EXPECT_FALSE(world.is_valid(a));
    EXPECT_TRUE(world.is_valid(b));
    EXPECT_EQ(world.colliders(), std::vector<ColliderId>{b});
}

TEST(WorldColliders, InvalidDescsAreRefusedWithTheirRules) {
    ColliderDesc c;
    c.shape = ColliderShape::capsule;
    c.radius = -1.0f;
    c.static_friction = 0.2f;
    c.dynamic_friction = 0.4f;
    c.layer = 40;
    std::vector<std::string> out;
    for (const Problem& p : validate(c, "colliders[0]")) out.push_back(p.message());
    EXPECT_EQ(out, (std::vector<std::string>{"colliders[0].radius: must be > 0, got -1",
                                             "colliders[0].dynamic_friction: must be <= static_friction, got 0.4 "
                                             "with static_friction 0.2",
                                             "colliders[0].layer: must be in [0, 31], got 40"}));
    World world;
    std::vector<Problem> problems;
    EXPECT_TRUE(world.create_collider(c, {}, &problems).is_null());
    EXPECT_EQ(problems.size(), 3u);
    EXPECT_TRUE(world.colliders().empty());
}

// The same scene with colliders gives the same bits on 1 and 3 threads.
TEST(WorldColliders, ThreadsChangeNoBit) {
    auto run = [](std::uint32_t threads) {
        EmitterDesc d = balls(true, 0.5f);
        d.spawning.mode = SpawnMode::flow;
        d.spawning.rate = 20000.0f;
        d.spawning.max_particles = 40000;
        d.instantiation.shape.type = ShapeType::box;
        d.instantiation.shape.box_size = vec3{2.0f, 0.5f, 2.0f};
        d.instantiation.shape.position = vec3{0.0f, 2.0f, 0.0f};
        d.physics.collider.radius = FloatValue::fixed(0.02f);
        WorldDesc w;
        w.threads = threads;
        World world(w);
        const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
        world.play(id);
        world.create_collider(plane(0.5f));
        ColliderDesc ball;
        ball.shape = ColliderShape::sphere;
        world.create_collider(ball, {vec3{0.0f, 0.6f, 0.0f}, quat{1.0f, 0.0f, 0.0f, 0.0f}});
        test::run(world, 40, 1.0f / 60.0f);
        EXPECT_GT(world.stats(id).collider_hits, 0u);
        return world.state_hash();
    };
    EXPECT_EQ(run(1), run(3));
}

}  // namespace
}  // namespace mote

namespace mote::detail {
namespace {

// The broad phase never loses a collider: for boxes anywhere (inside the
// grid, across cells, outside it, long paths), every collider whose swept
// box meets the query is among the candidates, in ascending order, and the
// filter before the lookups (near_paths) lets the query through, with the
// same flags on SSE2 and AVX2 (eight at a time and in the tail).
TEST(ColliderGrid, CandidatesHoldEveryColliderWhoseBoxMeetsTheQuery) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> at(-20.0f, 20.0f), size(0.05f, 1.5f), small(0.0f, 0.3f), far(-40.0f, 40.0f);
    constexpr std::uint32_t kQueries = 20003;
    for (const int count : {1, 10, 100, 1000}) {
        std::vector<PlacedCollider> colliders(static_cast<std::size_t>(count));
        for (PlacedCollider& c : colliders) {
            const vec3 centre{at(rng), at(rng) * 0.1f, at(rng)}, half{size(rng), size(rng), size(rng)};
            c.bounds = {centre - half, centre + half};
        }
        if (count == 10) colliders[3].bounds = {vec3{-INFINITY}, vec3{INFINITY}};  // a plane
        ColliderGrid grid;
        grid.build(colliders);
        std::vector<std::uint32_t> scratch;
        // A path from lo to hi of radius 0 has the query's box.
        std::vector<float> lx(kQueries), ly(kQueries), lz(kQueries), hx(kQueries), hy(kQueries), hz(kQueries);
        std::vector<bool> meets_one(kQueries, false);
        for (std::uint32_t q = 0; q < kQueries; ++q) {
            const vec3 lo{far(rng), far(rng) * 0.1f, far(rng)};
            const vec3 hi = lo + (q % 10 == 0 ? vec3{size(rng) * 10.0f} : vec3{small(rng), small(rng), small(rng)});
            lx[q] = lo.x, ly[q] = lo.y, lz[q] = lo.z, hx[q] = hi.x, hy[q] = hi.y, hz[q] = hi.z;
            const std::span<const std::uint32_t> found = grid.candidates(lo, hi, scratch);
            ASSERT_TRUE(std::is_sorted(found.begin(), found.end()));
            for (std::uint32_t k = 0; k < colliders.size(); ++k) {
                const Aabb& b = colliders[k].bounds;
                const bool meets = lo.x <= b.max.x && hi.x >= b.min.x && lo.y <= b.max.y && hi.y >= b.min.y &&
                                   lo.z <= b.max.z && hi.z >= b.min.z;
                if (!meets) continue;
                meets_one[q] = true;
                ASSERT_TRUE(std::binary_search(found.begin(), found.end(), k)) << count << " colliders, query " << q;
            }
        }
        const PathColumns paths{
            lx.data(), ly.data(), lz.data(), hx.data(), hy.data(), hz.data(), ColumnRef{nullptr, 0.0f}, nullptr};
        std::vector<std::uint32_t> best(kQueries), sse2(kQueries);
        grid.near_paths(paths, 0, kQueries, best.data());
        force_simd(Simd::sse2);
        grid.near_paths(paths, 0, kQueries, sse2.data());
        force_simd(std::nullopt);
        std::uint32_t passed = 0;
        for (std::uint32_t q = 0; q < kQueries; ++q) {
            if (meets_one[q]) {
                ASSERT_EQ(best[q], 1u) << count << " colliders, query " << q;
            }
            ASSERT_EQ(best[q], sse2[q]) << count << " colliders, query " << q;
            passed += best[q];
        }
        if (count == 10) {
            EXPECT_EQ(passed, kQueries);  // a plane: everything is near
        }
    }
}

}  // namespace
}  // namespace mote::detail
