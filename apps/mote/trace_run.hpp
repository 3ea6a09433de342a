#pragma once
// `mote run --trace FILE.json`: the world traced from the first frame to the
// last (mote/trace.hpp), written at the end as a Chrome trace event file
// (mote/io/trace_file.hpp) with the scene's instance names. An existing FILE
// is replaced only with --force, as --events does; a run long enough to fill
// kMaxTraceSlices stops recording there and says so, rather than run out
// of memory.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "mote/trace.hpp"

#include "simulation.hpp"

namespace mote::cli {

/// About 230 MB of slices, a file of some 800 MB.
inline constexpr std::size_t kMaxTraceSlices = std::size_t{1} << 22;

class TraceRun {
public:
    TraceRun() = default;
    ~TraceRun();
    TraceRun(const TraceRun&) = delete;
    TraceRun& operator=(const TraceRun&) = delete;

    /// Checks `path` (no existing file unless `force`, a folder that takes a
    /// new file) and starts tracing the world. Returns why not, if it cannot.
    std::optional<std::string> start(const std::filesystem::path& path, bool force, Simulation& sim);
    /// After each frame: once the trace is full, stops it and says so (once).
    std::optional<std::string> after_step(const Simulation& sim);
    /// Stops tracing and saves the file; returns why it could not. Nothing
    /// to do when never started.
    std::optional<std::string> finish(const Simulation& sim);

private:
    std::filesystem::path path_;
    TraceRecorder recorder_;
    World* world_ = nullptr;  // while tracing
};

}  // namespace mote::cli
