#include "colliders.hpp"

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "mote/mote.hpp"

#include "../report.hpp"
#include "result_files.hpp"

namespace mote::bench {
namespace {

using cli::hex;
using cli::median;

using Clock = std::chrono::steady_clock;

constexpr float kDt = 1.0f / 60.0f;
constexpr float kHalfWidth = 20.0f;  // the field is 40 m x 40 m

// A fixed sequence in [0, 1): the same field of colliders on every run.
float unit(std::uint64_t& state) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return float(state >> 40) / float(1ull << 24);
}

EmitterDesc rain(std::uint32_t particles, bool inter) {
    EmitterDesc d;
    d.spawning.mode = SpawnMode::single;
    d.spawning.count = particles;
    d.spawning.max_particles = particles;
    d.playback.loop = false;
    d.playback.duration = 1000.0f;
    d.instantiation.lifetime.mode = Lifetime::Mode::infinite;
    d.instantiation.shape.type = ShapeType::box;
    d.instantiation.shape.position = {0.0f, 6.0f, 0.0f};
    d.instantiation.shape.box_size = {2.0f * kHalfWidth, 8.0f, 2.0f * kHalfWidth};
    d.instantiation.velocity.mode = InitialVelocity::Mode::none;
    d.space.space = SimulationSpace::global;
    d.physics.forces.mode = ForceMode::gravity;
    d.physics.boundary.type = BoundaryType::plane;  // the floor, in every run
    d.physics.collider.type = ColliderType::sphere;
    d.physics.collider.radius = FloatValue::fixed(0.03f);
    d.physics.collider.inter_collisions = inter;
    return d;
}

void add_colliders(World& world, std::uint32_t count) {
    std::uint64_t state = 12345;
    for (std::uint32_t k = 0; k < count; ++k) {
        ColliderDesc c;
        c.shape = k % 3 == 0 ? ColliderShape::sphere : (k % 3 == 1 ? ColliderShape::box : ColliderShape::capsule);
        c.radius = 0.2f + 0.4f * unit(state);
        c.half_height = 0.2f + 0.5f * unit(state);
        c.half_extents = vec3{0.2f + 0.5f * unit(state), 0.2f + 0.5f * unit(state), 0.2f + 0.5f * unit(state)};
        const vec3 at{kHalfWidth * (2.0f * unit(state) - 1.0f), 0.5f + 2.5f * unit(state),
                      kHalfWidth * (2.0f * unit(state) - 1.0f)};
        const quat turn =
            glm::angleAxis(6.2831853f * unit(state), glm::normalize(vec3{unit(state), 1.0f, unit(state)}));
        world.create_collider(c, {at, turn});
    }
}

struct Run {
    std::uint32_t colliders = 0;
    std::uint32_t threads = 1;
    double median_ms = 0.0;
    double worst_ms = 0.0;
    std::uint64_t hits = 0;  // particles touching a collider, summed over the timed frames' last updates
    std::uint64_t state_hash = 0;
};

Run run_world(std::uint32_t particles, std::uint32_t colliders, std::uint32_t threads, std::uint32_t warmup,
              std::uint32_t frames, bool inter) {
    WorldDesc wd;
    wd.threads = threads;
    World world(wd);
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(rain(particles, inter)));
    add_colliders(world, colliders);
    world.play();
    for (std::uint32_t i = 0; i < warmup; ++i) world.step(kDt);
    Run r;
    r.colliders = colliders;
    r.threads = threads;
    std::vector<double> ms;
    for (std::uint32_t i = 0; i < frames; ++i) {
        const Clock::time_point t0 = Clock::now();
        world.step(kDt);
        ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        r.hits += world.stats(id).collider_hits;
    }
    r.median_ms = median(ms);
    r.worst_ms = ms.empty() ? 0.0 : *std::max_element(ms.begin(), ms.end());
    r.state_hash = world.state_hash();
    return r;
}

}  // namespace

int run_colliders(const CollidersOptions& o) {
    const std::uint32_t particles = o.particles.value_or(o.quick ? 20'000 : 200'000);
    const std::uint32_t warmup = o.warmup.value_or(o.quick ? 10 : 60);
    const std::uint32_t frames = o.frames.value_or(o.quick ? 5 : 60);
    const std::vector<std::uint32_t> counts =
        o.counts.empty() ? std::vector<std::uint32_t>{0, 10, 100, 1000} : o.counts;
    std::printf(
        "mote bench colliders: %u sphere particles (r 0.03 m%s) raining on a floor among N colliders over 40 x 40 m;"
        " %u warm-up frames, %u timed, World::step(1/60)\n",
        particles, o.inter ? ", inter-collisions at the default quality" : ", no inter-collisions", warmup, frames);
    std::printf("%9s %7s %10s %10s %10s %12s  %s\n", "colliders", "threads", "ms/frame", "ms/frame", "x none",
                "hits/frame", "state hash");
    std::printf("%9s %7s %10s %10s %10s\n", "", "", "median", "worst", "");
    std::vector<Run> runs;
    bool same = true;
    double none[2] = {0.0, 0.0};
    for (const std::uint32_t count : counts) {
        for (int t = 0; t < (o.threads > 1 ? 2 : 1); ++t) {
            const std::uint32_t threads = t == 0 ? 1 : o.threads;
            const Run r = run_world(particles, count, threads, warmup, frames, o.inter);
            if (count == 0) none[t] = r.median_ms;
            const double ratio = none[t] > 0.0 ? r.median_ms / none[t] : 0.0;
            std::printf("%9u %7u %10.3f %10.3f %10.2f %12.0f  %s\n", count, threads, r.median_ms, r.worst_ms, ratio,
                        double(r.hits) / std::max(1u, frames), hex(r.state_hash).c_str());
            std::fflush(stdout);
            if (t == 1 && r.state_hash != runs.back().state_hash) same = false;
            runs.push_back(r);
        }
    }
    std::printf("state hashes: %s\n",
                same ? "the same on 1 and N threads for every count" : "DIFFERENT across threads");
    if (!o.json_path.empty()) {
        nlohmann::ordered_json list = nlohmann::ordered_json::array();
        for (const Run& r : runs) {
            list.push_back({{"colliders", r.colliders},
                            {"threads", r.threads},
                            {"median_ms_per_frame", r.median_ms},
                            {"worst_ms_per_frame", r.worst_ms},
                            {"hits_per_frame", double(r.hits) / std::max(1u, frames)},
                            {"state_hash", hex(r.state_hash)}});
        }
        const nlohmann::ordered_json root = {{"benchmark", "colliders"},    {"particles", particles},
                                             {"inter_collisions", o.inter}, {"warmup_frames", warmup},
                                             {"timed_frames", frames},      {"runs", list}};
        if (write_result_file("mote bench colliders", o.json_path, root.dump(2) + "\n") != 0) return 1;
    }
    return same ? 0 : 1;
}

}  // namespace mote::bench
