#pragma once
// `mote run`: plays a scene headless and reports what happened; with
// --export it also writes particle states, with --snapshot it saves the end
// state, with --resume it carries on from a saved one. `mote export` runs
// through it too.

#include <cstdint>
#include <optional>
#include <string>

#include "simulation.hpp"

namespace CLI {
class App;
}

namespace mote::cli {

struct RunOptions {
    SimulationSource source;
    std::optional<std::int64_t> frames;  ///< default 600
    std::optional<double> seconds;       ///< frames = ceil(seconds / dt)
    float dt = 1.0f / 60.0f;             ///< frame time (unit: s)
    bool json = false;
    std::string progress = "auto";  ///< Progress::choose
    std::string export_dir;         ///< empty: no export
    std::int64_t every = 1;
    std::string format = "csv";
    std::string snapshot;  ///< written at the end; empty: none
    std::string events;    ///< gameplay events, one JSON line each (events_log.hpp); empty: none
    std::string trace;     ///< the profiler trace, Chrome trace event JSON (docs/profiling.md); empty: none
    bool force = false;    ///< --events and --trace may replace an existing file
    /// What goes to stdout at the end: the run's summary (`mote run`) or the
    /// list of files written (`mote export`).
    enum class Report { summary, files } report = Report::summary;
};

/// Adds the `run` subcommand to `app`; its callback stores the exit code in `exit_code`.
void add_run_command(CLI::App& app, int& exit_code);

/// The options `run` and `export` share: --frames/--seconds, --dt, --mode,
/// --solver, --iterations, --substeps, --scheme, --threads, --seed, --json,
/// --progress.
void add_stepping_options(CLI::App& command, RunOptions& options);

/// Runs and prints; the exit status (0, 1 for a file or a write that failed,
/// 2 for --seconds that make more frames than --frames allows).
int run_scene(const std::string& command, const RunOptions& options);

}  // namespace mote::cli
