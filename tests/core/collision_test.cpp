// Inter-collisions with the reference solver: the thesis's Figures 18 and 19
// with the standard Newton restitution.

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "solvers/solver.hpp"
#include "test_support.hpp"

namespace mote {
namespace {

EmitterDesc colliding(float restitution, bool random_mass = false) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.max_particles = 5000;
    d.physics.collider.type = ColliderType::sphere;
    d.physics.collider.inter_collisions = true;
    d.physics.collider.radius = FloatValue::fixed(0.5f);
    d.physics.collider.restitution = FloatValue::fixed(restitution);
    if (random_mass) d.physics.collider.mass = FloatValue::random(0.5f, 4.0f);
    return d;
}

// One collision pass over the whole update, so a pair's response can be
// checked against the formulas.
WorldDesc world_with(SolverKind solver) {
    WorldDesc w = test::engine_par_world();
    w.solver = solver;
    w.collision_substeps = 1;
    return w;
}

struct Scene {
    Scene(const EmitterDesc& desc, const std::vector<test::Body>& bodies, SolverKind solver)
        : world(world_with(solver)) {
        id = world.create_emitter(std::make_shared<EmitterDesc>(desc));
        world.play(id);
        id = test::inject(world, id, bodies);
    }
    World world;
    EmitterId id;
};

// Masses by spawn id: a solver may reorder the particles.
vec3 momentum(const ParticleView& p, const std::vector<float>& mass_by_id) {
    glm::dvec3 m{0.0};
    for (std::size_t i = 0; i < p.size(); ++i) m += glm::dvec3(p.velocity(i)) * double(mass_by_id[p.id[i]]);
    return vec3(m);
}

/// The particle with spawn id `id`.
std::size_t by_id(const ParticleView& p, std::uint32_t id) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.id[i] == id) return i;
    }
    return p.size();
}

class Collision : public ::testing::TestWithParam<SolverKind> {};

TEST_P(Collision, HeadOnEqualMassesElasticSwapVelocities) {
    Scene s(colliding(1.0f), {{{-0.55f, 0, 0}, {2, 0, 0}}, {{0.55f, 0, 0}, {-2, 0, 0}}}, GetParam());
    s.world.step(0.05f);  // they overlap after moving 0.1 each
    const ParticleView p = s.world.particles(s.id);
    const std::size_t a = by_id(p, 0), b = by_id(p, 1);
    EXPECT_EQ(s.world.stats(s.id).inter_collisions, 1u);
    EXPECT_NEAR(p.vx[a], -2.0f, 1e-6f);
    EXPECT_NEAR(p.vx[b], 2.0f, 1e-6f);
    EXPECT_NEAR(p.x[b] - p.x[a], 1.0f, 1e-6f);  // pushed apart to touching
}

TEST_P(Collision, InelasticPairEndsWithTheCommonVelocity) {
    Scene s(colliding(0.0f), {{{-0.5f, 0, 0}, {3, 0, 0}}, {{0.5f, 0, 0}, {-1, 0, 0}}}, GetParam());
    s.world.step(0.05f);
    const ParticleView p = s.world.particles(s.id);
    EXPECT_NEAR(p.vx[by_id(p, 0)], 1.0f, 1e-6f);
    EXPECT_NEAR(p.vx[by_id(p, 1)], 1.0f, 1e-6f);
}

TEST_P(Collision, UnequalMassesConserveMomentumAndLoseEnergyByRestitution) {
    EmitterDesc d = colliding(0.5f, true);
    test::Body heavy{{-0.45f, 0, 0}, {1, 0.5f, 0}, 1.0f / 3.0f};
    test::Body light{{0.45f, 0.1f, 0}, {-2, 0, 0}, 1.0f};
    Scene s(d, {heavy, light}, GetParam());
    const std::vector<float> mass = {3.0f, 1.0f};
    const vec3 p0 = momentum(s.world.particles(s.id), mass);
    s.world.step(0.05f);
    const ParticleView p = s.world.particles(s.id);
    const vec3 p1 = momentum(p, mass);
    EXPECT_NEAR(p1.x, p0.x, 1e-5f);
    EXPECT_NEAR(p1.y, p0.y, 1e-5f);
    // Along the normal the relative velocity reverses, scaled by e.
    const std::size_t a = by_id(p, 0), b = by_id(p, 1);
    const vec3 n = glm::normalize(p.position(a) - p.position(b));
    const float before = glm::dot(heavy.velocity - light.velocity, n);
    const float after = glm::dot(p.velocity(a) - p.velocity(b), n);
    EXPECT_NEAR(after, -0.5f * before, 1e-3f);
}

TEST_P(Collision, MomentumIsConservedInACrowd) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> pos(-4.0f, 4.0f), vel(-3.0f, 3.0f), mass(0.5f, 4.0f);
    std::vector<test::Body> bodies;
    std::vector<float> masses;
    for (int i = 0; i < 300; ++i) {
        const float m = mass(rng);
        bodies.push_back({{pos(rng), pos(rng), pos(rng)}, {vel(rng), vel(rng), vel(rng)}, 1.0f / m, 0.5f, 0.7f});
        masses.push_back(m);
    }
    EmitterDesc d = colliding(0.7f, true);
    Scene s(d, bodies, GetParam());
    const vec3 p0 = momentum(s.world.particles(s.id), masses);
    std::uint32_t collisions = 0;
    for (int step = 0; step < 50; ++step) {
        s.world.step(0.01f);
        collisions += s.world.stats(s.id).inter_collisions;
        const vec3 p = momentum(s.world.particles(s.id), masses);
        ASSERT_NEAR(p.x, p0.x, 2e-3f);
        ASSERT_NEAR(p.y, p0.y, 2e-3f);
        ASSERT_NEAR(p.z, p0.z, 2e-3f);
    }
    EXPECT_GT(collisions, 100u);
}

TEST_P(Collision, ResolutionLeavesNoDeepOverlapInAGas) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> pos(-5.0f, 5.0f), vel(-2.0f, 2.0f);
    std::vector<test::Body> bodies;
    for (int i = 0; i < 400; ++i) bodies.push_back({{pos(rng), pos(rng), pos(rng)}, {vel(rng), vel(rng), vel(rng)}});
    EmitterDesc d = colliding(0.8f);
    d.physics.collider.radius = FloatValue::fixed(0.3f);
    Scene s(d, bodies, GetParam());
    for (int step = 0; step < 100; ++step) s.world.step(0.01f);
    const ParticleView p = s.world.particles(s.id);
    float worst = 0.0f;
    for (std::size_t i = 0; i < p.size(); ++i) {
        for (std::size_t j = i + 1; j < p.size(); ++j) {
            worst = std::max(worst, 0.6f - glm::distance(p.position(i), p.position(j)));
        }
    }
    EXPECT_LT(worst, 0.05f * 0.3f);  // under 5% of a radius
}

TEST_P(Collision, DeadParticlesDoNotCollide) {
    EmitterDesc d = colliding(1.0f);
    d.instantiation.lifetime = {Lifetime::Mode::random, 1.0f, 0.1f, 10.0f};
    Scene s(d, {{{-0.45f, 0, 0}, {1, 0, 0}}, {{0.45f, 0, 0}, {-1, 0, 0}}}, GetParam());
    {  // the first particle's lifetime ends during the next update
        WorldState state = s.world.capture_state();
        state.emitters[0].particles.lifetime.values = {0.005f, 10.0f};
        std::vector<EmitterId> ids;
        s.world.restore_state(state, &ids);
        s.id = ids[0];
    }
    s.world.step(0.01f);
    const ParticleView p = s.world.particles(s.id);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_FLOAT_EQ(p.vx[0], -1.0f);  // untouched by its dead neighbour
    EXPECT_EQ(s.world.stats(s.id).inter_collisions, 0u);
}

TEST_P(Collision, PointsTouchOnlyWithinTheContactDistance) {
    EmitterDesc d = colliding(1.0f);
    d.physics.collider.type = ColliderType::point;
    d.physics.collider.point_contact_distance = 0.01f;
    Scene near_pair(d, {{{0, 0, 0}, {0.1f, 0, 0}}, {{0.008f, 0, 0}, {-0.1f, 0, 0}}}, GetParam());
    near_pair.world.step(0.001f);
    EXPECT_EQ(near_pair.world.stats(near_pair.id).inter_collisions, 1u);
    Scene far_pair(d, {{{0, 0, 0}, {0.1f, 0, 0}}, {{0.05f, 0, 0}, {-0.1f, 0, 0}}}, GetParam());
    far_pair.world.step(0.001f);
    EXPECT_EQ(far_pair.world.stats(far_pair.id).inter_collisions, 0u);
}

TEST_P(Collision, CoincidentParticlesPartAtTheDepenetrationSpeedWithoutBeingFiredOff) {
    // An overlap older than the substep is not motion: it is pushed apart at
    // up to max_depenetration_speed per pass (10 m/s, 2 passes of 0.01 s: 0.2 m
    // per step), along +y for coincident particles, and leaves no velocity.
    Scene s(colliding(0.5f), {{{1, 1, 1}, {0, 0, 0}}, {{1, 1, 1}, {0, 0, 0}}}, GetParam());
    s.world.step(0.01f);
    EXPECT_NEAR(glm::distance(s.world.particles(s.id).position(0), s.world.particles(s.id).position(1)), 0.2f, 1e-5f);
    for (int i = 0; i < 4; ++i) s.world.step(0.01f);
    const ParticleView p = s.world.particles(s.id);
    ASSERT_TRUE(test::all_finite(p));
    EXPECT_NEAR(glm::distance(p.position(0), p.position(1)), 1.0f, 1e-5f);
    EXPECT_NEAR(p.position(by_id(p, 0)).y - p.position(by_id(p, 1)).y, 1.0f, 1e-5f);
    // Not fired off: what is left is the rounding of positions near 1 m over a 0.01 s step.
    for (std::size_t i = 0; i < p.size(); ++i) EXPECT_LT(glm::length(p.velocity(i)), 1e-4f);
}

INSTANTIATE_TEST_SUITE_P(Solvers, Collision, ::testing::Values(SolverKind::reference, SolverKind::grid),
                         [](const ::testing::TestParamInfo<SolverKind>& solver) {
                             return std::string(to_string(solver.param));
                         });

// The long-run invariant: 1,000 spheres in a box for 10,000 steps stay
// inside, never produce NaN, and their kinetic energy never exceeds its start
// plus the work gravity has done (total energy never grows).
TEST_P(Collision, ThousandSpheresInABoxKeepEveryInvariant) {
    EmitterDesc d = colliding(0.5f);
    d.physics.collider.radius = FloatValue::fixed(0.1f);
    d.physics.forces.mode = ForceMode::gravity;
    d.physics.boundary.type = BoundaryType::box;
    d.physics.boundary.box_min = vec3{-1.5f, 0.0f, -1.5f};
    d.physics.boundary.box_max = vec3{1.5f, 6.0f, 1.5f};
    d.physics.boundary.restitution = 0.5f;
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> x(-1.3f, 1.3f), y(0.2f, 5.8f), v(-1.0f, 1.0f);
    // Start apart: an overlap at the start is energy stored that resolving it releases.
    std::vector<test::Body> bodies;
    while (bodies.size() < 1000) {
        const vec3 p{x(rng), y(rng), x(rng)};
        const bool free = std::none_of(bodies.begin(), bodies.end(),
                                       [&](const test::Body& b) { return glm::distance(b.position, p) < 0.2f; });
        if (free) bodies.push_back({p, {v(rng), v(rng), v(rng)}});
    }

    WorldDesc w;
    w.update_mode = UpdateMode::fixed_time_step;
    w.fixed_dt = 1.0f / 120.0f;
    w.solver = GetParam();
    w.collision_substeps = GetParam() == SolverKind::reference ? 1 : 2;  // the O(n^2) oracle stays quick
    World world(w);
    EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    id = test::inject(world, id, bodies);

    const float g = 9.81f;
    const test::Energy start = test::energy(world.particles(id), 1.0f, g);
    double worst_excess = -1e30;
    for (int step = 0; step < 10000; ++step) {
        world.step(1.0f / 120.0f);
        if (step % 50 != 49) continue;
        const ParticleView p = world.particles(id);
        ASSERT_EQ(p.size(), 1000u);
        ASSERT_TRUE(test::all_finite(p)) << "step " << step;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const vec3 q = p.position(i);
            ASSERT_TRUE(glm::all(glm::greaterThanEqual(q, d.physics.boundary.box_min + 0.1f - 1e-4f))) << step;
            ASSERT_TRUE(glm::all(glm::lessThanEqual(q, d.physics.boundary.box_max - 0.1f + 1e-4f))) << step;
        }
        const test::Energy now = test::energy(p, 1.0f, g);
        // Kinetic energy <= start kinetic + work by gravity (= potential released).
        worst_excess = std::max(worst_excess, now.kinetic - (start.kinetic + start.potential - now.potential));
    }
    EXPECT_LE(worst_excess, 0.0) << "energy grew by " << worst_excess << " J";
    const test::Energy end = test::energy(world.particles(id), 1.0f, g);
    // Settled: what is still moving is under 1% of the energy gravity released.
    EXPECT_LT(end.kinetic, 0.01 * (start.total() - end.potential));
}

}  // namespace
}  // namespace mote
