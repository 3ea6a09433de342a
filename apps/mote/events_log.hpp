#pragma once
// `mote run --events FILE.jsonl`: every gameplay event of the run
// (docs/events.md), one JSON object per line. Written as the run goes to a
// temporary file beside FILE, flushed to disk and renamed over it at the
// end, so FILE is never left half-written; an existing FILE is replaced
// only with --force (as `mote new` does).

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mote/scene.hpp"

namespace mote::cli {

class EventsLog {
public:
    EventsLog() = default;
    ~EventsLog();
    EventsLog(const EventsLog&) = delete;
    EventsLog& operator=(const EventsLog&) = delete;

    /// Checks `path` (no existing file unless `force`, a regular file, a
    /// folder that takes a new one) and opens the temporary file. Returns
    /// why not, if it cannot.
    std::optional<std::string> open(const std::filesystem::path& path, bool force);
    /// The events of step `step` (ending at scene time `time`) of every emitter.
    void write_step(std::int64_t step, double time, const World& world, const SceneDesc& scene,
                    const BuiltWorld& built);
    /// Flushes, syncs and renames into place. Returns why not, if it failed.
    std::optional<std::string> finish();

    std::uint64_t lines() const { return lines_; }

private:
    std::filesystem::path path_, temporary_;
    std::FILE* file_ = nullptr;
    std::uint64_t lines_ = 0;
    std::string line_;
};

}  // namespace mote::cli
