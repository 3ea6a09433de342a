// The grid solver against the reference oracle, and the same bits whatever
// the number of threads or the order the ranges run in.

#include <algorithm>
#include <new>
#include <random>

#include <gtest/gtest.h>

#include "mote/thread_pool.hpp"

#include "solvers/row_grid.hpp"
#include "solvers/solver.hpp"
#include "test_support.hpp"

namespace mote {
namespace {

struct Cloud {
    std::vector<float> x, y, z, vx, vy, vz, radius, inv_mass, restitution;
    std::vector<std::uint8_t> dead;

    detail::CollisionParticles view(float max_radius, float margin = 0.0f) {
        detail::CollisionParticles p;
        p.count = static_cast<std::uint32_t>(x.size());
        p.x = x.data(), p.y = y.data(), p.z = z.data();
        p.vx = vx.data(), p.vy = vy.data(), p.vz = vz.data();
        p.radius = {radius.data(), 0.0f};
        p.inv_mass = {inv_mass.data(), 0.0f};
        p.restitution = {restitution.data(), 0.0f};
        p.dead = dead.data();
        p.max_radius = max_radius;
        p.contact_margin = margin;
        return p;
    }
};

Cloud random_cloud(std::uint32_t n, float extent, float r_min, float r_max, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> pos(-extent, extent), rad(r_min, r_max), unit(0.0f, 1.0f);
    Cloud c;
    for (std::uint32_t i = 0; i < n; ++i) {
        c.x.push_back(pos(rng)), c.y.push_back(pos(rng)), c.z.push_back(pos(rng));
        c.vx.push_back(unit(rng) - 0.5f), c.vy.push_back(unit(rng) - 0.5f), c.vz.push_back(unit(rng) - 0.5f);
        c.radius.push_back(rad(rng));
        c.inv_mass.push_back(1.0f);
        c.restitution.push_back(0.5f);
        c.dead.push_back(unit(rng) < 0.05f ? 1 : 0);  // some dead, who must not appear
    }
    return c;
}

TEST(GridSolver, FindsExactlyTheReferencePairsWithMixedRadii) {
    SerialTaskSystem serial;
    for (unsigned seed = 1; seed <= 5; ++seed) {
        Cloud c = random_cloud(1500, 3.0f, 0.02f, 0.2f, seed);
        std::vector<detail::Contact> expected, found;
        detail::make_solver(SolverKind::reference)->find_contacts(c.view(0.2f), expected, serial);
        detail::make_solver(SolverKind::grid)->find_contacts(c.view(0.2f), found, serial);
        ASSERT_GT(expected.size(), 100u);
        EXPECT_EQ(found, expected) << "seed " << seed;
    }
}

TEST(GridSolver, FindsExactlyTheReferencePairsForPoints) {
    SerialTaskSystem serial;
    Cloud c = random_cloud(3000, 0.2f, 0.0f, 0.0f, 9);
    std::vector<detail::Contact> expected, found;
    detail::make_solver(SolverKind::reference)->find_contacts(c.view(0.0f, 0.01f), expected, serial);
    detail::make_solver(SolverKind::grid)->find_contacts(c.view(0.0f, 0.01f), found, serial);
    ASSERT_GT(expected.size(), 10u);
    EXPECT_EQ(found, expected);
}

// Both kinds of grid (row_grid.hpp), each with its small (one thread's) and
// large (per-layer) sort: a compact cloud gets a dense grid, a spread one rows.
TEST(GridSolver, FindsExactlyTheReferencePairsInDenseAndSparseGrids) {
    ThreadPool pool(2);
    SerialTaskSystem serial;
    struct Case {
        std::uint32_t n;
        float extent;
        bool dense;
    };
    for (const Case& k :
         {Case{3000, 0.6f, true}, Case{3000, 1.2f, false}, Case{20000, 1.2f, true}, Case{20000, 3.0f, false}}) {
        Cloud c = random_cloud(k.n, k.extent, 0.02f, 0.03f, 11);
        const detail::CollisionParticles p = c.view(0.03f);
        detail::RowGrid grid;
        grid.build(p, {vec3{-k.extent}, vec3{k.extent}}, 0.06f, pool);
        EXPECT_EQ(grid.dense(), k.dense) << k.n << " particles over " << k.extent;
        std::vector<detail::Contact> expected, found;
        detail::make_solver(SolverKind::reference)->find_contacts(p, expected, serial);
        detail::make_solver(SolverKind::grid)->find_contacts(p, found, pool);
        ASSERT_GT(expected.size(), 100u);
        EXPECT_EQ(found, expected) << k.n << " particles over " << k.extent;
    }
}

// Finite particles at both ends of the float range: their box's width
// overflows to inf, which made cells of inf width that never coarsened and a
// row table of 2^48 entries (std::bad_alloc; found by the snapshot_resume
// fuzz target). The grid stays small.
TEST(GridSolver, ABoxWiderThanTheLargestFloatStaysSmall) {
    Cloud c = random_cloud(40, 1.0f, 0.02f, 0.03f, 5);
    c.x[0] = -3e38f, c.x[1] = 3e38f, c.y[2] = 3e38f, c.z[3] = -3e38f;
    SerialTaskSystem serial;
    detail::RowGrid grid;
    grid.build(c.view(0.03f), {vec3{-3e38f}, vec3{3e38f}}, 0.06f, serial);
    EXPECT_LE(double(grid.layers()) * grid.rows_per_layer(), 1e8);
}

TEST(GridSolver, FarAwayParticlesAreStillFound) {
    // Beyond the grid's coordinate range particles share the outermost cells:
    // slower, never wrong.
    SerialTaskSystem serial;
    Cloud c = random_cloud(50, 1.0f, 0.5f, 0.5f, 4);
    for (std::size_t i = 0; i < c.x.size(); ++i) c.x[i] += 1e9f, c.dead[i] = 0;
    std::vector<detail::Contact> expected, found;
    detail::make_solver(SolverKind::reference)->find_contacts(c.view(0.5f), expected, serial);
    detail::make_solver(SolverKind::grid)->find_contacts(c.view(0.5f), found, serial);
    EXPECT_EQ(found, expected);
}

// Runs the ranges backwards: a result that depended on the order would show.
class BackwardsTasks final : public TaskSystem {
public:
    std::uint32_t worker_count() const override { return 3; }
    void run(std::uint32_t range_count, RangeTask task, void* context) override {
        for (std::uint32_t r = range_count; r-- > 0;) task(context, r, r % 3);
    }
};

EmitterDesc dense_pile() {
    EmitterDesc d;
    d.spawning.mode = SpawnMode::flow;
    d.spawning.rate = 12000.0f;
    d.spawning.max_particles = 6000;
    d.instantiation.lifetime.mode = Lifetime::Mode::infinite;
    d.instantiation.shape.type = ShapeType::box;
    d.instantiation.shape.box_size = {0.8f, 0.5f, 0.8f};
    d.instantiation.shape.position = {0.0f, 1.5f, 0.0f};
    d.instantiation.velocity.mode = InitialVelocity::Mode::none;
    d.physics.collider.type = ColliderType::sphere;
    d.physics.collider.inter_collisions = true;
    d.physics.collider.radius = FloatValue::random(0.01f, 0.02f);
    d.physics.collider.mass = FloatValue::random(0.5f, 2.0f);
    d.physics.boundary.type = BoundaryType::box;
    d.physics.boundary.box_min = {-0.5f, 0.0f, -0.5f};
    d.physics.boundary.box_max = {0.5f, 2.0f, 0.5f};
    return d;
}

std::uint64_t pile_hash(WorldDesc w, CollisionScheme scheme) {
    w.solver = SolverKind::grid;
    w.collision_iterations = 2;
    w.collision_scheme = scheme;
    World world(w);
    world.create_emitter(std::make_shared<EmitterDesc>(dense_pile()));
    world.play();
    for (int i = 0; i < 60; ++i) world.step(1.0f / 60.0f);
    return world.state_hash();
}

TEST(GridSolver, SameBitsWithAnyNumberOfThreads) {
    for (CollisionScheme scheme : {CollisionScheme::gauss_seidel, CollisionScheme::jacobi}) {
        WorldDesc one;
        one.threads = 1;
        const std::uint64_t expected = pile_hash(one, scheme);
        for (std::uint32_t threads : {2u, 8u}) {
            WorldDesc w;
            w.threads = threads;
            EXPECT_EQ(pile_hash(w, scheme), expected) << threads << " threads, " << to_string(scheme);
        }
        BackwardsTasks backwards;
        WorldDesc host;
        host.tasks = &backwards;
        EXPECT_EQ(pile_hash(host, scheme), expected) << "ranges run backwards, " << to_string(scheme);
    }
}

TEST(GridSolver, SchemesDiffer) {
    EXPECT_NE(pile_hash({}, CollisionScheme::gauss_seidel), pile_hash({}, CollisionScheme::jacobi));
}

TEST(GridSolver, JacobiKeepsTheInvariants) {
    WorldDesc w;
    w.solver = SolverKind::grid;
    w.collision_scheme = CollisionScheme::jacobi;
    w.collision_iterations = 4;
    World world(w);
    const EmitterDesc d = dense_pile();
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play();
    for (int i = 0; i < 120; ++i) {
        world.step(1.0f / 60.0f);
        const ParticleView p = world.particles(id);
        ASSERT_TRUE(test::all_finite(p));
        for (std::size_t k = 0; k < p.size(); ++k) {
            ASSERT_GE(p.y[k], 0.01f - 1e-4f);
            ASSERT_LE(std::abs(p.x[k]), 0.5f - 0.01f + 1e-4f);
        }
    }
    EXPECT_EQ(world.stats(id).alive, 6000u);
    EXPECT_GT(world.stats(id).inter_collisions, 3000u);
}

TEST(ThreadPool, RunsEveryRangeOnce) {
    for (std::uint32_t threads : {1u, 2u, 5u}) {
        ThreadPool pool(threads);
        EXPECT_EQ(pool.worker_count(), threads);
        for (int job = 0; job < 50; ++job) {
            std::vector<int> hits(1000, 0);
            pool.for_each_range(1000, [&](std::uint32_t r, std::uint32_t worker) {
                ASSERT_LT(worker, threads);
                ++hits[r];
            });
            ASSERT_EQ(std::count(hits.begin(), hits.end(), 1), 1000);
        }
    }
}

// An exception in a range (std::bad_alloc when memory runs out) reaches the
// caller once the job is over, instead of ending the process from a worker.
TEST(ThreadPool, PassesARangesExceptionToTheCaller) {
    for (std::uint32_t threads : {2u, 5u}) {
        ThreadPool pool(threads);
        for (std::uint32_t thrower : {0u, 17u, 500u, 999u}) {
            for (int job = 0; job < 20; ++job) {
                EXPECT_THROW(pool.for_each_range(1000,
                                                 [&](std::uint32_t r, std::uint32_t) {
                                                     if (r == thrower) throw std::bad_alloc();
                                                 }),
                             std::bad_alloc);
            }
        }
        std::vector<int> hits(100, 0);  // the pool still works
        pool.for_each_range(100, [&](std::uint32_t r, std::uint32_t) { ++hits[r]; });
        EXPECT_EQ(std::count(hits.begin(), hits.end(), 1), 100);
    }
}

}  // namespace
}  // namespace mote
