#include "run_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "mote/io/snapshot_file.hpp"

#include "events_log.hpp"
#include "export/exporter.hpp"
#include "number_checks.hpp"
#include "progress.hpp"
#include "report.hpp"
#include "trace_run.hpp"
#include "writable.hpp"

namespace mote::cli {
namespace {

constexpr std::int64_t kDefaultFrames = 600;
constexpr std::int64_t kMaxFrames = 100'000'000;

// --seconds S: ceil(S / dt) frames. A float dt is rarely the decimal it was
// written as (0.7 is 0.699999988), so a quotient a hair above a whole number
// counts as that number: 1.4 s of 0.7 s frames is 2 frames, not 3. More
// frames than --frames allows is bad usage: empty, with `error` set.
std::optional<std::int64_t> frames_for(const RunOptions& o, std::string& error) {
    if (o.frames) return *o.frames;
    if (!o.seconds) return kDefaultFrames;
    const double exact = *o.seconds / double(o.dt);
    const double frames = std::max(1.0, std::ceil(exact - exact * 1e-6));
    if (frames > double(kMaxFrames)) {
        char text[256];
        std::snprintf(text, sizeof text,
                      "--seconds %.15g is %.15g frames of %.9g s (--dt), over the limit of %lld frames "
                      "(%.10g s at this --dt)",
                      *o.seconds, frames, double(o.dt), static_cast<long long>(kMaxFrames),
                      double(kMaxFrames) * double(o.dt));
        error = text;
        return std::nullopt;
    }
    return static_cast<std::int64_t>(frames);
}

void print_files(std::ostream& out, const exporting::Exporter& exporter, bool json) {
    const std::vector<exporting::ExportedFile>& files = exporter.files();
    if (json) {
        nlohmann::ordered_json list = nlohmann::ordered_json::array();
        for (const exporting::ExportedFile& f : files) {
            list.push_back({{"frame", f.frame}, {"file", f.path}, {"particles", f.particles}});
        }
        nlohmann::ordered_json j;
        j["dir"] = exporter.dir().string();
        j["format"] = std::string(exporting::to_string(exporter.format()));
        j["every"] = exporter.every();
        j["files"] = std::move(list);
        out << j.dump(2) << "\n";
        return;
    }
    out << "mote export: wrote " << files.size() << " " << exporting::to_string(exporter.format()) << " file"
        << (files.size() == 1 ? "" : "s") << " to " << exporter.dir().string();
    if (!files.empty()) {
        out << " (frames " << files.front().frame << " to " << files.back().frame << ", every " << exporter.every()
            << "; " << files.back().particles << " particles in the last)";
    }
    out << "\n";
}

// Two outputs of the run in one file would overwrite each other.
std::optional<std::string> same_outputs(const RunOptions& options) {
    const std::pair<const char*, const std::string*> outputs[] = {
        {"--snapshot", &options.snapshot}, {"--events", &options.events}, {"--trace", &options.trace}};
    for (std::size_t a = 0; a < std::size(outputs); ++a) {
        for (std::size_t b = a + 1; b < std::size(outputs); ++b) {
            if (outputs[a].second->empty() || outputs[b].second->empty()) continue;
            if (std::filesystem::absolute(*outputs[a].second) == std::filesystem::absolute(*outputs[b].second)) {
                return std::string(outputs[b].first) + " and " + outputs[a].first + " name the same file";
            }
        }
    }
    return std::nullopt;
}

}  // namespace

void add_stepping_options(CLI::App& cmd, RunOptions& o) {
    auto* frames = cmd.add_option("--frames", o.frames, "Frames to simulate (default 600)")
                       ->transform(whole_number(1, kMaxFrames));
    auto* seconds =
        cmd.add_option("--seconds", o.seconds, "Seconds to simulate: ceil(S / dt) frames, no more than --frames allows")
            ->transform(real_number(1e-6, 1e7));
    frames->excludes(seconds);
    cmd.add_option("--dt", o.dt, "Frame time in seconds")->transform(real_number(1e-6, 10.0))->capture_default_str();
    cmd.add_option("--mode", o.source.mode, "Update mode: engine, fixed-update or fixed-step (default: the scene's)")
        ->check(CLI::IsMember({"engine", "fixed-update", "fixed-step"}));
    cmd.add_option("--solver", o.source.solver, "Inter-collision solver: reference or grid (default: the scene's)")
        ->check(CLI::IsMember({"reference", "grid"}));
    cmd.add_option("--iterations", o.source.iterations, "Collision passes per substep (quality; default: the scene's)")
        ->transform(whole_number(1, 64));
    cmd.add_option("--substeps", o.source.substeps, "Collision substeps per update (quality; default: the scene's)")
        ->transform(whole_number(1, 64));
    cmd.add_option("--scheme", o.source.scheme,
                   "Collision scheme: gauss_seidel or jacobi (the reference solver is always Gauss-Seidel; "
                   "default: the scene's)")
        ->check(CLI::IsMember({"gauss_seidel", "jacobi"}));
    cmd.add_option("--threads", o.source.threads,
                   "Worker threads, the main one included; 0: one per core. "
                   "Results are the same bits whatever the count")
        ->transform(whole_number(0, 256));
    cmd.add_option("--seed", o.source.seed, "Seed for every emitter's random stream")
        ->transform(whole_number(0, std::numeric_limits<std::uint64_t>::max()));
    cmd.add_flag("--json", o.json, "Print the result as JSON on stdout (progress stays on stderr)");
    cmd.add_option("--progress", o.progress,
                   "Progress on stderr: auto (a bar on a terminal, a line every 2 s otherwise), bar, lines or none")
        ->check(CLI::IsMember({"auto", "bar", "lines", "none"}))
        ->capture_default_str();
}

void add_run_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<RunOptions>();
    CLI::App* cmd = app.add_subcommand("run", "Simulate a scene headless and print a summary per emitter");
    auto* scene = cmd->add_option("scene", o->source.scene,
                                  "Scene or emitter file, JSON or binary (default: the built-in fountain in a box)");
    add_stepping_options(*cmd, *o);
    auto* dir = cmd->add_option("--export", o->export_dir, "Also write particle states into DIR, one file per frame");
    cmd->add_option("--every", o->every, "With --export: every K-th frame")
        ->transform(whole_number(1, kMaxFrames))
        ->needs(dir);
    cmd->add_option("--format", o->format, "With --export: csv, ply or vtk")
        ->check(CLI::IsMember({"csv", "ply", "vtk"}))
        ->needs(dir)
        ->capture_default_str();
    cmd->add_option("--snapshot", o->snapshot, "At the end, save the whole state to FILE (e.g. run.snapshot.bin)");
    auto* resume = cmd->add_option("--resume", o->source.resume,
                                   "Carry on from a snapshot instead of a scene, bit for bit (use the same --dt)");
    cmd->add_option("--events", o->events,
                    "Write every gameplay event (the emitters' events blocks) to FILE, one JSON "
                    "object per line (docs/events.md)");
    cmd->add_option("--trace", o->trace,
                    "Record a profiler trace of the whole run to FILE.json: every update's phases per emitter, "
                    "for https://ui.perfetto.dev (docs/profiling.md)");
    cmd->add_flag("--force", o->force, "With --events or --trace: replace FILE if it exists");
    resume->excludes(scene);
    resume->excludes("--seed");
    cmd->footer(
        "Examples:\n"
        "  mote run scenes/fountain.scene.json --seconds 10\n"
        "  mote run scenes/fountain.scene.json --frames 300 --json > summary.json\n"
        "  mote run scenes/fountain.scene.json --iterations 1 --substeps 2 --scheme jacobi\n"
        "  mote run scenes/fountain.scene.json --export out --every 10 --format ply\n"
        "  mote run scenes/fountain.scene.json --frames 600 --snapshot half.snapshot.bin\n"
        "  mote run scenes/fountain.scene.json --frames 120 --events events.jsonl\n"
        "  mote run scenes/fountain.scene.json --frames 120 --trace fountain.trace.json\n"
        "  mote run --resume half.snapshot.bin --frames 600");
    cmd->callback([o, &exit_code] { exit_code = run_scene("run", *o); });
}

int run_scene(const std::string& command, const RunOptions& options) {
    std::string error;
    const std::optional<std::int64_t> counted = frames_for(options, error);
    if (!counted) {
        std::cerr << "mote " << command << ": " << error << "\n";
        return 2;
    }
    const std::int64_t frames = *counted;

    std::optional<Simulation> opened = open_simulation(command, options.source, options.dt);
    if (!opened) return 1;
    Simulation& sim = *opened;

    // Bad usage first: no output may replace a file the run read.
    const std::string export_option = options.report == RunOptions::Report::files ? "-o" : "--export";
    std::optional<std::string> clash;
    if (!options.snapshot.empty()) clash = sim.inputs.overwritten_by("--snapshot", options.snapshot);
    if (!clash && !options.events.empty()) clash = sim.inputs.overwritten_by("--events", options.events);
    if (!clash && !options.trace.empty()) clash = sim.inputs.overwritten_by("--trace", options.trace);
    if (!clash) clash = same_outputs(options);
    if (!clash && options.force && options.events.empty() && options.trace.empty()) {
        clash = "--force needs --events or --trace";
    }
    if (!clash && !options.export_dir.empty()) {
        clash = sim.inputs.in_folder(export_option, options.export_dir, exporting::is_frame_file_name);
    }
    if (clash) {
        std::cerr << "mote " << command << ": " << *clash << "\n";
        return 2;
    }

    std::optional<exporting::Exporter> exporter;
    if (!options.export_dir.empty()) {
        exporter.emplace(options.export_dir, *exporting::parse_format(options.format), options.every);
        if (!exporter->prepare(error)) {
            std::cerr << "mote " << command << ": " << error << "\n";
            return 1;
        }
    }
    // The snapshot is saved after the last frame: a folder it cannot go in
    // is found now, not at the end of a long run.
    if (!options.snapshot.empty()) {
        if (const std::optional<std::string> why = cannot_save_to(options.snapshot)) {
            std::cerr << "mote " << command << ": --snapshot " << options.snapshot << ": " << *why << "\n";
            return 1;
        }
    }

    EventsLog events;
    if (!options.events.empty()) {
        if (const std::optional<std::string> why = events.open(options.events, options.force)) {
            std::cerr << "mote " << command << ": --events " << *why << "\n";
            return 1;
        }
    }

    TraceRun trace;
    if (!options.trace.empty()) {
        if (const std::optional<std::string> why = trace.start(options.trace, options.force, sim)) {
            std::cerr << "mote " << command << ": --trace " << *why << "\n";
            return 1;
        }
    }

    std::vector<EmitterRecord> records;
    for (std::size_t k = 0; k < sim.built.ids.size(); ++k) {
        records.push_back({sim.scene.emitters[k].name, sim.built.ids[k], {}, {}, 0, 0, 0, 0, 0.0});
    }
    const std::int64_t first_frame = sim.frame;
    Progress progress(Progress::choose(options.progress), command, frames);

    using Clock = std::chrono::steady_clock;
    std::vector<double> step_ms;
    step_ms.reserve(static_cast<std::size_t>(std::min<std::int64_t>(frames, 1 << 24)));
    std::uint64_t peak = 0;
    double dropped = 0.0;
    for (std::int64_t k = 0; k < frames; ++k) {
        const Clock::time_point start = Clock::now();
        dropped += sim.step(options.dt).dropped_time;
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        step_ms.push_back(ms);
        for (EmitterRecord& r : records) r.observe(sim.world().stats(r.id));
        if (!options.events.empty()) events.write_step(sim.frame, sim.time, sim.world(), sim.scene, sim.built);
        const std::uint64_t alive = sim.alive();
        peak = std::max(peak, alive);
        if (exporter && exporter->due(sim.frame)) {
            if (!exporter->write(sim, error)) {
                progress.finish();
                std::cerr << "mote " << command << ": " << error << "\n";
                return 1;
            }
        }
        progress.update(k + 1, alive, ms);
        if (const std::optional<std::string> full = trace.after_step(sim)) {
            progress.finish();
            std::cerr << "mote " << command << ": --trace " << *full << "\n";
        }
    }
    progress.finish();

    if (const std::optional<std::string> why = events.finish()) {
        std::cerr << "mote " << command << ": " << *why << "\n";
        return 1;
    }
    if (const std::optional<std::string> why = trace.finish(sim)) {
        std::cerr << "mote " << command << ": --trace " << *why << "\n";
        return 1;
    }
    if (!options.snapshot.empty()) {
        const io::SaveResult saved =
            io::save_snapshot(options.snapshot, io::take_snapshot(sim.scene, sim.world(), sim.time));
        if (!saved.ok()) {
            std::cerr << "mote " << command << ": " << saved.error << "\n";
            return 1;
        }
    }

    if (options.report == RunOptions::Report::files) {
        print_files(std::cout, *exporter, options.json);
        return 0;
    }
    RunSummary summary;
    summary.scene = sim.label;
    summary.frames = frames;
    summary.first_frame = first_frame;
    summary.dt = options.dt;
    summary.mode = to_string(sim.scene.world.update_mode);
    summary.solver = to_string(sim.scene.world.solver);
    summary.collision_iterations = sim.scene.world.collision_iterations;
    summary.collision_substeps = sim.scene.world.collision_substeps;
    summary.collision_scheme = to_string(sim.scene.world.collision_scheme);
    summary.threads = sim.threads;
    summary.resumed = sim.resumed;
    summary.step_ms = std::move(step_ms);
    summary.emitters = std::move(records);
    summary.peak_alive = peak;
    summary.dropped_time = dropped;
    summary.state_hash = sim.world().state_hash();
    summary.snapshot = options.snapshot;
    if (exporter) {
        summary.exported =
            ExportSummary{exporter->dir().string(), std::string(exporting::to_string(exporter->format())),
                          exporter->every(), exporter->files().size()};
    }
    if (options.json) {
        print_json(std::cout, summary);
    } else {
        print_table(std::cout, summary);
    }
    return 0;
}

}  // namespace mote::cli
