// Boundaries: bounces keep e^2 of the normal energy, particles stay inside,
// kill boundaries kill, colliderless particles pass through.

#include <cmath>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mote {
namespace {

EmitterDesc collider_desc(ColliderType type, BoundaryType boundary) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.max_particles = 5000;
    d.physics.collider.type = type;
    d.physics.collider.radius = FloatValue::fixed(0.1f);
    d.physics.boundary.type = boundary;
    d.physics.boundary.restitution = 0.6f;
    return d;
}

struct Scene {
    explicit Scene(const EmitterDesc& desc, const std::vector<test::Body>& bodies) : world(test::engine_par_world()) {
        id = world.create_emitter(std::make_shared<EmitterDesc>(desc));
        world.play(id);
        id = test::inject(world, id, bodies);
    }
    ParticleView particles() const { return world.particles(id); }
    World world;
    EmitterId id;
};

TEST(Boundary, PlaneBounceKeepsRestitutionSquaredOfTheNormalEnergy) {
    for (vec3 normal : {vec3{0, 1, 0}, glm::normalize(vec3{1, 1, 0}), glm::normalize(vec3{-0.3f, 1, 0.5f})}) {
        EmitterDesc d = collider_desc(ColliderType::sphere, BoundaryType::plane);
        d.physics.boundary.plane_normal = normal;
        d.physics.boundary.plane_distance = 0.0f;
        const vec3 tangent = glm::normalize(glm::cross(normal, vec3{0, 0, 1}));
        const vec3 v0 = -4.0f * normal + 1.5f * tangent;
        Scene s(d, {{0.5f * normal, v0}});  // 0.4 m from touching
        for (int i = 0; i < 30; ++i) s.world.step(0.01f);
        const vec3 v = s.particles().velocity(0);
        const float vn0 = glm::dot(v0, normal), vn = glm::dot(v, normal);
        EXPECT_NEAR(vn * vn / (vn0 * vn0), 0.36f, 1e-4f);  // e^2 with e = 0.6
        EXPECT_GT(vn, 0.0f);
        EXPECT_NEAR(glm::dot(v, tangent), 1.5f, 1e-4f);  // no friction: tangential speed kept
        EXPECT_GE(glm::dot(s.particles().position(0), normal), 0.1f - 1e-5f);
    }
}

TEST(Boundary, ElasticBounceNeitherGainsNorLosesHeight) {
    // A ball dropped from 2 m with e = 1 keeps bouncing to the same height:
    // the mirrored penetration keeps the energy a projection would add.
    EmitterDesc d = collider_desc(ColliderType::sphere, BoundaryType::plane);
    d.physics.boundary.restitution = 1.0f;
    d.physics.forces.mode = ForceMode::gravity;
    Scene s(d, {{{0, 2.0f, 0}, {0, 0, 0}}});
    float highest_late = 0.0f;
    for (int i = 0; i < 6000; ++i) {
        s.world.step(1.0f / 240.0f);
        if (i > 5000) highest_late = std::max(highest_late, s.particles().y[0]);
    }
    EXPECT_NEAR(highest_late, 2.0f, 0.02f);
}

TEST(Boundary, SpheresAndPointsStayInsideEveryShape) {
    for (BoundaryType shape : {BoundaryType::sphere, BoundaryType::box, BoundaryType::plane}) {
        for (ColliderType type : {ColliderType::point, ColliderType::sphere}) {
            EmitterDesc d = collider_desc(type, shape);
            d.spawning.mode = SpawnMode::flow;
            d.spawning.rate = 2000.0f;
            d.playback.loop = true;
            d.instantiation.shape.type = ShapeType::sphere;
            d.instantiation.shape.radius = 1.0f;
            d.instantiation.velocity.mode = InitialVelocity::Mode::per_axis;
            d.instantiation.velocity.per_axis = {FloatValue::random(-20, 20), FloatValue::random(-20, 20),
                                                 FloatValue::random(-20, 20)};
            d.physics.forces.mode = ForceMode::gravity;
            d.physics.boundary.sphere_radius = 3.0f;
            d.physics.boundary.box_min = vec3{-2.0f, -1.5f, -3.0f};
            d.physics.boundary.box_max = vec3{2.5f, 2.0f, 3.0f};
            d.physics.boundary.plane_distance = -1.5f;
            World world(test::engine_par_world());
            const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
            world.play(id);
            const float r = type == ColliderType::sphere ? 0.1f : 0.0f;
            const float eps = 1e-4f;
            for (int step = 0; step < 300; ++step) {
                world.step(1.0f / 60.0f);
                const ParticleView p = world.particles(id);
                ASSERT_TRUE(test::all_finite(p));
                for (std::size_t i = 0; i < p.size(); ++i) {
                    const vec3 q = p.position(i);
                    if (shape == BoundaryType::sphere) {
                        ASSERT_LE(glm::length(q), 3.0f - r + eps);
                    } else if (shape == BoundaryType::box) {
                        ASSERT_TRUE(glm::all(glm::greaterThanEqual(q, d.physics.boundary.box_min + r - eps)));
                        ASSERT_TRUE(glm::all(glm::lessThanEqual(q, d.physics.boundary.box_max - r + eps)));
                    } else {
                        ASSERT_GE(q.y, -1.5f + r - eps);
                    }
                }
            }
            EXPECT_GT(world.stats(id).alive, 4000u);
            EXPECT_GT(world.stats(id).boundary_collisions, 0u);
        }
    }
}

TEST(Boundary, KillBoundaryRemovesThoseThatLeave) {
    EmitterDesc d = collider_desc(ColliderType::point, BoundaryType::sphere);
    d.physics.boundary.effect = BoundaryEffect::kill;
    d.physics.boundary.sphere_radius = 1.0f;
    Scene s(d, {{{0, 0, 0}, {0.5f, 0, 0}}, {{0, 0, 0}, {2.0f, 0, 0}}, {{0.5f, 0, 0}, {0, 0, 0}}});
    s.world.step(0.3f);  // the fast one reaches x = 0.6
    EXPECT_EQ(s.world.stats(s.id).alive, 3u);
    s.world.step(0.3f);  // now at 1.2: outside
    EXPECT_EQ(s.world.stats(s.id).alive, 2u);
    EXPECT_EQ(s.world.stats(s.id).killed, 1u);
    EXPECT_EQ(s.world.stats(s.id).boundary_collisions, 1u);
}

TEST(Boundary, ColliderlessParticlesIgnoreIt) {
    EmitterDesc d = collider_desc(ColliderType::none, BoundaryType::plane);
    Scene s(d, {{{0, 1, 0}, {0, -10, 0}}});
    s.world.step(0.5f);
    EXPECT_FLOAT_EQ(s.particles().y[0], -4.0f);
    EXPECT_EQ(s.world.stats(s.id).boundary_collisions, 0u);
}

TEST(Boundary, ParticleMovingAwayIsOnlyPutBack) {
    // Outside but already leaving the surface: no reflection, so no energy added.
    EmitterDesc d = collider_desc(ColliderType::point, BoundaryType::plane);
    Scene s(d, {{{0, -1.0f, 0}, {0, 0.5f, 0}}});
    s.world.step(0.01f);
    EXPECT_FLOAT_EQ(s.particles().vy[0], 0.5f);
    EXPECT_FLOAT_EQ(s.particles().y[0], 0.0f);
}

}  // namespace
}  // namespace mote
