// Microbenchmarks of the per-update kernels on synthetic particles:
// integrate (the fused free pass without a boundary), the box boundary in the
// fused pass, the grid build (counting sort and reorder), and one collision
// sweep over a dense lattice. Items per second are particles per second.

#include <benchmark/benchmark.h>

#include <random>

#include "free_update.hpp"
#include "mote/tasks.hpp"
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

CollisionParticles view_of(ParticlePool& pool, std::vector<std::uint8_t>& dead, float r) {
    CollisionParticles c;
    c.count = pool.size;
    c.x = pool.x.data(), c.y = pool.y.data(), c.z = pool.z.data();
    c.vx = pool.vx.data(), c.vy = pool.vy.data(), c.vz = pool.vz.data();
    c.radius = {nullptr, r};
    c.inv_mass = {nullptr, 1.0f};
    c.restitution = {nullptr, 0.5f};
    c.dead = dead.data();
    c.max_radius = r;
    c.inverse_dt = 60.0f;
    c.max_depenetration_speed = 10.0f;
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
    ParticlePool pool = lattice_pool(n, r);
    std::vector<std::uint8_t> dead(n, 0);
    SerialTaskSystem serial;
    auto solver = make_solver(SolverKind::grid);
    for (auto _ : state) solver->prepare(pool, dead, view_of(pool, dead, r), serial);
    state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(GridBuild)->Arg(1 << 14)->Arg(1 << 17)->Arg(1 << 20);

void CollideSweep(benchmark::State& state) {
    const auto n = static_cast<std::uint32_t>(state.range(0));
    const float r = 0.05f;
    ParticlePool pool = lattice_pool(n, r);
    std::vector<std::uint8_t> dead(n, 0);
    SerialTaskSystem serial;
    auto solver = make_solver(SolverKind::grid);
    solver->prepare(pool, dead, view_of(pool, dead, r), serial);
    const ParticlePool start = pool;
    for (auto _ : state) {
        state.PauseTiming();
        pool = start;  // the same overlaps every time
        state.ResumeTiming();
        CollisionParticles c = view_of(pool, dead, r);
        benchmark::DoNotOptimize(solver->sweep(c, serial));
    }
    state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(CollideSweep)->Arg(1 << 14)->Arg(1 << 17)->Arg(1 << 20);

}  // namespace
}  // namespace mote::detail

BENCHMARK_MAIN();
