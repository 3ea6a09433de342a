// Heightfield and mesh colliders in the world, on both update paths: a
// particle at 100 m/s is caught by a single triangle and by a heightfield,
// a particle rests on a heightfield slope below atan(mu_s), bounces add no
// energy, and the thread count changes no bit.

#include <cmath>

#include <gtest/gtest.h>

#include "collider_shapes.hpp"
#include "test_support.hpp"

namespace mote {
namespace {

constexpr float kG = 9.81f;
constexpr float kR = 0.05f;
const quat kIdentity{1.0f, 0.0f, 0.0f, 0.0f};

EmitterDesc balls(bool inter, float friction) {
    EmitterDesc d = test::falling_balls(inter, kR, kG);
    d.physics.collider.static_friction = friction;
    d.physics.collider.dynamic_friction = friction;
    return d;
}

using Scene = test::InjectedScene;

using test::path_name;

// A field of 17 x 17 samples 0.25 m apart with bumps up to 0.3 m.
ColliderDesc bumpy_terrain(float restitution, float friction) {
    std::vector<float> heights;
    for (int j = 0; j < 17; ++j) {
        for (int i = 0; i < 17; ++i)
            heights.push_back(0.15f + 0.15f * std::sin(1.3f * float(i)) * std::cos(0.9f * float(j)));
    }
    ColliderDesc c;
    c.shape = ColliderShape::heightfield;
    c.heightfield = make_heightfield(17, 17, 0.25f, 0.25f, heights);
    c.restitution = restitution;
    c.static_friction = c.dynamic_friction = friction;
    return c;
}

// A pitched roof: two triangles per side, ridge along z at y = 0.5.
ColliderDesc roof(float restitution, float friction) {
    ColliderDesc c;
    c.shape = ColliderShape::mesh;
    c.mesh = make_triangle_mesh({{-1.0f, 0.0f, -1.0f},
                                 {-1.0f, 0.0f, 1.0f},
                                 {0.0f, 0.5f, -1.0f},
                                 {0.0f, 0.5f, 1.0f},
                                 {1.0f, 0.0f, -1.0f},
                                 {1.0f, 0.0f, 1.0f}},
                                {0, 1, 3, 0, 3, 2, 2, 3, 5, 2, 5, 4});
    c.restitution = restitution;
    c.static_friction = c.dynamic_friction = friction;
    return c;
}

class FastParticles : public ::testing::TestWithParam<bool> {};

// 100 m/s is 1.67 m per 1/60 s update: one triangle of no thickness is
// crossed in one step and caught only by the sweep.
TEST_P(FastParticles, AreStoppedByASingleTriangle) {
    EmitterDesc d = balls(GetParam(), 0.0f);
    d.physics.forces.mode = ForceMode::none;
    Scene s(d, {{vec3{-0.5f, 0.1f, 0.05f}, vec3{100.0f, 0.0f, 0.0f}}});
    ColliderDesc wall;
    wall.shape = ColliderShape::mesh;
    wall.mesh = make_triangle_mesh({{0.0f, -1.0f, -1.0f}, {0.0f, -1.0f, 1.0f}, {0.0f, 1.0f, 0.0f}}, {0, 1, 2});
    wall.restitution = 0.5f;
    s.world.create_collider(wall, {vec3{0.0f}, kIdentity});
    for (int frame = 0; frame < 30; ++frame) {
        s.world.step(1.0f / 60.0f);
        ASSERT_LE(s.position().x, -kR + 1e-3f) << "frame " << frame;
    }
    EXPECT_NEAR(s.velocity().x, -50.0f, 1.0f);  // bounced with e = 0.5
}

// Straight down and slanted into a bumpy field, turned and moved: never
// under the surface, and bounced back up.
TEST_P(FastParticles, AreStoppedByAHeightfield) {
    EmitterDesc d = balls(GetParam(), 0.0f);
    d.physics.forces.mode = ForceMode::none;
    Scene s(
        d, {{vec3{1.3f, 2.0f, 0.4f}, vec3{0.0f, -100.0f, 0.0f}}, {vec3{0.5f, 2.5f, 1.0f}, vec3{7.0f, -100.0f, -4.0f}}});
    const ColliderDesc terrain = bumpy_terrain(0.5f, 0.0f);
    const Transform at{vec3{1.0f, 0.0f, 0.5f}, glm::angleAxis(0.3f, vec3{0.0f, 1.0f, 0.0f})};
    s.world.create_collider(terrain, at);
    const auto height_above = [&](vec3 p) {
        return detail::heightfield_surface(*terrain.heightfield, glm::inverse(at.orientation) * (p - at.position))
            .distance;
    };
    for (int frame = 0; frame < 30; ++frame) {
        s.world.step(1.0f / 60.0f);
        for (std::size_t i = 0; i < 2; ++i)
            ASSERT_GE(height_above(s.position(i)), kR - 1e-3f) << i << ", frame " << frame;
    }
    for (std::size_t i = 0; i < 2; ++i) {  // bounced off a bump: away, the normal part halved (e = 0.5)
        EXPECT_GT(s.velocity(i).y, 0.0f) << i;
        EXPECT_GT(glm::length(s.velocity(i)), 49.0f) << i;
    }
}

INSTANTIATE_TEST_SUITE_P(Paths, FastParticles, ::testing::Values(false, true), path_name);

class OnATerrainSlope : public ::testing::TestWithParam<bool> {};

// A heightfield that is one plane falling towards +x at 0.9 atan(mu_s): a
// particle put on it stays put.
TEST_P(OnATerrainSlope, StaysPutBelowTheAngleOfFriction) {
    const float mu = 0.5f;
    const float slope = std::tan(0.9f * std::atan(mu));
    std::vector<float> heights;
    for (int j = 0; j < 9; ++j) {
        for (int i = 0; i < 9; ++i) heights.push_back(-slope * 0.5f * float(i - 4));
    }
    ColliderDesc c;
    c.shape = ColliderShape::heightfield;
    c.heightfield = make_heightfield(9, 9, 0.5f, 0.5f, heights);
    c.static_friction = c.dynamic_friction = mu;
    c.restitution = 0.0f;
    const vec3 normal = glm::normalize(vec3{slope, 1.0f, 0.0f});
    const vec3 start = vec3{0.3f, -slope * 0.3f, 0.2f} + normal * kR;
    Scene s(balls(GetParam(), mu), {{start, vec3{0.0f}}});
    s.world.create_collider(c);
    test::run(s.world, 120, 1.0f / 60.0f);
    EXPECT_LT(glm::length(s.position() - start), 1e-3f) << "moved in 2 s";
    EXPECT_LT(glm::length(s.velocity()), 1e-3f);
}

INSTANTIATE_TEST_SUITE_P(Paths, OnATerrainSlope, ::testing::Values(false, true), path_name);

class TerrainBounces : public ::testing::TestWithParam<bool> {};

// Dropped onto a bumpy field and a roof with restitution 1 and no friction:
// the energy never grows.
TEST_P(TerrainBounces, NeverAddEnergy) {
    EmitterDesc d = balls(GetParam(), 0.0f);
    std::vector<test::Body> bodies;
    for (int k = 0; k < 12; ++k)
        bodies.push_back({vec3{-1.8f + 0.3f * float(k), 1.5f + 0.1f * float(k), 0.1f * float(k % 4)}, vec3{0.0f}});
    WorldDesc w;
    w.restitution_threshold = 0.0f;
    Scene s(d, bodies, w);
    s.world.create_collider(bumpy_terrain(1.0f, 0.0f), {vec3{-1.0f, 0.0f, 0.0f}, kIdentity});
    s.world.create_collider(roof(1.0f, 0.0f), {vec3{1.0f, 0.2f, 0.0f}, glm::angleAxis(0.2f, vec3{0.0f, 1.0f, 0.0f})});
    const double start = test::energy(s.world.particles(s.id), 1.0f, kG).total();
    std::uint32_t hits = 0;
    for (int frame = 0; frame < 120; ++frame) {
        s.world.step(1.0f / 60.0f);
        hits += s.world.stats(s.id).collider_hits;
        const ParticleView p = s.world.particles(s.id);
        ASSERT_TRUE(test::all_finite(p));
        ASSERT_LE(test::energy(p, 1.0f, kG).total(), start * 1.001 + 1e-4) << "frame " << frame;
    }
    EXPECT_GT(hits, 10u);
}

INSTANTIATE_TEST_SUITE_P(Paths, TerrainBounces, ::testing::Values(false, true), path_name);

// Sand poured on a field and a roof gives the same bits on 1 and 3 threads.
TEST(TerrainColliders, ThreadsChangeNoBit) {
    auto run = [](std::uint32_t threads) {
        EmitterDesc d = balls(true, 0.5f);
        d.spawning.mode = SpawnMode::flow;
        d.spawning.rate = 20000.0f;
        d.spawning.max_particles = 40000;
        d.instantiation.shape.type = ShapeType::box;
        d.instantiation.shape.box_size = vec3{3.0f, 0.5f, 2.0f};
        d.instantiation.shape.position = vec3{0.0f, 2.0f, 0.0f};
        d.physics.collider.radius = FloatValue::fixed(0.02f);
        WorldDesc w;
        w.threads = threads;
        World world(w);
        const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
        world.play(id);
        world.create_collider(bumpy_terrain(0.3f, 0.5f), {vec3{-1.0f, 0.0f, 0.0f}, kIdentity});
        world.create_collider(roof(0.3f, 0.5f), {vec3{1.0f, 0.3f, 0.0f}, kIdentity});
        test::run(world, 40, 1.0f / 60.0f);
        EXPECT_GT(world.stats(id).collider_hits, 0u);
        return world.state_hash();
    };
    EXPECT_EQ(run(1), run(3));
}

}  // namespace
}  // namespace mote
