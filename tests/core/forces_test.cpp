// Version 7's forces against their physics: drag's terminal velocities, a
// vortex's and an attractor's orbits, curl noise without divergence, the
// volumes' gates and falloffs, gravity's direction, velocity over lifetime,
// limit velocity's dt-independence, world fields' layers, and the same bits
// on any thread count.

#include "forces.hpp"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "curl_noise.hpp"
#include "test_support.hpp"

namespace mote {
namespace {

constexpr quat kNoTurn{1.0f, 0.0f, 0.0f, 0.0f};

// One particle at `at` moving at `v`, nothing else acting but what the test adds.
EmitterDesc one_particle(vec3 at, vec3 v) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.count = 1;
    d.instantiation.shape.position = at;
    d.instantiation.velocity.mode = InitialVelocity::Mode::fixed;
    d.instantiation.velocity.fixed = v;
    return d;
}

struct Sim {
    World world{test::engine_par_world()};
    EmitterId id;
    explicit Sim(const EmitterDesc& d) {
        id = world.create_emitter(std::make_shared<EmitterDesc>(d));
        world.play(id);
    }
    void steps(int n, float dt) { test::run(world, n, dt); }
    vec3 position() const { return world.particles(id).position(0); }
    vec3 velocity() const { return world.particles(id).velocity(0); }
};

EmitterDesc falling() {
    EmitterDesc d = one_particle(vec3{0.0f}, vec3{0.0f});
    d.physics.forces.mode = ForceMode::gravity;
    return d;
}

TEST(Forces, LinearDragReachesGOverK) {
    EmitterDesc d = falling();
    d.physics.forces.drag.linear = 2.0f;
    Sim run(d);
    run.steps(600, 1.0f / 60.0f);
    EXPECT_NEAR(run.velocity().y, -9.81f / 2.0f, 1e-3f);
}

TEST(Forces, QuadraticDragReachesRootGOverK) {
    EmitterDesc d = falling();
    d.physics.forces.drag.quadratic = 0.5f;
    Sim run(d);
    run.steps(600, 1.0f / 60.0f);
    EXPECT_NEAR(run.velocity().y, -std::sqrt(9.81f / 0.5f), 1e-3f);
}

TEST(Forces, DragByRadiusScalesByCrossSectionOverMass) {
    EmitterDesc d = falling();
    d.physics.forces.drag.linear = 20.0f;
    d.physics.forces.drag.by_radius = true;
    d.physics.collider.type = ColliderType::sphere;
    d.physics.collider.radius = FloatValue::fixed(0.2f);
    d.physics.collider.mass = FloatValue::fixed(0.5f);
    Sim run(d);
    run.steps(1200, 1.0f / 60.0f);
    const float k = 20.0f * 3.14159265f * 0.2f * 0.2f / 0.5f;
    EXPECT_NEAR(run.velocity().y, -9.81f / k, 1e-3f);
}

TEST(Forces, GravityDirectionAndScale) {
    EmitterDesc d = falling();
    d.physics.forces.gravity_direction = {2.0f, 0.0f, 0.0f};  // normalised on use
    d.physics.forces.gravity_scale = 0.5f;
    Sim run(d);
    run.steps(60, 1.0f / 60.0f);
    EXPECT_NEAR(run.velocity().x, 0.5f * 9.81f, 1e-3f);
    EXPECT_EQ(run.velocity().y, 0.0f);
    // The default is the old a.y = -g, to the bit.
    Sim plain(falling());
    plain.steps(60, 1.0f / 60.0f);
    float vy = 0.0f;
    for (int k = 0; k < 60; ++k) vy += -9.81f * (1.0f / 60.0f);
    EXPECT_EQ(plain.velocity().y, vy);
}

ForceFieldDesc vortex(float strength) {
    ForceFieldDesc f;
    f.kind = ForceFieldKind::vortex;
    f.strength = strength;
    f.direction = {0.0f, 1.0f, 0.0f};
    f.keep_orbit = true;
    return f;
}

TEST(Forces, VortexKeepsDistanceFromAxis) {
    for (const float r : {0.5f, 1.0f, 2.0f}) {
        EmitterDesc d = one_particle({r, 0.3f, 0.0f}, vec3{0.0f});
        d.physics.forces.fields = {vortex(1.0f)};
        Sim run(d);
        float travelled = 0.0f;
        for (int k = 0; k < 240; ++k) {  // 2 s at 120 Hz: the speed grows to 2 m/s
            run.steps(1, 1.0f / 120.0f);
            const vec3 p = run.position();
            EXPECT_NEAR(std::hypot(p.x, p.z), r, 0.01f * r) << "radius " << r << " step " << k;
            travelled = std::atan2(p.z, p.x);
        }
        EXPECT_NE(travelled, 0.0f);
        EXPECT_NEAR(run.position().y, 0.3f, 1e-6f) << "a vortex pushes nothing along its axis";
    }
}

TEST(Forces, ConstantAttractorOrbitsAndComesBackRound) {
    ForceFieldDesc f;
    f.kind = ForceFieldKind::attractor;
    f.strength = 4.0f;
    const float r = 1.0f, speed = std::sqrt(4.0f * r);  // v^2 / r = a
    EmitterDesc d = one_particle({r, 0.0f, 0.0f}, {0.0f, 0.0f, speed});
    d.physics.forces.fields = {f};
    Sim run(d);
    const float period = 2.0f * 3.14159265f * r / speed;
    const int steps = static_cast<int>(std::lround(period * 480.0f));
    for (int k = 0; k < steps; ++k) {
        run.steps(1, 1.0f / 480.0f);
        EXPECT_NEAR(glm::length(run.position()), r, 0.02f) << "step " << k;
    }
    EXPECT_LT(glm::length(run.position() - vec3{r, 0.0f, 0.0f}), 0.05f) << "one period brings it back";
}

TEST(Forces, InverseSquareAttractorAndSoftening) {
    ForceFieldDesc f;
    f.kind = ForceFieldKind::attractor;
    f.strength = 3.0f;
    f.inverse_square = true;
    f.softening = 0.5f;
    const detail::PlacedField p = detail::place_field(f, vec3{0.0f}, kNoTurn, 0.0f);
    EXPECT_NEAR(detail::field_acceleration(p, {2.0f, 0.0f, 0.0f}, vec3{0.0f}).x, -3.0f / 4.0f, 1e-6f);
    // Inside the softening the pull falls linearly to 0: at 0.25 m, half of the pull at 0.5 m.
    EXPECT_NEAR(detail::field_acceleration(p, {0.25f, 0.0f, 0.0f}, vec3{0.0f}).x, -0.5f * 3.0f / 0.25f, 1e-5f);
    EXPECT_EQ(detail::field_acceleration(p, vec3{0.0f}, vec3{0.0f}), vec3{0.0f});
    f.strength = -3.0f;  // a repulsor
    const detail::PlacedField away = detail::place_field(f, vec3{0.0f}, kNoTurn, 0.0f);
    EXPECT_GT(detail::field_acceleration(away, {2.0f, 0.0f, 0.0f}, vec3{0.0f}).x, 0.0f);
}

// Central differences of the curl noise at many points: the divergence is
// rounding and truncation next to the curl's own size.
TEST(Forces, CurlNoiseHasNoDivergence) {
    for (const std::uint32_t octaves : {1u, 3u}) {
        double divergence = 0.0, magnitude = 0.0;
        const float h = 1e-2f;
        for (int k = 0; k < 1000; ++k) {
            const vec3 p{0.37f * float(k % 10) - 1.3f, 0.41f * float((k / 10) % 10) + 0.2f,
                         0.53f * float(k / 100) - 2.1f};
            const auto c = [&](vec3 q) { return detail::noise::curl(q, 7u, octaves); };
            const float div = (c(p + vec3{h, 0, 0}).x - c(p - vec3{h, 0, 0}).x + c(p + vec3{0, h, 0}).y -
                               c(p - vec3{0, h, 0}).y + c(p + vec3{0, 0, h}).z - c(p - vec3{0, 0, h}).z) /
                              (2.0f * h);
            divergence += std::abs(div);
            magnitude += glm::length(c(p));
        }
        EXPECT_GT(magnitude / 1000.0, 0.3) << "the field is not flat";
        EXPECT_LT(divergence / magnitude, 0.01) << "octaves " << octaves;
    }
    // The same point and seed give the same bits; another seed another field.
    EXPECT_EQ(detail::noise::curl({0.3f, 0.7f, -1.1f}, 1u, 2u), detail::noise::curl({0.3f, 0.7f, -1.1f}, 1u, 2u));
    EXPECT_NE(detail::noise::curl({0.3f, 0.7f, -1.1f}, 1u, 2u), detail::noise::curl({0.3f, 0.7f, -1.1f}, 2u, 2u));
}

TEST(Forces, FalloffValues) {
    using detail::falloff_weight;
    EXPECT_EQ(falloff_weight(FieldFalloff::none, 0.0f, 0.99f), 1.0f);
    EXPECT_EQ(falloff_weight(FieldFalloff::none, 0.0f, 1.01f), 0.0f);
    EXPECT_EQ(falloff_weight(FieldFalloff::linear, 0.5f, 0.25f), 1.0f);
    EXPECT_NEAR(falloff_weight(FieldFalloff::linear, 0.5f, 0.75f), 0.5f, 1e-6f);
    EXPECT_NEAR(falloff_weight(FieldFalloff::linear, 0.0f, 0.25f), 0.75f, 1e-6f);
    EXPECT_NEAR(falloff_weight(FieldFalloff::smooth, 0.5f, 0.75f), 0.5f, 1e-6f);
    EXPECT_NEAR(falloff_weight(FieldFalloff::smooth, 0.0f, 0.75f), 0.15625f, 1e-6f);  // t = 0.25: 3t^2 - 2t^3
    EXPECT_EQ(falloff_weight(FieldFalloff::smooth, 0.0f, 1.0f), 0.0f);
}

TEST(Forces, VolumesGateTheField) {
    ForceFieldDesc f;
    f.kind = ForceFieldKind::directional;
    f.strength = 2.0f;
    f.direction = {1.0f, 0.0f, 0.0f};
    const auto at = [&](vec3 p, vec3 origin = vec3{0.0f}, quat q = kNoTurn) {
        return detail::field_acceleration(detail::place_field(f, origin, q, 0.0f), p, vec3{0.0f}).x;
    };
    EXPECT_EQ(at({100.0f, 0.0f, 0.0f}), 2.0f) << "everywhere";
    f.volume = FieldVolume::sphere;
    f.radius = 1.0f;
    EXPECT_EQ(at({0.9f, 0.0f, 0.0f}), 2.0f);
    EXPECT_EQ(at({0.0f, 1.1f, 0.0f}), 0.0f);
    EXPECT_EQ(at({5.9f, 0.0f, 0.0f}, {5.0f, 0.0f, 0.0f}), 2.0f) << "placed at its transform";
    f.falloff = FieldFalloff::linear;
    EXPECT_NEAR(at({0.0f, 0.0f, 0.5f}), 1.0f, 1e-6f);
    f.falloff = FieldFalloff::none;
    f.volume = FieldVolume::box;
    f.half_extents = {1.0f, 0.25f, 3.0f};
    EXPECT_EQ(at({0.9f, 0.2f, 2.9f}), 2.0f);
    EXPECT_EQ(at({0.5f, 0.3f, 0.0f}), 0.0f);
    // Turned a quarter about z: the box's short local y lies along world x.
    const quat quarter = glm::angleAxis(1.5707963f, vec3{0.0f, 0.0f, 1.0f});
    EXPECT_EQ(at({0.5f, 0.0f, 0.0f}, vec3{0.0f}, quarter), 0.0f);
    EXPECT_NE(at({0.0f, 0.9f, 0.0f}, vec3{0.0f}, quarter), 0.0f);
    f.volume = FieldVolume::capsule;
    f.radius = 0.5f;
    f.half_height = 1.0f;
    EXPECT_EQ(at({0.4f, 1.0f, 0.0f}), 2.0f);
    EXPECT_EQ(at({0.0f, 1.45f, 0.0f}), 2.0f);
    EXPECT_EQ(at({0.0f, 1.55f, 0.0f}), 0.0f);
    EXPECT_EQ(at({0.6f, 0.0f, 0.0f}), 0.0f);
}

TEST(Forces, VelocityOverLifetimeMovesWithoutChangingVelocity) {
    EmitterDesc d = one_particle(vec3{0.0f}, {0.0f, 1.0f, 0.0f});
    VelocityOverLifetime& vol = d.physics.forces.velocity_over_lifetime;
    vol.enabled = true;
    vol.linear = {1.0f, 0.0f, 0.0f};
    vol.speed_modifier.keys = {{0.0f, 2.0f}, {1.0f, 2.0f}};
    Sim run(d);
    run.steps(60, 1.0f / 60.0f);
    EXPECT_NEAR(run.position().x, 1.0f, 1e-4f);
    EXPECT_NEAR(run.position().y, 2.0f, 1e-4f) << "speed modifier 2: twice the velocity's motion";
    EXPECT_EQ(run.velocity(), vec3(0.0f, 1.0f, 0.0f)) << "the stored velocity is the particle's own";
}

float limited_speed(float dt, float seconds, float dampen) {
    EmitterDesc d = one_particle(vec3{0.0f}, {10.0f, 0.0f, 0.0f});
    LimitVelocity& limit = d.physics.forces.limit_velocity;
    limit.enabled = true;
    limit.speed = 2.0f;
    limit.dampen = dampen;
    Sim run(d);
    run.steps(static_cast<int>(std::lround(seconds / dt)), dt);
    return glm::length(run.velocity());
}

TEST(Forces, LimitVelocityClampsAndDampsAlikeAtAnyStep) {
    EXPECT_NEAR(limited_speed(1.0f / 60.0f, 1.0f / 60.0f, 1.0f), 2.0f, 1e-5f) << "dampen 1 clamps at once";
    // dampen 0.1: 0.9 of the excess kept each 1/60 s; after 0.5 s, 0.9^30 of it.
    const float expected = 2.0f + 8.0f * std::pow(0.9f, 30.0f);
    EXPECT_NEAR(limited_speed(1.0f / 30.0f, 0.5f, 0.1f), expected, 1e-3f);
    EXPECT_NEAR(limited_speed(1.0f / 120.0f, 0.5f, 0.1f), expected, 1e-3f);
    EXPECT_EQ(limited_speed(1.0f / 60.0f, 0.5f, 0.0f), 10.0f) << "dampen 0 keeps the speed";
}

TEST(Forces, WorldFieldsFollowLayersAndMasks) {
    World world(test::engine_par_world());
    ForceFieldDesc wind;
    wind.kind = ForceFieldKind::directional;
    wind.strength = 5.0f;
    wind.direction = {1.0f, 0.0f, 0.0f};
    wind.layer = 3;
    std::vector<Problem> problems;
    const ForceFieldId field = world.create_force_field(wind, {}, &problems);
    ASSERT_FALSE(field.is_null());
    EXPECT_TRUE(problems.empty());
    EmitterDesc feels = one_particle(vec3{0.0f}, vec3{0.0f});
    feels.physics.forces.field_mask = 1u << 3;
    EmitterDesc deaf = feels;
    deaf.physics.forces.field_mask = ~(1u << 3);
    const EmitterId a = world.create_emitter(std::make_shared<EmitterDesc>(feels));
    const EmitterId b = world.create_emitter(std::make_shared<EmitterDesc>(deaf));
    world.play();
    test::run(world, 60, 1.0f / 60.0f);
    EXPECT_NEAR(world.particles(a).velocity(0).x, 5.0f, 1e-4f);
    EXPECT_EQ(world.particles(b).velocity(0).x, 0.0f);
    // Moved away behind a sphere volume: the particle is outside, nothing more acts.
    wind.volume = FieldVolume::sphere;
    EXPECT_TRUE(world.set_force_field_desc(field, wind).empty());
    world.set_force_field_transform(field, {{100.0f, 0.0f, 0.0f}, kNoTurn});
    const float before = world.particles(a).velocity(0).x;
    test::run(world, 10, 1.0f / 60.0f);
    EXPECT_EQ(world.particles(a).velocity(0).x, before);
    // Refused: a bad desc names its field.
    wind.radius = -1.0f;
    EXPECT_FALSE(world.set_force_field_desc(field, wind).empty());
    EXPECT_TRUE(world.create_force_field(wind, {}, &problems).is_null());
    EXPECT_FALSE(problems.empty());
    world.destroy_force_field(field);
    EXPECT_FALSE(world.is_valid(field));
    EXPECT_TRUE(world.force_fields().empty());
}

// Every module at once, on a flow of thousands of particles, with and
// without inter-collisions.
EmitterDesc stirred(bool inter) {
    EmitterDesc d;
    d.spawning.rate = inter ? 2000.0f : 24000.0f;
    d.spawning.max_particles = inter ? 3000 : 36000;
    d.instantiation.shape.type = ShapeType::sphere;
    d.instantiation.velocity.mode = InitialVelocity::Mode::per_axis;
    Forces& f = d.physics.forces;
    f.drag = {0.3f, 0.05f, false};
    ForceFieldDesc turbulence;
    turbulence.kind = ForceFieldKind::turbulence;
    turbulence.strength = 3.0f;
    turbulence.octaves = 2;
    turbulence.scroll = {0.0f, 1.0f, 0.0f};
    ForceFieldDesc attractor;
    attractor.kind = ForceFieldKind::attractor;
    attractor.volume = FieldVolume::sphere;
    attractor.radius = 2.0f;
    attractor.falloff = FieldFalloff::smooth;
    f.fields = {vortex(2.0f), turbulence, attractor};
    f.velocity_over_lifetime.enabled = true;
    f.velocity_over_lifetime.linear = {0.0f, 0.5f, 0.0f};
    f.limit_velocity.enabled = true;
    f.limit_velocity.dampen = 0.2f;
    f.limit_velocity.over_lifetime.keys = {{0.0f, 1.0f}, {1.0f, 0.5f}};
    if (inter) {
        d.physics.collider.type = ColliderType::sphere;
        d.physics.collider.radius = FloatValue::random(0.02f, 0.04f);
        d.physics.collider.inter_collisions = true;
        d.physics.boundary.type = BoundaryType::box;
    }
    return d;
}

std::uint64_t stirred_hash(std::uint32_t threads, bool inter) {
    WorldDesc w;
    w.threads = threads;
    World world(w);
    ForceFieldDesc wind;
    wind.kind = ForceFieldKind::directional;
    wind.direction = {1.0f, 0.0f, 0.2f};
    wind.volume = FieldVolume::box;
    wind.half_extents = {3.0f, 3.0f, 3.0f};
    world.create_force_field(wind, {{1.0f, 0.0f, 0.0f}, glm::angleAxis(0.3f, vec3{0.0f, 1.0f, 0.0f})});
    world.play(world.create_emitter(std::make_shared<EmitterDesc>(stirred(inter))));
    test::run(world, 90, 1.0f / 60.0f);
    EXPECT_TRUE(test::all_finite(world.particles(world.emitters().front())));
    return world.state_hash();
}

TEST(Forces, SameBitsOnOneAndThreeThreads) {
    for (const bool inter : {false, true}) {
        EXPECT_EQ(stirred_hash(1, inter), stirred_hash(3, inter)) << (inter ? "inter-collisions" : "free");
    }
}

TEST(Forces, InterCollisionPathFeelsTheFields) {
    EmitterDesc d = one_particle(vec3{0.0f}, vec3{0.0f});
    d.physics.collider.type = ColliderType::sphere;
    d.physics.collider.inter_collisions = true;
    ForceFieldDesc push;
    push.kind = ForceFieldKind::directional;
    push.strength = 3.0f;
    push.direction = {0.0f, 0.0f, 1.0f};
    d.physics.forces.fields = {push};
    d.physics.forces.drag.linear = 1.0f;
    Sim run(d);
    run.steps(600, 1.0f / 60.0f);
    EXPECT_NEAR(run.velocity().z, 3.0f, 1e-3f) << "terminal velocity a / k in the substeps too";
}

}  // namespace
}  // namespace mote
