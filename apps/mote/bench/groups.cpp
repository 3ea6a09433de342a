#include "groups.hpp"

#include <algorithm>
#include <chrono>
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
constexpr float kRadius = 0.03f;
constexpr float kSpacing = 0.09f;  // between grains at the start: they fall, then pile

enum class Setup { alone, group, one };
const char* name(Setup s) { return s == Setup::alone ? "alone" : (s == Setup::group ? "group" : "one emitter"); }

// `count` grains spread over one half of the box (side -1 or +1), or all of it (side 0).
EmitterDesc grains(std::uint32_t count, float box, int side, std::uint32_t group, std::uint64_t seed) {
    EmitterDesc d;
    d.spawning.mode = SpawnMode::single;
    d.spawning.count = count;
    d.spawning.max_particles = count;
    d.playback.loop = false;
    d.playback.duration = 1000.0f;
    d.instantiation.lifetime.mode = Lifetime::Mode::infinite;
    d.instantiation.velocity.mode = InitialVelocity::Mode::none;
    d.instantiation.shape.type = ShapeType::box;
    const float width = side == 0 ? box : 0.5f * box;
    d.instantiation.shape.position = {0.25f * box * float(side), box, 0.0f};
    d.instantiation.shape.box_size = {width - 2.0f * kRadius, box - 2.0f * kRadius, box - 2.0f * kRadius};
    d.space.space = SimulationSpace::global;
    d.physics.forces.mode = ForceMode::gravity;
    d.physics.boundary.type = BoundaryType::box;
    d.physics.boundary.box_min = {-0.5f * box, 0.0f, -0.5f * box};
    d.physics.boundary.box_max = {0.5f * box, 2.0f * box, 0.5f * box};
    d.physics.boundary.restitution = 0.2f;
    d.physics.collider.type = ColliderType::sphere;
    d.physics.collider.radius = FloatValue::fixed(kRadius);
    d.physics.collider.restitution = FloatValue::fixed(0.2f);
    d.physics.collider.inter_collisions = true;
    d.physics.collider.collision_group = group;
    d.seed = seed;
    return d;
}

struct Run {
    Setup setup = Setup::alone;
    std::uint32_t per_emitter = 0;
    std::uint32_t threads = 1;
    double median_ms = 0.0;
    std::uint64_t state_hash = 0;
};

Run run(Setup setup, std::uint32_t n, std::uint32_t threads, const GroupsOptions& o) {
    const float box = std::cbrt(2.0f * float(n)) * kSpacing;
    WorldDesc wd;
    wd.threads = threads;
    World world(wd);
    if (setup == Setup::one) {
        world.create_emitter(std::make_shared<EmitterDesc>(grains(2 * n, box, 0, 0, 1)));
    } else {
        const std::uint32_t group = setup == Setup::group ? 1 : 0;
        world.create_emitter(std::make_shared<EmitterDesc>(grains(n, box, -1, group, 1)));
        world.create_emitter(std::make_shared<EmitterDesc>(grains(n, box, 1, group, 2)));
    }
    world.play();
    for (std::uint32_t i = 0; i < o.warmup; ++i) world.step(kDt);
    std::vector<double> ms;
    for (std::uint32_t i = 0; i < o.frames; ++i) {
        const Clock::time_point t0 = Clock::now();
        world.step(kDt);
        ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    return {setup, n, threads, median(ms), world.state_hash()};
}

}  // namespace

int run_groups(const GroupsOptions& o) {
    const std::vector<std::uint32_t> sizes =
        !o.sizes.empty() ? o.sizes
                         : (o.quick ? std::vector<std::uint32_t>{1000} : std::vector<std::uint32_t>{2000, 8000, 32000});
    GroupsOptions timing = o;
    if (o.quick) timing.warmup = std::min(o.warmup, 20u), timing.frames = std::min(o.frames, 5u);
    std::printf(
        "mote bench groups: two emitters of N sphere grains (r %.2f m) piling in one box, inter-collisions at the"
        " default quality; %u warm-up frames, %u timed, World::step(1/60)\n",
        kRadius, timing.warmup, timing.frames);
    std::printf("%8s %12s %7s %10s %12s %10s  %s\n", "N", "setup", "threads", "ms/frame", "ns/particle", "x alone",
                "state hash");
    std::vector<Run> runs;
    bool same = true;
    for (const std::uint32_t n : sizes) {
        double alone = 0.0;
        for (const Setup setup : {Setup::alone, Setup::group, Setup::one}) {
            const Run r = run(setup, n, 1, timing);
            if (setup == Setup::alone) alone = r.median_ms;
            std::printf("%8u %12s %7u %10.3f %12.1f %10.2f  %s\n", n, name(setup), 1u, r.median_ms,
                        1e6 * r.median_ms / (2.0 * n), alone > 0.0 ? r.median_ms / alone : 0.0,
                        hex(r.state_hash).c_str());
            std::fflush(stdout);
            runs.push_back(r);
            if (setup != Setup::group || o.threads <= 1) continue;
            const Run t = run(setup, n, o.threads, timing);
            std::printf("%8u %12s %7u %10.3f %12.1f %10s  %s\n", n, name(setup), o.threads, t.median_ms,
                        1e6 * t.median_ms / (2.0 * n), "", hex(t.state_hash).c_str());
            same = same && t.state_hash == r.state_hash;
            runs.push_back(t);
        }
    }
    std::printf("state hashes: %s\n",
                same ? "the same on 1 and N threads for every group" : "DIFFERENT across threads");
    if (!o.json_path.empty()) {
        nlohmann::ordered_json list = nlohmann::ordered_json::array();
        for (const Run& r : runs) {
            list.push_back({{"per_emitter", r.per_emitter},
                            {"setup", name(r.setup)},
                            {"threads", r.threads},
                            {"median_ms_per_frame", r.median_ms},
                            {"state_hash", hex(r.state_hash)}});
        }
        const nlohmann::ordered_json root = {
            {"benchmark", "groups"}, {"warmup_frames", timing.warmup}, {"timed_frames", timing.frames}, {"runs", list}};
        if (write_result_file("mote bench groups", o.json_path, root.dump(2) + "\n") != 0) return 1;
    }
    return same ? 0 : 1;
}

}  // namespace mote::bench
