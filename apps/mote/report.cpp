#include "report.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <string>

namespace mote::cli {
namespace {

std::string format(const char* pattern, auto... values) {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, pattern, values...);
    return buffer;
}

std::string hex(std::uint64_t v) { return format("%016" PRIx64, v); }

double worst(const std::vector<double>& values) {
    return values.empty() ? 0.0 : *std::max_element(values.begin(), values.end());
}

}  // namespace

void EmitterRecord::observe(const EmitterStats& stats) {
    step_ms.push_back(stats.phases.total_ms());
    killed += stats.killed;
    inter_collisions += stats.inter_collisions;
    boundary_collisions += stats.boundary_collisions;
    peak_alive = std::max(peak_alive, stats.alive);
    last = stats;
}

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    const std::size_t mid = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + mid, values.end());
    return values[mid];
}

void print_table(std::ostream& out, const RunSummary& s, const World&) {
    out << format("mote run: %s, %d frames of %.4f s, %.*s\n", s.scene.c_str(), s.frames, s.dt,
                  int(s.mode.size()), s.mode.data());
    out << format("%-16s %9s %9s %9s %9s %12s %12s %10s %10s\n", "emitter", "alive", "peak", "spawned", "killed",
                  "inter/frame", "bound/frame", "ms median", "ms worst");
    for (const EmitterRecord& r : s.emitters) {
        const double frames = std::max(1, s.frames);
        out << format("%-16s %9u %9u %9" PRIu64 " %9" PRIu64 " %12.1f %12.1f %10.3f %10.3f\n", r.name.c_str(),
                      r.last.alive, r.peak_alive, r.last.total_spawned, r.killed, double(r.inter_collisions) / frames,
                      double(r.boundary_collisions) / frames, median(r.step_ms), worst(r.step_ms));
        const Aabb& b = r.last.bounds;
        out << format("%-16s bounds [%.2f %.2f %.2f] .. [%.2f %.2f %.2f], max distance %.2f m, max speed %.2f m/s\n", "",
                      b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z, r.last.max_distance, r.last.max_speed);
    }
    out << format("world: %.3f ms per frame (median), %.3f ms worst; state hash %s\n", median(s.step_ms),
                  worst(s.step_ms), hex(s.state_hash).c_str());
}

void print_json(std::ostream& out, const RunSummary& s, const World&) {
    nlohmann::ordered_json j;
    j["scene"] = s.scene;
    j["frames"] = s.frames;
    j["dt"] = s.dt;
    j["mode"] = std::string(s.mode);
    j["ms_per_frame"] = {{"median", median(s.step_ms)}, {"worst", worst(s.step_ms)}};
    j["state_hash"] = hex(s.state_hash);
    nlohmann::ordered_json emitters = nlohmann::ordered_json::array();
    for (const EmitterRecord& r : s.emitters) {
        const Aabb& b = r.last.bounds;
        emitters.push_back({
            {"name", r.name},
            {"alive", r.last.alive},
            {"peak_alive", r.peak_alive},
            {"spawned", r.last.total_spawned},
            {"killed", r.killed},
            {"inter_collisions", r.inter_collisions},
            {"boundary_collisions", r.boundary_collisions},
            {"max_distance", r.last.max_distance},
            {"max_speed", r.last.max_speed},
            {"bounds", {{"min", {b.min.x, b.min.y, b.min.z}}, {"max", {b.max.x, b.max.y, b.max.z}}}},
            {"ms_per_step", {{"median", median(r.step_ms)}, {"worst", worst(r.step_ms)}}},
        });
    }
    j["emitters"] = std::move(emitters);
    out << j.dump(2) << "\n";
}

}  // namespace mote::cli
