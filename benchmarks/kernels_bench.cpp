// Microbenchmarks of the per-update kernels on synthetic particles:
// integrate (the fused free pass without a boundary), the box boundary in the
// fused pass, the grid solver's build (sort, reorder, pair lists), and one
// position pass and one velocity pass over a dense lattice. Items per second
// are particles per second.

#include <random>

#include <benchmark/benchmark.h>

#include "mote/tasks.hpp"

#include "free_update.hpp"
#include "particle_pool.hpp"
#include "solvers/solver.hpp"

namespace mote::detail {
namespace {

ParticlePool random_pool(std::uint32_t n, float extent) {
    ParticlePool pool;
    pool.reserve(n, n);
    pool.size = n;
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(-extent, extent);
    for (std::uint32_t i = 0; i < n; ++i) {
        pool.x[i] = u(rng), pool.y[i] = u(rng), pool.z[i] = u(rng);
        pool.vx[i] = pool.vy[i] = pool.vz[i] = 0.0f;
        pool.birth_time[i] = 0.0f;
        pool.id[i] = i;
    }
    return pool;
}

// Spheres of radius r touching on a cubic lattice: every particle has six contacts.
ParticlePool lattice_pool(std::uint32_t n, float r) {
    ParticlePool pool;
    pool.reserve(n, n);
    pool.size = n;
    const auto side = static_cast<std::uint32_t>(std::ceil(std::cbrt(double(n))));
    for (std::uint32_t i = 0; i < n; ++i) {
        pool.x[i] = 1.98f * r * float(i % side);
        pool.y[i] = 1.98f * r * float((i / side) % side);
        pool.z[i] = 1.98f * r * float(i / (side * side));
        pool.vx[i] = pool.vy[i] = pool.vz[i] = 0.0f;
        pool.birth_time[i] = 0.0f;
        pool.id[i] = i;
    }
    return pool;
}

struct Lattice {
    ParticlePool pool;
    std::vector<std::uint8_t> dead;
    std::vector<float> sx, sy, sz;
    std::vector<float> tx, ty, tz;  // the pushes that are no motion: none here
    std::vector<std::uint32_t> flags;
    Aabb bounds;
};

Lattice lattice(std::uint32_t n, float r) {
    Lattice l{lattice_pool(n, r), std::vector<std::uint8_t>(n, 0), {}, {}, {}, {}, {}, {}, {}, {}};
    l.sx = l.pool.x, l.sy = l.pool.y, l.sz = l.pool.z;
    l.tx.assign(n, 0.0f), l.ty.assign(n, 0.0f), l.tz.assign(n, 0.0f);
    l.flags.assign(n, 0u);
    l.bounds = {{0.0f, 0.0f, 0.0f}, {l.pool.x[n - 1], l.pool.y[n - 1], l.pool.z[n - 1]}};
    for (std::uint32_t i = 0; i < n; ++i) {
        l.bounds.max = glm::max(l.bounds.max, vec3{l.pool.x[i], l.pool.y[i], l.pool.z[i]});
    }
    return l;
}

CollisionParticles view_of(Lattice& l, float r) {
    ParticlePool& pool = l.pool;
    CollisionParticles c;
    c.sx = l.sx.data(), c.sy = l.sy.data(), c.sz = l.sz.data();
    c.count = pool.size;
    c.x = pool.x.data(), c.y = pool.y.data(), c.z = pool.z.data();
    c.vx = pool.vx.data(), c.vy = pool.vy.data(), c.vz = pool.vz.data();
    c.tx = l.tx.data(), c.ty = l.ty.data(), c.tz = l.tz.data();
    c.flags = l.flags.data();
    c.radius = {nullptr, r};
    c.inv_mass = {nullptr, 1.0f};
    c.restitution = {nullptr, 0.5f};
    c.dead = l.dead.data();
    c.max_radius = r;
    c.dt = 1.0f / 60.0f;
    c.max_depenetration_speed = 10.0f;
    c.may_die = false;
    return c;
}

void Integrate(benchmark::State& state) {
    const auto n = static_cast<std::uint32_t>(state.range(0));
    ParticlePool pool = random_pool(n, 10.0f);
    std::vector<std::uint8_t> dead(n, 0);
    SerialTaskSystem serial;
    FreeUpdate u;
    u.acceleration = {0.0f, -9.81f, 0.0f};
    u.dt = 1.0f / 60.0f;
    for (auto _ : state) benchmark::DoNotOptimize(run_free_update(pool, u, dead, serial));
    state.SetItemsProcessed(state.iterations() * n);
    state.SetBytesProcessed(state.iterations() * n * 48);  // position and velocity, read and written
}
BENCHMARK(Integrate)->Arg(1 << 16)->Arg(1 << 20)->Arg(1 << 23);

void BoxBoundary(benchmark::State& state) {
    const auto n = static_cast<std::uint32_t>(state.range(0));
    ParticlePool pool = random_pool(n, 10.0f);
    std::vector<std::uint8_t> dead(n, 0);
    SerialTaskSystem serial;
    Boundary box;
    box.type = BoundaryType::box;
    FreeUpdate u;
    u.acceleration = {0.0f, -9.81f, 0.0f};
    u.dt = 1.0f / 60.0f;
    u.boundary = &box;
    u.measure = true;
    u.exact_box = true;
    for (auto _ : state) benchmark::DoNotOptimize(run_free_update(pool, u, dead, serial));
    state.SetItemsProcessed(state.iterations() * n);
    state.SetBytesProcessed(state.iterations() * n * 48);
}
BENCHMARK(BoxBoundary)->Arg(1 << 16)->Arg(1 << 20)->Arg(1 << 23);

void GridBuild(benchmark::State& state) {
    const auto n = static_cast<std::uint32_t>(state.range(0));
    const float r = 0.05f;
    Lattice l = lattice(n, r);
    SerialTaskSystem serial;
    PoolReorder reorder;
    auto solver = make_solver(SolverKind::grid);
    for (auto _ : state) {
        PoolColumns columns{l.pool, l.dead, {{&l.sx, &l.sy, &l.sz}}};
        solver->build(columns, reorder, view_of(l, r), {l.bounds, 0.0f, true}, serial);
    }
    state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(GridBuild)->Arg(1 << 14)->Arg(1 << 17)->Arg(1 << 20);

// One pass of the solver over the lattice (the same overlaps every time).
template <bool Positions>
void ContactPass(benchmark::State& state) {
    const auto n = static_cast<std::uint32_t>(state.range(0));
    const float r = 0.05f;
    Lattice l = lattice(n, r);
    SerialTaskSystem serial;
    PoolReorder reorder;
    auto solver = make_solver(SolverKind::grid);
    PoolColumns columns{l.pool, l.dead, {{&l.sx, &l.sy, &l.sz}}};
    solver->build(columns, reorder, view_of(l, r), {l.bounds, 0.0f, true}, serial);
    solver->begin_substep();
    CollisionParticles first = view_of(l, r);
    solver->solve_positions(first, serial);
    const Lattice start = l;
    for (auto _ : state) {
        state.PauseTiming();
        l = start;
        if (Positions) solver->begin_substep();
        state.ResumeTiming();
        CollisionParticles c = view_of(l, r);
        if (Positions) {
            benchmark::DoNotOptimize(solver->solve_positions(c, serial));
        } else {
            solver->solve_velocities(c, serial, nullptr);
        }
    }
    state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(ContactPass<true>)->Name("PositionPass")->Arg(1 << 14)->Arg(1 << 17)->Arg(1 << 20);
BENCHMARK(ContactPass<false>)->Name("VelocityPass")->Arg(1 << 14)->Arg(1 << 17)->Arg(1 << 20);

}  // namespace
}  // namespace mote::detail

BENCHMARK_MAIN();
