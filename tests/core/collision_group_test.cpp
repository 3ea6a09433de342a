// Collision groups across emitters: emitters of one group collide with each
// other's particles as with their own, keep momentum across the group, stay
// deterministic whatever the thread count, and mix materials by the
// documented rules; the desc's rules keep the group to what it can serve.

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

EmitterDesc ball_desc(std::uint32_t group, float radius = 0.1f, float mass = 1.0f) {
    EmitterDesc d = test::falling_balls(true, radius, 0.0f);
    d.physics.forces.mode = ForceMode::none;
    d.physics.collider.restitution = FloatValue::fixed(1.0f);
    d.physics.collider.mass = FloatValue::fixed(mass);
    d.physics.collider.collision_group = group;
    d.space.space = SimulationSpace::global;
    return d;
}

struct Pair {
    explicit Pair(const EmitterDesc& a, const EmitterDesc& b, const WorldDesc& w = {}) : world(w) {
        world.create_emitter(std::make_shared<EmitterDesc>(a));
        world.create_emitter(std::make_shared<EmitterDesc>(b));
        world.play();
    }
    World world;
    std::vector<EmitterId> ids;
};

// Two balls of two emitters, head on at 2 m/s each.
std::vector<EmitterId> head_on(World& world) {
    return test::inject_all(
        world, {{Body{{-0.5f, 0.0f, 0.0f}, {2.0f, 0.0f, 0.0f}}}, {Body{{0.5f, 0.0f, 0.0f}, {-2.0f, 0.0f, 0.0f}}}});
}

TEST(CollisionGroups, MembersBounceOffEachOther) {
    Pair s(ball_desc(7), ball_desc(7));
    const std::vector<EmitterId> ids = head_on(s.world);
    test::run(s.world, 30, kDt);
    // Equal masses, restitution 1: they swap velocities.
    EXPECT_NEAR(s.world.particles(ids[0]).velocity(0).x, -2.0f, 1e-3f);
    EXPECT_NEAR(s.world.particles(ids[1]).velocity(0).x, 2.0f, 1e-3f);
    EXPECT_LT(s.world.particles(ids[0]).position(0).x, -0.1f);
    EXPECT_GT(s.world.particles(ids[1]).position(0).x, 0.1f);
}

TEST(CollisionGroups, OtherGroupsAndNoGroupPassThrough) {
    for (const auto& [a, b] : {std::pair{0u, 0u}, std::pair{1u, 2u}, std::pair{3u, 0u}}) {
        Pair s(ball_desc(a), ball_desc(b));
        const std::vector<EmitterId> ids = head_on(s.world);
        test::run(s.world, 30, kDt);
        EXPECT_FLOAT_EQ(s.world.particles(ids[0]).velocity(0).x, 2.0f) << a << " " << b;
        EXPECT_GT(s.world.particles(ids[0]).position(0).x, 0.4f) << a << " " << b;
    }
}

TEST(CollisionGroups, MomentumIsKeptAcrossMembersOfDifferentMasses) {
    EmitterDesc heavy = ball_desc(1, 0.1f, 3.0f);
    EmitterDesc light = ball_desc(1, 0.05f, 0.5f);
    light.physics.collider.static_friction = 0.2f;  // another material: friction combined per pair
    light.physics.collider.dynamic_friction = 0.1f;
    Pair s(heavy, light);
    // Two clouds crossing at an angle, in free space.
    std::vector<Body> a, b;
    for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 6; ++j) {
            a.push_back(Body{{-1.0f, 0.25f * float(i), 0.25f * float(j)}, {1.5f, 0.1f, 0.0f}});
            b.push_back(Body{{1.0f, 0.25f * float(i) + 0.1f, 0.25f * float(j) + 0.05f}, {-1.5f, 0.0f, 0.2f}});
        }
    }
    const std::vector<EmitterId> ids = test::inject_all(s.world, {a, b});
    const auto total = [&] {
        glm::dvec3 p{0.0};
        const float mass[2] = {3.0f, 0.5f};
        for (int k = 0; k < 2; ++k) {
            const ParticleView v = s.world.particles(ids[k]);
            for (std::size_t i = 0; i < v.size(); ++i) p += double(mass[k]) * glm::dvec3(v.velocity(i));
        }
        return p;
    };
    const glm::dvec3 before = total();
    std::uint32_t touching = 0;
    for (int f = 0; f < 90; ++f) {
        s.world.step(kDt);
        touching = std::max(touching, s.world.stats(ids[0]).inter_collisions);
    }
    EXPECT_GT(touching, 0u);
    const glm::dvec3 after = total();
    EXPECT_NEAR(after.x, before.x, 1e-3 * glm::length(before));
    EXPECT_NEAR(after.y, before.y, 1e-3 * glm::length(before));
    EXPECT_NEAR(after.z, before.z, 1e-3 * glm::length(before));
    // The heavy cloud was deflected: it did not just fly through.
    double heavy_x = 0.0;
    const ParticleView v = s.world.particles(ids[0]);
    for (std::size_t i = 0; i < v.size(); ++i) heavy_x += v.velocity(i).x;
    EXPECT_LT(heavy_x / double(v.size()), 1.45);
}

// A point collider's contact distance counts as a radius of half of it, so
// a point meets a sphere at r + d / 2.
TEST(CollisionGroups, PointsMeetSpheresAtHalfTheirContactDistance) {
    EmitterDesc point = ball_desc(2);
    point.physics.collider.type = ColliderType::point;
    point.physics.collider.point_contact_distance = 0.2f;
    Pair s(point, ball_desc(2, 0.1f));
    const std::vector<EmitterId> ids = test::inject_all(
        s.world, {{Body{{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}}}, {Body{{0.19f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}}}});
    test::run(s.world, 60, kDt);
    const float gap = s.world.particles(ids[1]).position(0).x - s.world.particles(ids[0]).position(0).x;
    EXPECT_GE(gap, 0.2f - 1e-4f);  // pushed apart to 0.1 + 0.1
}

// A member whose clock runs at another rate cannot share the substeps: it
// updates alone, and so passes through.
TEST(CollisionGroups, AnotherTimeMultiplierUpdatesAlone) {
    EmitterDesc slow = ball_desc(5);
    slow.playback.time_multiplier = 0.5f;
    Pair s(ball_desc(5), slow);
    const std::vector<EmitterId> ids = head_on(s.world);
    test::run(s.world, 60, kDt);
    EXPECT_FLOAT_EQ(s.world.particles(ids[0]).velocity(0).x, 2.0f);
}

EmitterDesc hopper(std::uint32_t group, vec3 at, std::uint64_t seed) {
    EmitterDesc d = ball_desc(group, 0.05f);
    d.physics.forces.mode = ForceMode::gravity;
    d.physics.collider.restitution = FloatValue::fixed(0.3f);
    d.spawning.mode = SpawnMode::flow;
    d.spawning.rate = 600.0f;
    d.spawning.max_particles = 800;
    d.instantiation.shape.type = ShapeType::sphere;
    d.instantiation.shape.radius = 0.15f;
    d.instantiation.shape.position = at;
    d.physics.boundary.type = BoundaryType::box;
    d.physics.boundary.box_min = vec3{-1.0f, 0.0f, -0.5f};
    d.physics.boundary.box_max = vec3{1.0f, 3.0f, 0.5f};
    d.physics.boundary.restitution = 0.2f;
    d.seed = seed;
    return d;
}

std::uint64_t mixing_hash(std::uint32_t threads, std::uint32_t group) {
    WorldDesc w;
    w.threads = threads;
    World world(w);
    world.create_emitter(std::make_shared<EmitterDesc>(hopper(group, {-0.4f, 2.0f, 0.0f}, 1)));
    world.create_emitter(std::make_shared<EmitterDesc>(hopper(group, {0.4f, 2.0f, 0.0f}, 2)));
    world.play();
    test::run(world, 120, kDt);
    for (const EmitterId id : world.emitters()) EXPECT_TRUE(test::all_finite(world.particles(id)));
    return world.state_hash();
}

TEST(CollisionGroups, SameBitsOnAnyNumberOfThreads) {
    const std::uint64_t one = mixing_hash(1, 4);
    EXPECT_EQ(one, mixing_hash(2, 4));
    EXPECT_EQ(one, mixing_hash(8, 4));
    EXPECT_NE(one, mixing_hash(1, 0));  // the group changed what happened
}

// Two hoppers over one box: in one group the grains pile on each other, so
// no two of them overlap by much; in none they sink through each other.
TEST(CollisionGroups, GrainsOfTwoHoppersPileInsteadOfOverlapping) {
    for (const std::uint32_t group : {0u, 9u}) {
        World world;
        const EmitterId a = world.create_emitter(std::make_shared<EmitterDesc>(hopper(group, {-0.1f, 2.0f, 0.0f}, 1)));
        const EmitterId b = world.create_emitter(std::make_shared<EmitterDesc>(hopper(group, {0.1f, 2.0f, 0.0f}, 2)));
        world.play();
        test::run(world, 240, kDt);
        const ParticleView pa = world.particles(a), pb = world.particles(b);
        std::size_t deep = 0;  // pairs across the emitters closer than one radius
        for (std::size_t i = 0; i < pa.size(); ++i) {
            for (std::size_t j = 0; j < pb.size(); ++j) deep += glm::distance(pa.position(i), pb.position(j)) < 0.05f;
        }
        if (group == 0) {
            EXPECT_GT(deep, 50u);
        } else {
            EXPECT_LT(deep, 5u) << "of " << pa.size() << " x " << pb.size();
        }
    }
}

TEST(CollisionGroups, DescRulesNameTheField) {
    EmitterDesc d = ball_desc(3);
    EXPECT_TRUE(validate(d).empty());
    d.space.space = SimulationSpace::local;
    std::vector<Problem> p = validate(d);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0].path, "physics.collider.collision_group");
    EXPECT_NE(p[0].rule.find("global"), std::string::npos);
    d = ball_desc(3);
    d.physics.collider.inter_collisions = false;
    p = validate(d);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_NE(p[0].rule.find("inter_collisions"), std::string::npos);
    d = ball_desc(kMaxCollisionGroup + 1);
    p = validate(d);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0].value, "65536");
}

}  // namespace
}  // namespace mote
