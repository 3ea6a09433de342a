#pragma once
/// A profiler trace (mote/trace.hpp) as a Chrome trace event file, which
/// https://ui.perfetto.dev and chrome://tracing open (docs/profiling.md):
/// {"traceEvents": [...], "displayTimeUnit": "ms"}, one complete event
/// ("ph": "X", "ts" and "dur" in microseconds) per slice, and metadata
/// events naming the process and its threads.

#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "mote/io/save.hpp"
#include "mote/trace.hpp"

namespace mote::io {

/// The emitters' names in the file, e.g. a scene's instance names. An
/// emitter not named here is "emitter INDEX:GENERATION".
using TraceNames = std::vector<std::pair<EmitterId, std::string>>;

/// The file's text. Events are sorted by thread, then start (the longer
/// first), so "ts" never goes back on a thread and parents come before
/// their children. Thread "tid" 0 is World::step's, worker W's is W + 1.
std::string trace_json(std::span<const TraceSlice> slices, const TraceNames& names = {});

/// trace_json saved through save_file: never a half-written file.
SaveResult save_trace(const std::filesystem::path& path, std::span<const TraceSlice> slices,
                      const TraceNames& names = {});

}  // namespace mote::io
