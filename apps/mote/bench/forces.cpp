#include "forces.hpp"

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "mote/mote.hpp"

#include "lattice.hpp"
#include "result_files.hpp"

namespace mote::bench {
namespace {

using Clock = std::chrono::steady_clock;

struct Module {
    const char* name;
    std::function<void(EmitterDesc&)> set;
    bool world_field = false;
};

// The scaling benchmark's free-fall row: points in a 20 m box, under gravity.
EmitterDesc free_fall(std::uint32_t n) {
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

ForceFieldDesc field(ForceFieldKind kind) {
    ForceFieldDesc f;
    f.kind = kind;
    f.strength = 3.0f;
    f.volume = FieldVolume::sphere;
    f.radius = 8.0f;
    f.falloff = FieldFalloff::smooth;
    f.octaves = 2;
    f.scroll = {0.0f, 0.5f, 0.0f};
    return f;
}

std::vector<Module> modules() {
    return {
        {"gravity only (plain path)", [](EmitterDesc&) {}},
        {"drag, linear + quadratic",
         [](EmitterDesc& d) {
             d.physics.forces.drag = {0.5f, 0.1f, false};
         }},
        {"vortex field, sphere, smooth",
         [](EmitterDesc& d) { d.physics.forces.fields = {field(ForceFieldKind::vortex)}; }},
        {"attractor field, sphere, smooth",
         [](EmitterDesc& d) { d.physics.forces.fields = {field(ForceFieldKind::attractor)}; }},
        {"turbulence field, 2 octaves",
         [](EmitterDesc& d) { d.physics.forces.fields = {field(ForceFieldKind::turbulence)}; }},
        {"velocity over lifetime",
         [](EmitterDesc& d) {
             d.physics.forces.velocity_over_lifetime.enabled = true;
             d.physics.forces.velocity_over_lifetime.linear = {0.5f, 0.0f, 0.0f};
         }},
        {"limit velocity, dampen 0.2",
         [](EmitterDesc& d) {
             d.physics.forces.limit_velocity.enabled = true;
             d.physics.forces.limit_velocity.dampen = 0.2f;
         }},
        {"world field (directional, box)", [](EmitterDesc&) {}, true},
    };
}

struct Timing {
    double ms = 0.0;
    std::uint64_t hash = 0;
};

Timing time_row(const Module& m, std::uint32_t n, std::uint32_t threads, std::uint32_t steps) {
    WorldDesc wd;
    wd.threads = threads;
    World world(wd);
    if (m.world_field) {
        ForceFieldDesc wind;
        wind.kind = ForceFieldKind::directional;
        wind.direction = {1.0f, 0.0f, 0.0f};
        wind.volume = FieldVolume::box;
        wind.half_extents = vec3{6.0f};
        world.create_force_field(wind);
    }
    EmitterDesc d = free_fall(n);
    m.set(d);
    place(world, d, cloud(n, vec3{-10.0f}, vec3{10.0f}, 7));
    const float dt = 1.0f / 60.0f;
    for (int i = 0; i < 5; ++i) world.step(dt);
    std::vector<double> ms;
    for (std::uint32_t i = 0; i < steps; ++i) {
        const Clock::time_point t0 = Clock::now();
        world.step(dt);
        ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    return {ms[ms.size() / 2], world.state_hash()};
}

}  // namespace

int run_forces(const ForcesOptions& o) {
    const std::uint32_t n = o.quick ? 50'000 : o.particles;
    const std::uint32_t steps = std::max(1u, o.quick ? 5 : o.steps);
    std::printf("%u points in free fall in a box, median of %u steps of 1/60 s\n", n, steps);
    std::printf("%-34s %12s %12s %10s %12s %10s  %s\n", "module", "ms/step x1", "ns/p-step", "x plain", "ms/step xN",
                "x plain", "same bits");
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    double plain_1 = 0.0, plain_n = 0.0;
    int status = 0;
    for (const Module& m : modules()) {
        const Timing one = time_row(m, n, 1, steps);
        const Timing many = o.threads > 1 ? time_row(m, n, o.threads, steps) : one;
        if (plain_1 == 0.0) plain_1 = one.ms, plain_n = many.ms;
        const bool same = one.hash == many.hash;
        if (!same) status = 1;
        std::printf("%-34s %12.3f %12.2f %10.2f %12.3f %10.2f  %s\n", m.name, one.ms, one.ms * 1e6 / double(n),
                    one.ms / plain_1, many.ms, many.ms / plain_n, same ? "yes" : "NO");
        std::fflush(stdout);
        rows.push_back({{"module", m.name},
                        {"particles", n},
                        {"ms_per_step_1_thread", one.ms},
                        {"ms_per_step_n_threads", many.ms},
                        {"threads", o.threads},
                        {"ratio_to_plain_1_thread", one.ms / plain_1},
                        {"ratio_to_plain_n_threads", many.ms / plain_n},
                        {"same_bits", same}});
    }
    if (!o.json_path.empty()) {
        nlohmann::ordered_json root = {{"benchmark", "forces"}, {"results", rows}};
        const int written = write_result_file("mote bench forces", o.json_path, root.dump(2) + "\n");
        if (written != 0) return written;
    }
    return status;
}

}  // namespace mote::bench
