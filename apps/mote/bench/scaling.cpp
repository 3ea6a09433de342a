#include "scaling.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include "lattice.hpp"
#include "mote/mote.hpp"

namespace mote::bench {
namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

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
        place(world, dense_box_desc(w.particles, columns, r), lattice(w.particles, columns, 2.0f * r, vec3{0.0f}, 0.002f, 7));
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
    if (o.quick) workloads = {{"dense box, spheres, inter-collisions", 5'000, true}, {"free fall, points, box boundary", 50'000, false}};
    const WorldDesc defaults;
    const std::uint32_t iterations = o.iterations > 0 ? o.iterations : defaults.collision_iterations;
    const std::uint32_t substeps = o.substeps > 0 ? o.substeps : defaults.collision_substeps;
    std::printf("mote bench scaling: %u thread(s) against 1; grid solver, Gauss-Seidel, %u collision iteration(s) x %u "
                "substep(s)\n",
                o.threads, iterations, substeps);
    std::printf("%-40s %10s %12s %12s %12s %12s %9s\n", "workload", "particles", "ms/step x1", "ns/p-step x1",
                "ms/step xN", "ns/p-step xN", "speed-up");
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const Workload& w : workloads) {
        const int steps = w.particles >= 5'000'000 ? 10 : (w.particles >= 1'000'000 ? 15 : 40);
        const Timing one = time_steps(w, 1, iterations, substeps, 5, steps);
        const Timing many = o.threads > 1 ? time_steps(w, o.threads, iterations, substeps, 5, steps) : one;
        const double speedup = one.ms_per_step / many.ms_per_step;
        std::printf("%-40s %10u %12.3f %12.2f %12.3f %12.2f %9.2f\n", w.name.c_str(), w.particles, one.ms_per_step,
                    one.ns_per_particle_step, many.ms_per_step, many.ns_per_particle_step, speedup);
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
        }
        rows.push_back(row);
        std::fflush(stdout);
    }
    if (!o.json_path.empty()) {
        nlohmann::ordered_json root = {{"benchmark", "scaling"},
                                       {"collision_iterations", iterations},
                                       {"collision_substeps", substeps},
                                       {"results", rows}};
        std::ofstream(o.json_path) << root.dump(2) << "\n";
    }
    return 0;
}

}  // namespace mote::bench
