#include "run_command.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <vector>

#include "default_scene.hpp"
#include "mote/mote.hpp"
#include "report.hpp"
#include "validate_command.hpp"

namespace mote::cli {
namespace {

std::optional<UpdateMode> parse_mode(const std::string& name) {
    if (name == "engine" || name == "engine_par") return UpdateMode::engine_par;
    if (name == "fixed-update" || name == "fixed_update") return UpdateMode::fixed_update;
    if (name == "fixed-step" || name == "fixed_time_step") return UpdateMode::fixed_time_step;
    return std::nullopt;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<RunOptions>();
    CLI::App* run = app.add_subcommand("run", "Simulate a scene headless and print what happened");
    run->add_option("scene", options->scene, "Scene file, JSON or binary (default: the built-in fountain in a box)");
    run->add_option("--frames", options->frames, "Frames to simulate")->check(CLI::Range(1, 100000000));
    run->add_option("--dt", options->dt, "Frame time in seconds")->check(CLI::Range(1e-6f, 10.0f));
    run->add_option("--mode", options->mode, "Update mode: engine, fixed-update or fixed-step")
        ->check(CLI::IsMember({"engine", "fixed-update", "fixed-step"}));
    run->add_option("--seed", options->seed, "Seed for every emitter's random stream");
    run->add_flag("--json", options->json, "Print the summary as JSON");
    run->callback([options, &exit_code] { exit_code = run_scene(*options); });
}

namespace {

/// The scene a run plays: a file's, or the built-in one as a SceneDesc.
SceneDesc builtin_as_scene() {
    const BuiltinScene builtin = default_scene();
    SceneDesc scene;
    scene.world = to_scene_world(builtin.world);
    for (const NamedEmitter& e : builtin.emitters) {
        SceneEmitter s;
        s.name = e.name;
        s.transform = e.transform;
        s.emitter = e.desc;
        scene.emitters.push_back(std::move(s));
    }
    return scene;
}

}  // namespace

int run_scene(const RunOptions& options) {
    SceneDesc scene;
    if (options.scene.empty()) {
        scene = builtin_as_scene();
    } else {
        std::optional<io::SceneFile> file = load_scene_for("run", options.scene);
        if (!file) return 1;
        scene = std::move(file->scene);
    }
    if (options.mode) scene.world.update_mode = *parse_mode(*options.mode);
    if (options.seed) {
        for (SceneEmitter& e : scene.emitters) {
            if (e.emitter != nullptr) e.emitter->seed = *options.seed;
        }
    }

    BuiltWorld built = build_world(scene);
    if (!built.problems.empty()) {  // a file's problems were reported when read; these are the options'
        for (const Problem& p : built.problems) std::cerr << "mote run: " << p.message() << "\n";
        return 1;
    }
    World& world = built.world;
    std::vector<EmitterRecord> records;
    for (std::size_t k = 0; k < built.ids.size(); ++k) {
        records.push_back({scene.emitters[k].name, built.ids[k], {}, {}, 0, 0, 0, 0});
    }
    world.play();

    using Clock = std::chrono::steady_clock;
    std::vector<double> step_ms;
    step_ms.reserve(options.frames);
    double time = 0.0;  // the scene clock the parent motions follow (unit: s)
    for (int frame = 0; frame < options.frames; ++frame) {
        const Clock::time_point start = Clock::now();
        apply_motion(world, scene, built.ids, time);
        world.step(options.dt);
        time += options.dt;
        step_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
        for (EmitterRecord& r : records) r.observe(world.stats(r.id));
    }

    RunSummary summary{options.scene.empty() ? "built-in fountain" : options.scene, options.frames, options.dt,
                       to_string(scene.world.update_mode), std::move(step_ms), std::move(records), world.state_hash()};
    if (options.json) {
        print_json(std::cout, summary, world);
    } else {
        print_table(std::cout, summary, world);
    }
    return 0;
}

}  // namespace mote::cli
