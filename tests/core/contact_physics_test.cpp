// The contact solver against mechanics, with particles set exactly: energy is
// never made from overlaps, momentum is kept by both schemes, resting
// particles report the motion they have, and the broad phase sizes its cells
// from the radii the particles carry. Each of these failed before the
// position-based solver (issue 11).

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mote {
namespace {

EmitterDesc spheres(float radius, float restitution) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.max_particles = 10000;
    d.physics.collider.type = ColliderType::sphere;
    d.physics.collider.inter_collisions = true;
    d.physics.collider.radius = FloatValue::fixed(radius);
    d.physics.collider.restitution = FloatValue::fixed(restitution);
    return d;
}

WorldDesc default_quality(SolverKind solver = SolverKind::grid) {
    WorldDesc w;
    w.solver = solver;
    w.restitution_threshold = 0.0f;  // e = 1 everywhere: every bounce elastic
    return w;
}

double kinetic(const ParticleView& p) {
    double e = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) e += 0.5 * double(glm::dot(p.velocity(i), p.velocity(i)));
    return e;
}

glm::dvec3 momentum(const ParticleView& p, const std::vector<float>& mass_by_id) {
    glm::dvec3 m{0.0};
    for (std::size_t i = 0; i < p.size(); ++i) m += glm::dvec3(p.velocity(i)) * double(mass_by_id[p.id[i]]);
    return m;
}

std::size_t by_id(const ParticleView& p, std::uint32_t id) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.id[i] == id) return i;
    }
    return p.size();
}

struct Scene {
    Scene(const EmitterDesc& desc, const std::vector<test::Body>& bodies, const WorldDesc& w) : world(w) {
        id = world.create_emitter(std::make_shared<EmitterDesc>(desc));
        world.play(id);
        id = test::inject(world, id, bodies);
    }
    ParticleView particles() const { return world.particles(id); }
    World world;
    EmitterId id;
};

// 200 elastic balls in a 1 m box, no gravity, started apart.
std::vector<test::Body> gas(float speed, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> pos(0.06f, 0.94f), dir(-1.0f, 1.0f);
    std::vector<test::Body> bodies;
    while (bodies.size() < 200) {
        const vec3 p{pos(rng), pos(rng), pos(rng)};
        const bool apart = std::none_of(bodies.begin(), bodies.end(),
                                        [&](const test::Body& b) { return glm::distance(b.position, p) < 0.1f; });
        vec3 v{dir(rng), dir(rng), dir(rng)};
        if (!apart || glm::length(v) < 0.1f) continue;
        bodies.push_back({p, speed * glm::normalize(v)});
    }
    return bodies;
}

// The gas's kinetic energy stays within 1% over 10 s, at 1 m/s (+0.09%
// measured) and at 5 m/s, where three or more balls often meet within one
// substep (-0.74%). The old solver gained 2x from 1 m/s and 1,260x from 5 m/s.
double gas_tolerance(float) { return 0.01; }

class ElasticGas : public ::testing::TestWithParam<float> {};

TEST_P(ElasticGas, KeepsItsKineticEnergyForTenSeconds) {
    EmitterDesc d = spheres(0.04f, 1.0f);
    d.physics.collider.friction_between_particles = false;  // an ideal gas: smooth balls
    d.physics.boundary.type = BoundaryType::box;
    d.physics.boundary.restitution = 1.0f;
    d.physics.boundary.box_min = vec3{0.0f};
    d.physics.boundary.box_max = vec3{1.0f};
    Scene s(d, gas(GetParam(), 5), default_quality());
    const double start = kinetic(s.particles());
    std::uint32_t collisions = 0;
    for (int frame = 0; frame < 600; ++frame) {
        s.world.step(1.0f / 60.0f);
        collisions += s.world.stats(s.id).inter_collisions;
        const double now = kinetic(s.particles());
        ASSERT_NEAR(now / start, 1.0, gas_tolerance(GetParam())) << "frame " << frame << ", " << GetParam() << " m/s";
    }
    EXPECT_GT(collisions, 300u);  // a gas, not 200 balls that never meet
}

INSTANTIATE_TEST_SUITE_P(Speeds, ElasticGas, ::testing::Values(1.0f, 5.0f));

// With friction between the balls, the same gas only loses energy: friction
// never adds any (restitution 1, frictionless walls).
TEST(RoughGas, NeverGainsKineticEnergy) {
    EmitterDesc d = spheres(0.04f, 1.0f);
    d.physics.boundary.type = BoundaryType::box;
    d.physics.boundary.restitution = 1.0f;
    d.physics.boundary.box_min = vec3{0.0f};
    d.physics.boundary.box_max = vec3{1.0f};
    Scene s(d, gas(5.0f, 5), default_quality());
    double before = kinetic(s.particles());
    const double start = before;
    for (int frame = 0; frame < 600; ++frame) {
        s.world.step(1.0f / 60.0f);
        const double now = kinetic(s.particles());
        ASSERT_LE(now, before * 1.001) << "frame " << frame;
        before = now;
    }
    EXPECT_LT(before, 0.99 * start);  // and friction took some
}

// A particle keeps the restitution it was born with, and one born while
// inter-collisions were off may have any (a restored state may too): a pair
// counts at most 1, so the gas keeps its energy instead of doubling it at
// every contact until it overflows to NaN (found by the snapshot fuzzer).
TEST(Contacts, ARestitutionAboveOneAddsNoEnergy) {
    EmitterDesc d = spheres(0.04f, 1.0f);
    d.physics.collider.restitution = FloatValue::random(0.5f, 1.0f);  // a stored column
    d.physics.boundary.type = BoundaryType::box;
    d.physics.boundary.restitution = 1.0f;
    d.physics.boundary.box_min = vec3{0.0f};
    d.physics.boundary.box_max = vec3{1.0f};
    std::vector<test::Body> bodies = gas(5.0f, 7);
    for (test::Body& b : bodies) b.restitution = 5.0f;
    Scene s(d, bodies, default_quality());
    const double start = kinetic(s.particles());
    for (int frame = 0; frame < 300; ++frame) {
        s.world.step(1.0f / 60.0f);
        ASSERT_LE(kinetic(s.particles()) / start, 1.01) << "frame " << frame;
    }
}

TEST(Contacts, NewtonsCradleHandsTheSpeedToTheLastBall) {
    // Four balls in a row with 0.1 mm gaps, the first moving at 1 m/s.
    const float r = 0.05f, gap = 1e-4f;
    std::vector<test::Body> bodies;
    for (int i = 0; i < 4; ++i) bodies.push_back({{float(i) * (2.0f * r + gap), 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}});
    bodies[0].position.x -= 0.05f;
    bodies[0].velocity.x = 1.0f;
    for (SolverKind solver : {SolverKind::reference, SolverKind::grid}) {
        Scene s(spheres(r, 1.0f), bodies, default_quality(solver));
        for (int frame = 0; frame < 30; ++frame) s.world.step(1.0f / 60.0f);
        const ParticleView p = s.particles();
        const float expected[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        for (std::uint32_t id = 0; id < 4; ++id) {
            const vec3 v = p.velocity(by_id(p, id));
            EXPECT_NEAR(v.x, expected[id], 0.05f) << "ball " << id << ", " << to_string(solver);
            EXPECT_NEAR(glm::length(vec3{0.0f, v.y, v.z}), 0.0f, 1e-6f);
        }
    }
}

TEST(Contacts, AnOverlappingPairAlreadySeparatingLeavesNoFaster) {
    // Overlapping by 40% of a radius and separating at 5 m/s: the overlap is
    // pushed apart, but it was made by nothing in this update, so it adds no
    // speed (the old depenetration cap let it leave at up to 15 m/s).
    const std::vector<test::Body> bodies = {{{-0.03f, 0, 0}, {-2.5f, 0, 0}}, {{0.03f, 0, 0}, {2.5f, 0, 0}}};
    Scene s(spheres(0.05f, 1.0f), bodies, default_quality());
    s.world.step(1.0f / 60.0f);
    const ParticleView p = s.particles();
    const float separating = p.vx[by_id(p, 1)] - p.vx[by_id(p, 0)];
    EXPECT_LE(separating, 5.0f + 1e-4f);
    EXPECT_GE(separating, 5.0f - 1e-4f);
}

TEST(Contacts, ACrowdedSpawnIsNotFiredOff) {
    // Seven balls spawned nearly on top of each other part, slower than the
    // depenetration limit (the old solver sent them off at up to 25 m/s).
    std::vector<test::Body> bodies;
    for (int i = 0; i < 7; ++i) bodies.push_back({{0.002f * float(i), 0.001f * float(i % 3), 0.0f}, {0, 0, 0}});
    WorldDesc w = default_quality();
    Scene s(spheres(0.05f, 0.5f), bodies, w);
    float fastest = 0.0f;
    for (int frame = 0; frame < 60; ++frame) {
        s.world.step(1.0f / 60.0f);
        fastest = std::max(fastest, s.world.stats(s.id).max_speed);
    }
    // Parted mostly by moving them: what overlap a pass leaves is pushed apart
    // as motion up to a slop, so they drift apart, far slower than the limit.
    EXPECT_LT(fastest, 0.5f * w.max_depenetration_speed);
}

TEST(Contacts, JacobiKeepsTheMomentumOfACluster) {
    // A cluster where every ball touches several others, with unequal masses:
    // averaging each ball's corrections alone broke momentum (0.3 -> 5.6 m/s kg).
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> pos(-0.06f, 0.06f), vel(-1.0f, 1.0f), mass(0.5f, 3.0f);
    std::vector<test::Body> bodies;
    std::vector<float> masses;
    for (int i = 0; i < 7; ++i) {
        const float m = mass(rng);
        bodies.push_back({{pos(rng), pos(rng), pos(rng)}, {vel(rng), vel(rng), vel(rng)}, 1.0f / m});
        masses.push_back(m);
    }
    EmitterDesc d = spheres(0.05f, 0.5f);
    d.physics.collider.mass = FloatValue::random(0.5f, 3.0f);
    WorldDesc w;
    w.collision_scheme = CollisionScheme::jacobi;
    Scene s(d, bodies, w);
    const glm::dvec3 start = momentum(s.particles(), masses);
    EXPECT_GE(test::touching_pairs(s.particles(), 0.05f), 12u);  // a cluster: most balls touch several
    for (int frame = 0; frame < 30; ++frame) {
        s.world.step(1.0f / 60.0f);
        const glm::dvec3 now = momentum(s.particles(), masses);
        ASSERT_NEAR(now.x, start.x, 1e-4) << "frame " << frame;
        ASSERT_NEAR(now.y, start.y, 1e-4) << "frame " << frame;
        ASSERT_NEAR(now.z, start.z, 1e-4) << "frame " << frame;
    }
}

// Balls stacked on the floor, settled for 5 s: the velocity each reports
// is the motion it has over the next update (the old solver reported 2 m/s
// for an 80-ball column whose positions were frozen). A short column comes to
// rest; a tall one still sways a little at the default quality, and says so.
void column_reports_its_motion(int balls, double at_rest) {
    const float r = 0.05f;
    std::vector<test::Body> bodies;
    for (int i = 0; i < balls; ++i) bodies.push_back({{0.0f, r + 2.0f * r * float(i), 0.0f}, {0, 0, 0}});
    EmitterDesc d = spheres(r, 0.3f);
    d.physics.forces.mode = ForceMode::gravity;
    d.physics.boundary.type = BoundaryType::box;
    d.physics.boundary.restitution = 0.3f;
    d.physics.boundary.box_min = vec3{-0.2f, 0.0f, -0.2f};
    d.physics.boundary.box_max = vec3{0.2f, 10.0f, 0.2f};
    Scene s(d, bodies, WorldDesc{});
    for (int frame = 0; frame < 300; ++frame) s.world.step(1.0f / 60.0f);
    std::vector<vec3> before(balls);
    {
        const ParticleView p = s.particles();
        for (std::size_t i = 0; i < p.size(); ++i) before[p.id[i]] = p.position(i);
    }
    s.world.step(1.0f / 60.0f);
    const ParticleView p = s.particles();
    double reported = 0.0, moved = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        reported += glm::length(p.velocity(i));
        moved += glm::length(p.position(i) - before[p.id[i]]) * 60.0;
    }
    reported /= double(p.size());
    moved /= double(p.size());
    EXPECT_NEAR(reported, moved, 0.25 * moved + 2e-4) << balls << " balls";
    if (at_rest > 0.0) {
        EXPECT_LT(moved, at_rest) << balls << " balls";
    }
}

TEST(Contacts, AShortColumnComesToRestAndReportsNoSpeed) { column_reports_its_motion(20, 1e-3); }
TEST(Contacts, ATallColumnReportsTheMotionItHas) { column_reports_its_motion(80, 0.0); }

TEST(Contacts, CellsFollowTheRadiiTheParticlesHave) {
    // The desc's radius range is lowered below what the particles carry (a
    // restored state, a live edit): the broad phase still finds their contacts.
    EmitterDesc d = spheres(0.01f, 0.5f);
    d.physics.collider.radius = FloatValue::random(0.01f, 0.02f);
    std::vector<test::Body> bodies;
    for (int i = 0; i < 20; ++i) {
        test::Body b{{0.3f * float(i), 0.0f, 0.0f}, {0, 0, 0}};
        b.radius = 0.2f;  // neighbours 0.3 apart overlap by 0.1
        bodies.push_back(b);
    }
    Scene s(d, bodies, WorldDesc{});
    for (int frame = 0; frame < 60; ++frame) s.world.step(1.0f / 60.0f);
    const ParticleView p = s.particles();
    std::vector<float> x(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) x[p.id[i]] = p.x[i];
    for (std::size_t i = 1; i < x.size(); ++i) EXPECT_GE(x[i] - x[i - 1], 0.4f - 1e-3f) << "pair " << i;
}

// `d` inside a kill box from -1 to 1 on every axis.
EmitterDesc in_a_kill_box(EmitterDesc d) {
    d.physics.boundary.type = BoundaryType::box;
    d.physics.boundary.effect = BoundaryEffect::kill;
    d.physics.boundary.box_min = vec3{-1.0f};
    d.physics.boundary.box_max = vec3{1.0f};
    return d;
}

// A kill box with a colliding pile pushed into it (issue 12): a particle the
// pair passes push out in any pass of any substep dies in that update, with
// either solver, so no live particle is ever found outside after an update.
TEST(Contacts, AKillBoxTakesThoseAnyPassPushesOut) {
    for (const SolverKind solver : {SolverKind::grid, SolverKind::reference}) {
        const float r = 0.05f;
        const EmitterDesc d = in_a_kill_box(spheres(r, 0.3f));
        std::vector<test::Body> bodies;
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> jitter(-0.01f, 0.01f);
        for (int i = 0; i < 6; ++i) {  // a 6 x 6 x 6 block, tightly packed, against the +x wall
            for (int j = 0; j < 6; ++j) {
                for (int k = 0; k < 6; ++k) {
                    const vec3 at{0.9f - 0.095f * float(i) + jitter(rng), -0.25f + 0.095f * float(j),
                                  -0.25f + 0.095f * float(k)};
                    bodies.push_back({at, {3.0f + jitter(rng), jitter(rng), jitter(rng)}});
                }
            }
        }
        for (int i = 0; i < 40; ++i) {  // a piston of fast balls from behind
            bodies.push_back(
                {{-0.6f - 0.11f * float(i % 4), -0.2f + 0.1f * float(i / 8), -0.2f + 0.1f * float((i / 4) % 2)},
                 {12.0f, 0.0f, 0.0f}});
        }
        WorldDesc w = default_quality(solver);
        Scene s(d, bodies, w);
        std::uint64_t killed = 0;
        for (int frame = 0; frame < 40; ++frame) {
            s.world.step(1.0f / 60.0f);
            killed += s.world.stats(s.id).killed;
            const ParticleView p = s.particles();
            ASSERT_TRUE(test::all_finite(p));
            for (std::size_t i = 0; i < p.size(); ++i) {
                const vec3 q = p.position(i);
                ASSERT_TRUE(glm::all(glm::greaterThanEqual(q, vec3{-1.0f + r})) &&
                            glm::all(glm::lessThanEqual(q, vec3{1.0f - r})))
                    << to_string(solver) << ": particle " << p.id[i] << " alive outside at frame " << frame << ": "
                    << q.x << ", " << q.y << ", " << q.z;
            }
            ASSERT_EQ(p.size() + killed, bodies.size());
        }
        EXPECT_GT(killed, 100u) << to_string(solver);
    }
}

// The same with one particle pushed out by its neighbour in a later pass,
// when the first pass of the substep found nothing outside: it dies in that
// update (it used to be left flagged, unflagged by the next update and live).
TEST(Contacts, AKillBoxTakesOneALaterPassPushesOut) {
    for (const SolverKind solver : {SolverKind::grid, SolverKind::reference}) {
        for (const std::uint32_t substeps : {1u, 8u}) {
            const float r = 0.05f;
            const EmitterDesc d = in_a_kill_box(spheres(r, 0.3f));
            // A rests 1 mm inside the +x wall's room; B overlaps it by half a radius from inside.
            const std::vector<test::Body> bodies = {{{1.0f - r - 0.001f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}},
                                                    {{1.0f - 2.5f * r, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}}};
            WorldDesc w = default_quality(solver);
            w.collision_substeps = substeps;
            Scene s(d, bodies, w);
            s.world.step(1.0f / 60.0f);
            const ParticleView p = s.particles();
            ASSERT_EQ(p.size(), 1u) << to_string(solver) << ", substeps " << substeps;
            EXPECT_EQ(p.id[0], 1u);
            EXPECT_EQ(s.world.stats(s.id).killed, 1u);
            EXPECT_LE(p.x[0], 1.0f - r);
        }
    }
}

}  // namespace
}  // namespace mote
