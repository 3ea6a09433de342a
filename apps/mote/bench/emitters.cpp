#include "emitters.hpp"

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mote/io/resource_cache.hpp"
#include "mote/io/scene_file.hpp"
#include "mote/mote.hpp"

#include "../report.hpp"
#include "result_files.hpp"

namespace mote::bench {
namespace {

using cli::hex;
using cli::median;

using Clock = std::chrono::steady_clock;

constexpr float kSpacing = 5.0f;     // m between neighbouring copies (the fountain's box is 4 m wide)
constexpr float kDt = 1.0f / 60.0f;  // s per frame, World::step's argument

// Copy k's offset on a square grid of `side` x `side`, centred on the origin.
vec3 grid_offset(std::uint32_t k, std::uint32_t side) {
    const float centre = 0.5f * float(side - 1);
    return kSpacing * vec3{float(k % side) - centre, 0.0f, float(k / side) - centre};
}

// A global emitter's boundary is in world space: it moves with the copy. A
// local emitter's is in its own frame, which the transform already moves.
EmitterDesc shifted(const EmitterDesc& desc, vec3 offset) {
    EmitterDesc d = desc;
    if (d.space.space != SimulationSpace::global) return d;
    Boundary& b = d.physics.boundary;
    b.box_min += offset;
    b.box_max += offset;
    b.sphere_center += offset;
    const float length = glm::length(b.plane_normal);
    if (length > 0.0f) b.plane_distance += glm::dot(b.plane_normal / length, offset);
    return d;
}

struct Run {
    std::uint32_t threads = 1;
    std::uint32_t instances = 0;
    std::uint64_t particles_after_warmup = 0;
    std::uint64_t particles = 0;  // at the end of the timed frames
    double warmup_s = 0.0;
    double median_ms = 0.0;
    double worst_ms = 0.0;
    std::uint32_t updates = 0;  // physics updates in the timed frames
    std::uint64_t state_hash = 0;
    std::uint64_t outside = 0;  // particles found outside their own copy's square of the grid, at the end
};

std::uint64_t alive(const World& world, const std::vector<EmitterId>& ids) {
    std::uint64_t n = 0;
    for (const EmitterId id : ids) n += world.stats(id).alive;
    return n;
}

// Builds the world afresh for each thread count, so both runs start equal.
Run run_world(const SceneDesc& scene, std::uint32_t copies, std::uint32_t threads, std::uint32_t warmup,
              std::uint32_t frames) {
    WorldDesc wd = to_world_desc(scene.world);
    wd.threads = threads;
    World world(wd);
    const auto side = static_cast<std::uint32_t>(std::ceil(std::sqrt(double(copies))));
    std::vector<EmitterId> ids;
    std::vector<vec3> offsets;  // where ids[i] was placed
    for (std::uint32_t k = 0; k < copies; ++k) {
        const vec3 offset = grid_offset(k, side);
        for (const SceneEmitter& e : scene.emitters) {
            Transform t = e.transform;
            t.position += offset;
            const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(shifted(*e.emitter, offset)), t);
            world.set_velocity(id, e.velocity);
            ids.push_back(id);
            offsets.push_back(t.position);
        }
    }
    world.play();

    Run r;
    r.threads = threads;
    r.instances = static_cast<std::uint32_t>(ids.size());
    const Clock::time_point w0 = Clock::now();
    for (std::uint32_t i = 0; i < warmup; ++i) world.step(kDt);
    r.warmup_s = std::chrono::duration<double>(Clock::now() - w0).count();
    r.particles_after_warmup = alive(world, ids);
    std::vector<double> ms;
    ms.reserve(frames);
    for (std::uint32_t i = 0; i < frames; ++i) {
        const Clock::time_point t0 = Clock::now();
        r.updates += world.step(kDt).updates;
        ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    r.median_ms = median(ms);
    r.worst_ms = ms.empty() ? 0.0 : *std::max_element(ms.begin(), ms.end());
    r.particles = alive(world, ids);
    r.state_hash = world.state_hash();
    // A check of the set-up: each copy's particles stay in its own square of
    // the grid, within half the spacing of where it was placed, along x and z.
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const ParticleView v = world.particles(ids[i]);
        for (std::size_t j = 0; j < v.size(); ++j) {
            const vec3 q = v.world_position(j) - offsets[i];
            if (std::abs(q.x) > 0.5f * kSpacing || std::abs(q.z) > 0.5f * kSpacing) ++r.outside;
        }
    }
    return r;
}

void print_row(const Run& r, std::uint32_t copies) {
    std::printf("%7u %11" PRIu64 " %11" PRIu64 " %9.1f %10.3f %10.3f %12.1f %10.1f  %s\n", r.threads,
                r.particles_after_warmup, r.particles, double(r.particles) / copies, r.median_ms, r.worst_ms,
                r.particles ? r.median_ms * 1e6 / double(r.particles) : 0.0, r.warmup_s, hex(r.state_hash).c_str());
    std::fflush(stdout);
}

nlohmann::ordered_json run_json(const Run& r) {
    return {{"threads", r.threads},
            {"particles_after_warmup", r.particles_after_warmup},
            {"particles", r.particles},
            {"median_ms_per_frame", r.median_ms},
            {"worst_ms_per_frame", r.worst_ms},
            {"ns_per_particle_frame", r.particles ? r.median_ms * 1e6 / double(r.particles) : 0.0},
            {"updates", r.updates},
            {"warmup_seconds", r.warmup_s},
            {"state_hash", hex(r.state_hash)},
            {"particles_outside_own_square", r.outside}};
}

}  // namespace

int run_emitters(const EmittersOptions& o) {
    const std::uint32_t copies = o.copies.value_or(o.quick ? 16 : 400);
    const std::uint32_t warmup = o.warmup.value_or(o.quick ? 30 : 180);
    const std::uint32_t frames = o.frames.value_or(o.quick ? 10 : 60);

    io::ResourceCache cache;
    io::Loaded<SceneDesc> loaded = io::load_scene(o.scene, cache);
    for (const io::Diagnostic& d : loaded.diagnostics) std::cerr << "mote bench emitters: " << d.message() << "\n";
    if (!loaded.value) return 1;
    const SceneDesc& scene = *loaded.value;
    if (scene.emitters.empty()) {
        std::cerr << "mote bench emitters: " << o.scene << ": the scene has no emitter instances\n";
        return 1;
    }

    const auto side = static_cast<std::uint32_t>(std::ceil(std::sqrt(double(copies))));
    std::printf(
        "mote bench emitters: %u copies of %s (%zu instance(s) each), %.0f m apart on a %u x %u grid; "
        "%u warm-up frames, %u timed, World::step(1/60)\n",
        copies, o.scene.c_str(), scene.emitters.size(), double(kSpacing), side, side, warmup, frames);
    std::printf("%7s %11s %11s %9s %10s %10s %12s %10s  %s\n", "threads", "particles", "particles", "per copy",
                "ms/frame", "ms/frame", "ns/particle", "warm-up", "state hash");
    std::printf("%7s %11s %11s %9s %10s %10s %12s %10s\n", "", "warmed up", "at the end", "at end", "median", "worst",
                "-frame", "s");
    const Run one = run_world(scene, copies, 1, warmup, frames);
    print_row(one, copies);
    const Run many = o.threads > 1 ? run_world(scene, copies, o.threads, warmup, frames) : one;
    if (o.threads > 1) print_row(many, copies);
    const double speedup = many.median_ms > 0.0 ? one.median_ms / many.median_ms : 0.0;
    const bool same = one.state_hash == many.state_hash && one.particles == many.particles;
    if (o.threads > 1) std::printf("speed-up, %u threads over 1 (median ms/frame): %.2f\n", o.threads, speedup);
    std::printf("particles outside their own copy's %.0f m square at the end: %" PRIu64 "\n", double(kSpacing),
                std::max(one.outside, many.outside));
    const bool apart = one.outside == 0 && many.outside == 0;
    if (!apart) std::cerr << "mote bench emitters: particles left their own copy's square: the copies are not apart\n";
    if (o.threads == 1) {
        std::printf("state hash: %s (1 thread only: nothing to compare)\n", hex(one.state_hash).c_str());
    } else if (same) {
        std::printf("state hash: the same on 1 and %u threads (%s)\n", o.threads, hex(one.state_hash).c_str());
    } else {
        std::printf("state hash: DIFFERENT on 1 thread (%s) and %u threads (%s)\n", hex(one.state_hash).c_str(),
                    o.threads, hex(many.state_hash).c_str());
        std::cerr << "mote bench emitters: the state hash after the run depends on the number of threads\n";
    }

    if (!o.json_path.empty()) {
        nlohmann::ordered_json root = {{"benchmark", "emitters"},
                                       {"scene", o.scene},
                                       {"copies", copies},
                                       {"instances", one.instances},
                                       {"spacing_m", kSpacing},
                                       {"warmup_frames", warmup},
                                       {"timed_frames", frames},
                                       {"dt_s", double(kDt)},
                                       {"threads", o.threads},
                                       {"one_thread", run_json(one)},
                                       {"n_threads", run_json(many)},
                                       {"speedup", speedup},
                                       {"same_state_hash", same},
                                       {"copies_apart", apart}};
        if (write_result_file("mote bench emitters", o.json_path, root.dump(2) + "\n") != 0) return 1;
    }
    return same && apart ? 0 : 1;
}

}  // namespace mote::bench
