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
    run->add_option("scene", options->scene, "Scene file (default: the built-in fountain in a box)");
    run->add_option("--frames", options->frames, "Frames to simulate")->check(CLI::Range(1, 100000000));
    run->add_option("--dt", options->dt, "Frame time in seconds")->check(CLI::Range(1e-6f, 10.0f));
    run->add_option("--mode", options->mode, "Update mode: engine, fixed-update or fixed-step")
        ->check(CLI::IsMember({"engine", "fixed-update", "fixed-step"}));
    run->add_option("--seed", options->seed, "Seed for every emitter's random stream");
    run->add_flag("--json", options->json, "Print the summary as JSON");
    run->callback([options, &exit_code] { exit_code = run_scene(*options); });
}

int run_scene(const RunOptions& options) {
    if (!options.scene.empty()) {
        std::cerr << "mote run: reading scene files is not available in this build yet ('" << options.scene
                  << "'); run without a scene for the built-in one\n";
        return 2;
    }
    BuiltinScene scene = default_scene();
    if (options.mode) scene.world.update_mode = *parse_mode(*options.mode);
    if (options.seed) {
        for (NamedEmitter& e : scene.emitters) e.desc->seed = *options.seed;
    }

    World world(scene.world);
    std::vector<EmitterRecord> records;
    for (const NamedEmitter& e : scene.emitters) {
        records.push_back({e.name, world.create_emitter(e.desc, e.transform), {}, {}, 0, 0, 0, 0});
    }
    world.play();

    using Clock = std::chrono::steady_clock;
    std::vector<double> step_ms;
    step_ms.reserve(options.frames);
    for (int frame = 0; frame < options.frames; ++frame) {
        const Clock::time_point start = Clock::now();
        world.step(options.dt);
        step_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
        for (EmitterRecord& r : records) r.observe(world.stats(r.id));
    }

    RunSummary summary{"built-in fountain", options.frames, options.dt, to_string(scene.world.update_mode),
                       std::move(step_ms), std::move(records), world.state_hash()};
    if (options.json) {
        print_json(std::cout, summary, world);
    } else {
        print_table(std::cout, summary, world);
    }
    return 0;
}

}  // namespace mote::cli
