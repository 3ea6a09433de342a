#include "scaling.hpp"

#include <algorithm>
#include <barrier>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <memory>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "mote/mote.hpp"

#include "lattice.hpp"
#include "result_files.hpp"

namespace mote::bench {
namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

// The memory-bandwidth floor: STREAM's triad, a[i] = b[i] + s * c[i], over
// three arrays far larger than the last-level cache. It counts 12 bytes per
// element (read b, read c, write a) as STREAM does: the read a store's cache
// line costs before it is written (write-allocate) is not counted, nor is it
// in the 48 bytes per particle-step of the free-fall rows it is compared with.
constexpr std::size_t kTriadArrayMiB = 64;
constexpr std::size_t kTriadElements = (kTriadArrayMiB << 20) / sizeof(float);
constexpr int kTriadRepetitions = 5;
constexpr float kTriadScalar = 3.0f;

// [begin, end) of part t of n elements cut into `parts` contiguous parts,
// each starting on a 64-byte line.
std::size_t part_begin(std::size_t n, std::uint32_t t, std::uint32_t parts) {
    return t == parts ? n : std::min(n, n / parts * t / 16 * 16);
}

// Runs body(begin, end) on `threads` threads (the calling thread is thread 0),
// each on its own contiguous part of [0, n), `repetitions` times. Every
// repetition starts on all threads together and is timed until the last has
// finished; returns the fastest, in ms.
template <typename Body>
double best_parallel_ms(std::uint32_t threads, int repetitions, std::size_t n, const Body& body) {
    std::barrier sync(static_cast<std::ptrdiff_t>(threads));
    std::vector<std::thread> helpers;
    for (std::uint32_t t = 1; t < threads; ++t) {
        helpers.emplace_back([&, t] {
            for (int r = 0; r < repetitions; ++r) {
                sync.arrive_and_wait();
                body(part_begin(n, t, threads), part_begin(n, t + 1, threads));
                sync.arrive_and_wait();
            }
        });
    }
    double best = std::numeric_limits<double>::infinity();
    for (int r = 0; r < repetitions; ++r) {
        sync.arrive_and_wait();
        const Clock::time_point t0 = Clock::now();
        body(part_begin(n, 0, threads), part_begin(n, 1, threads));
        sync.arrive_and_wait();
        best = std::min(best, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    for (std::thread& h : helpers) h.join();
    return best;
}

struct Triad {
    double best_ms_1 = 0.0, best_ms_n = 0.0;
    double gb_per_s_1 = 0.0, gb_per_s_n = 0.0;
    bool checked = false;  // a holds b + s * c afterwards
};

Triad measure_triad(std::uint32_t threads) {
    const std::size_t n = kTriadElements;
    // Allocated once, uninitialised; the pages are touched first by the same
    // split of threads as the N-thread triad, so none is faulted in while timed.
    const std::unique_ptr<float[]> a(new float[n]), b(new float[n]), c(new float[n]);
    float* const pa = a.get();
    float* const pb = b.get();
    float* const pc = c.get();
    best_parallel_ms(threads, 1, n, [=](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) pa[i] = 0.0f, pb[i] = 1.0f, pc[i] = 2.0f;
    });
    const float s = kTriadScalar;
    const auto triad = [=](std::size_t begin, std::size_t end) {
        float* __restrict x = pa;
        const float* __restrict y = pb;
        const float* __restrict z = pc;
#pragma omp simd
        for (std::size_t i = begin; i < end; ++i) x[i] = y[i] + s * z[i];
    };
    Triad t;
    t.best_ms_1 = best_parallel_ms(1, kTriadRepetitions, n, triad);
    t.best_ms_n = threads > 1 ? best_parallel_ms(threads, kTriadRepetitions, n, triad) : t.best_ms_1;
    t.gb_per_s_1 = 12.0 * double(n) / (t.best_ms_1 * 1e6);
    t.gb_per_s_n = 12.0 * double(n) / (t.best_ms_n * 1e6);
    const float expected = 1.0f + s * 2.0f;
    t.checked = pa[0] == expected && pa[n / 2] == expected && pa[n - 1] == expected;
    return t;
}

// The free-fall rows' floor: 48 bytes per particle-step at the triad's rate.
double floor_ms(std::uint32_t particles, double gb_per_s) { return 48.0 * double(particles) / (gb_per_s * 1e6); }

struct Workload {
    std::string name;
    std::uint32_t particles;
    bool inter;
};

// A dense box: sphere colliders of radius 0.05 stacked touching on a square
// lattice, filling the bottom half of a box boundary, under gravity.
EmitterDesc dense_box_desc(std::uint32_t n, std::uint32_t columns, float r) {
    const float width = float(columns) * 2.0f * r;
    const float layers = std::ceil(float(n) / float(columns * columns));
    return sphere_pile_desc(n, r, 0.5f, vec3{0.0f}, vec3{width, 2.0f * layers * 2.0f * r, width});
}

EmitterDesc free_fall_desc(std::uint32_t n) {
    EmitterDesc d;
    d.spawning.mode = SpawnMode::single;
    d.spawning.count = 0;
    d.spawning.max_particles = n;
    d.instantiation.lifetime.mode = Lifetime::Mode::infinite;
    d.physics.collider.type = ColliderType::point;
    d.physics.boundary.type = BoundaryType::box;
    d.physics.boundary.box_min = vec3{-10.0f};
    d.physics.boundary.box_max = vec3{10.0f};
    d.physics.boundary.restitution = 0.9f;
    return d;
}

struct Timing {
    double ms_per_step = 0.0;
    double ns_per_particle_step = 0.0;
};

Timing time_steps(const Workload& w, std::uint32_t threads, std::uint32_t iterations, std::uint32_t substeps,
                  int warmup, int steps) {
    WorldDesc wd;
    wd.threads = threads;
    wd.collision_iterations = iterations;
    wd.collision_substeps = substeps;
    World world(wd);
    if (w.inter) {
        const float r = 0.05f;
        const auto columns = static_cast<std::uint32_t>(std::ceil(std::cbrt(double(w.particles) * 4.0)));
        place(world, dense_box_desc(w.particles, columns, r),
              lattice(w.particles, columns, 2.0f * r, vec3{0.0f}, 0.002f, 7));
    } else {
        place(world, free_fall_desc(w.particles), cloud(w.particles, vec3{-10.0f}, vec3{10.0f}, 7));
    }
    const float dt = 1.0f / 60.0f;
    for (int i = 0; i < warmup; ++i) world.step(dt);
    std::vector<double> ms;
    for (int i = 0; i < steps; ++i) {
        const Clock::time_point t0 = Clock::now();
        world.step(dt);
        ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    Timing t;
    t.ms_per_step = median(ms);
    t.ns_per_particle_step = t.ms_per_step * 1e6 / double(w.particles);
    return t;
}

}  // namespace

int run_scaling(const ScalingOptions& o) {
    std::vector<Workload> workloads = {
        {"dense box, spheres, inter-collisions", 10'000, true},
        {"dense box, spheres, inter-collisions", 100'000, true},
        {"dense box, spheres, inter-collisions", 1'000'000, true},
        {"free fall, points, box boundary", 1'000'000, false},
        {"free fall, points, box boundary", 10'000'000, false},
    };
    if (o.quick)
        workloads = {{"dense box, spheres, inter-collisions", 5'000, true},
                     {"free fall, points, box boundary", 50'000, false}};
    const WorldDesc defaults;
    const std::uint32_t iterations = o.iterations > 0 ? o.iterations : defaults.collision_iterations;
    const std::uint32_t substeps = o.substeps > 0 ? o.substeps : defaults.collision_substeps;
    std::printf(
        "mote bench scaling: %u thread(s) against 1; grid solver, Gauss-Seidel, %u collision iteration(s) x %u "
        "substep(s)\n",
        o.threads, iterations, substeps);
    const bool with_triad = !o.no_triad;
    Triad triad;
    if (with_triad) {
        triad = measure_triad(o.threads);
        std::printf(
            "memory floor: STREAM triad a[i] = b[i] + s * c[i] over 3 arrays of %zu MiB of floats, best of %d, "
            "12 bytes per element\n",
            kTriadArrayMiB, kTriadRepetitions);
        std::printf("triad: %.1f GB/s on 1 thread", triad.gb_per_s_1);
        if (o.threads > 1) std::printf(", %.1f GB/s on %u threads", triad.gb_per_s_n, o.threads);
        std::printf("\n");
        if (!triad.checked) {
            std::fprintf(stderr, "mote bench scaling: the triad's result is wrong\n");
            return 1;
        }
        std::printf(
            "floor: free fall's 48 bytes per particle-step at the triad's rate on as many threads; "
            "x floor = measured / floor\n");
    }
    std::printf("%-40s %10s %12s %12s %12s %12s %9s", "workload", "particles", "ms/step x1", "ns/p-step x1",
                "ms/step xN", "ns/p-step xN", "speed-up");
    if (with_triad) std::printf(" %12s %9s %12s %9s", "floor ms x1", "x floor", "floor ms xN", "x floor");
    std::printf("\n");
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const Workload& w : workloads) {
        const int steps = w.particles >= 5'000'000 ? 10 : (w.particles >= 1'000'000 ? 15 : 40);
        const Timing one = time_steps(w, 1, iterations, substeps, 5, steps);
        const Timing many = o.threads > 1 ? time_steps(w, o.threads, iterations, substeps, 5, steps) : one;
        const double speedup = one.ms_per_step / many.ms_per_step;
        std::printf("%-40s %10u %12.3f %12.2f %12.3f %12.2f %9.2f", w.name.c_str(), w.particles, one.ms_per_step,
                    one.ns_per_particle_step, many.ms_per_step, many.ns_per_particle_step, speedup);
        const double floor_1 = with_triad ? floor_ms(w.particles, triad.gb_per_s_1) : 0.0;
        const double floor_n = with_triad ? floor_ms(w.particles, triad.gb_per_s_n) : 0.0;
        if (with_triad && !w.inter) {
            std::printf(" %12.3f %9.2f %12.3f %9.2f", floor_1, one.ms_per_step / floor_1, floor_n,
                        many.ms_per_step / floor_n);
        } else if (with_triad) {
            std::printf(" %12s %9s %12s %9s", "-", "-", "-", "-");
        }
        std::printf("\n");
        nlohmann::ordered_json row = {{"workload", w.name},
                                      {"particles", w.particles},
                                      {"inter_collisions", w.inter},
                                      {"ms_per_step_1_thread", one.ms_per_step},
                                      {"ns_per_particle_step_1_thread", one.ns_per_particle_step},
                                      {"threads", o.threads},
                                      {"ms_per_step_n_threads", many.ms_per_step},
                                      {"ns_per_particle_step_n_threads", many.ns_per_particle_step},
                                      {"speedup", speedup}};
        if (!w.inter) {
            // Position and velocity read and written once: 48 bytes per particle-step.
            row["effective_gb_per_s_n_threads"] = 48.0 * w.particles / (many.ms_per_step * 1e6);
            if (with_triad) {
                row["floor_ms_1_thread"] = floor_1;
                row["ratio_to_floor_1_thread"] = one.ms_per_step / floor_1;
                row["floor_ms_n_threads"] = floor_n;
                row["ratio_to_floor_n_threads"] = many.ms_per_step / floor_n;
            }
        }
        rows.push_back(row);
        std::fflush(stdout);
    }
    if (!o.json_path.empty()) {
        nlohmann::ordered_json root = {
            {"benchmark", "scaling"}, {"collision_iterations", iterations}, {"collision_substeps", substeps}};
        if (with_triad) {
            root["threads"] = o.threads;
            root["triad_gb_per_s_1_thread"] = triad.gb_per_s_1;
            root["triad_gb_per_s_n_threads"] = triad.gb_per_s_n;
            root["triad"] = {{"kernel", "a[i] = b[i] + s * c[i]"},
                             {"arrays", 3},
                             {"array_mib", kTriadArrayMiB},
                             {"elements", kTriadElements},
                             {"bytes_per_element", 12},
                             {"repetitions", kTriadRepetitions},
                             {"best_ms_1_thread", triad.best_ms_1},
                             {"best_ms_n_threads", triad.best_ms_n}};
            root["floor_rule"] = "free-fall rows: 48 bytes per particle-step at the triad's GB/s for that thread count";
        }
        root["results"] = rows;
        return write_result_file("mote bench scaling", o.json_path, root.dump(2) + "\n");
    }
    return 0;
}

}  // namespace mote::bench
