#include "trace_run.hpp"

#include "mote/io/trace_file.hpp"

#include "writable.hpp"

namespace mote::cli {
namespace fs = std::filesystem;

TraceRun::~TraceRun() {
    if (world_ != nullptr) world_->stop_trace();
}

std::optional<std::string> TraceRun::start(const fs::path& path, bool force, Simulation& sim) {
    std::error_code ec;
    if (fs::exists(fs::symlink_status(path, ec)) && !force) return path.string() + " exists; --force replaces it";
    if (std::optional<std::string> why = cannot_save_to(path)) return path.string() + ": " + *why;
    path_ = path;
    world_ = &sim.world();
    world_->start_trace(recorder_);
    return std::nullopt;
}

std::optional<std::string> TraceRun::after_step(const Simulation& sim) {
    if (world_ == nullptr || recorder_.slices().size() < kMaxTraceSlices) return std::nullopt;
    world_->stop_trace();
    world_ = nullptr;
    return "stopped recording after frame " + std::to_string(sim.frame) + ": the trace holds " +
           std::to_string(recorder_.slices().size()) + " slices, its most (" + path_.string() + " keeps them)";
}

std::optional<std::string> TraceRun::finish(const Simulation& sim) {
    if (path_.empty()) return std::nullopt;
    if (world_ != nullptr) world_->stop_trace();
    world_ = nullptr;
    io::TraceNames names;
    for (std::size_t k = 0; k < sim.built.ids.size(); ++k)
        names.push_back({sim.built.ids[k], sim.scene.emitters[k].name});
    const io::SaveResult saved = io::save_trace(path_, recorder_.slices(), names);
    if (!saved.ok()) return saved.error;
    return std::nullopt;
}

}  // namespace mote::cli
