#include "report.hpp"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

namespace mote::cli {
namespace {

std::string format(const char* pattern, auto... values) {
    char buffer[512];
    std::snprintf(buffer, sizeof buffer, pattern, values...);
    return buffer;
}

double worst(const std::vector<double>& values) {
    return values.empty() ? 0.0 : *std::max_element(values.begin(), values.end());
}

std::uint64_t total_alive(const RunSummary& s) {
    std::uint64_t n = 0;
    for (const EmitterRecord& r : s.emitters) n += r.last.alive;
    return n;
}

// A row of the table: the numbers of one emitter, or of all of them.
struct Row {
    std::string name;
    std::uint64_t alive = 0, peak = 0, spawned = 0, killed = 0;
    double collisions = 0.0, boundary = 0.0;  // per frame
    double median_ms = 0.0, worst_ms = 0.0;
};

Row row_of(const EmitterRecord& r, std::int64_t frames) {
    const double n = double(std::max<std::int64_t>(1, frames));
    return {r.name,
            r.last.alive,
            r.peak_alive,
            r.last.total_spawned,
            r.killed,
            double(r.inter_collisions) / n,
            double(r.boundary_collisions) / n,
            median(r.step_ms),
            worst(r.step_ms)};
}

}  // namespace

std::string hex(std::uint64_t v) { return format("%016" PRIx64, v); }

void EmitterRecord::observe(const EmitterStats& stats) {
    step_ms.push_back(stats.phases.total_ms());
    killed += stats.killed;
    inter_collisions += stats.inter_collisions;
    boundary_collisions += stats.boundary_collisions;
    peak_alive = std::max(peak_alive, stats.alive);
    dropped_time += stats.dropped_time;
    last = stats;
}

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    const std::size_t mid = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + mid, values.end());
    return values[mid];
}

void print_table(std::ostream& out, const RunSummary& s) {
    const long long frames = s.frames;
    out << format(
        "mote run: %s, %lld frames of %.4f s (%.2f s), %.*s, solver %.*s (%u iteration%s x %u substep%s, "
        "%.*s), %u thread%s",
        s.scene.c_str(), frames, s.dt, double(s.dt) * double(s.frames), int(s.mode.size()), s.mode.data(),
        int(s.solver.size()), s.solver.data(), s.collision_iterations, s.collision_iterations == 1 ? "" : "s",
        s.collision_substeps, s.collision_substeps == 1 ? "" : "s", int(s.collision_scheme.size()),
        s.collision_scheme.data(), s.threads, s.threads == 1 ? "" : "s");
    if (s.resumed) out << format(", resumed at frame %lld", static_cast<long long>(s.first_frame));
    out << "\n";

    std::vector<Row> rows;
    for (const EmitterRecord& r : s.emitters) rows.push_back(row_of(r, s.frames));
    if (rows.size() > 1) {  // a total: sums, and the world's own time per frame
        Row all{"(all)"};
        all.peak = s.peak_alive;
        for (const Row& r : rows) {
            all.alive += r.alive;
            all.spawned += r.spawned;
            all.killed += r.killed;
            all.collisions += r.collisions;
            all.boundary += r.boundary;
        }
        all.median_ms = median(s.step_ms);
        all.worst_ms = worst(s.step_ms);
        rows.push_back(all);
    }
    int width = 7;
    for (const Row& r : rows) width = std::max(width, std::min(32, int(r.name.size())));

    out << format("%-*s %10s %10s %10s %10s %11s %11s %10s %10s\n", width, "emitter", "particles", "peak", "spawned",
                  "killed", "collisions", "boundary", "ms/step", "ms/step");
    out << format("%-*s %10s %10s %10s %10s %11s %11s %10s %10s\n", width, "", "", "", "", "", "per frame", "per frame",
                  "median", "worst");
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const Row& r = rows[k];
        out << format("%-*.*s %10" PRIu64 " %10" PRIu64 " %10" PRIu64 " %10" PRIu64 " %11.1f %11.1f %10.3f %10.3f\n",
                      width, width, r.name.c_str(), r.alive, r.peak, r.spawned, r.killed, r.collisions, r.boundary,
                      r.median_ms, r.worst_ms);
        if (k < s.emitters.size()) {
            const EmitterStats& last = s.emitters[k].last;
            const Aabb& b = last.bounds;
            out << format("%-*s bounds [%.2f %.2f %.2f] .. [%.2f %.2f %.2f], max distance %.2f m, max speed %.2f m/s\n",
                          width, "", b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z, last.max_distance,
                          last.max_speed);
        }
    }
    out << format("world: %.3f ms per frame (median), %.3f ms worst; state hash %s\n", median(s.step_ms),
                  worst(s.step_ms), hex(s.state_hash).c_str());
    // Time a run did not simulate is said, never left to be noticed.
    if (s.dropped_time > 0.0) {
        out << format("dropped %.6g s of frame time: more than world.max_substeps fixed steps were due\n",
                      s.dropped_time);
    }
    for (const EmitterRecord& r : s.emitters) {
        if (r.dropped_time <= 0.0) continue;
        out << format(
            "%s: dropped %.6g s of emission: more cycles or shots were due in one update than the caps allow\n",
            r.name.c_str(), r.dropped_time);
    }
    if (s.exported) {
        out << format("exported %zu %s file%s (every %lld frames) to %s\n", s.exported->files,
                      s.exported->format.c_str(), s.exported->files == 1 ? "" : "s",
                      static_cast<long long>(s.exported->every), s.exported->dir.c_str());
    }
    if (!s.snapshot.empty()) out << "wrote snapshot " << s.snapshot << "\n";
}

void print_json(std::ostream& out, const RunSummary& s) {
    nlohmann::ordered_json j;
    j["scene"] = s.scene;
    j["frames"] = s.frames;
    j["first_frame"] = s.first_frame;
    j["dt"] = s.dt;
    j["simulated_seconds"] = double(s.dt) * double(s.frames);
    j["mode"] = std::string(s.mode);
    j["solver"] = std::string(s.solver);
    j["collision_iterations"] = s.collision_iterations;
    j["collision_substeps"] = s.collision_substeps;
    j["collision_scheme"] = std::string(s.collision_scheme);
    j["threads"] = s.threads;
    j["resumed"] = s.resumed;
    j["particles"] = total_alive(s);
    j["peak_particles"] = s.peak_alive;
    j["ms_per_frame"] = {{"median", median(s.step_ms)}, {"worst", worst(s.step_ms)}};
    j["dropped_time"] = s.dropped_time;
    j["state_hash"] = hex(s.state_hash);
    nlohmann::ordered_json emitters = nlohmann::ordered_json::array();
    for (const EmitterRecord& r : s.emitters) {
        const Aabb& b = r.last.bounds;
        const Row row = row_of(r, s.frames);
        emitters.push_back({
            {"name", r.name},
            {"alive", r.last.alive},
            {"peak_alive", r.peak_alive},
            {"spawned", r.last.total_spawned},
            {"killed", r.killed},
            {"inter_collisions", r.inter_collisions},
            {"boundary_collisions", r.boundary_collisions},
            {"inter_collisions_per_frame", row.collisions},
            {"boundary_collisions_per_frame", row.boundary},
            {"dropped_time", r.dropped_time},
            {"max_distance", r.last.max_distance},
            {"max_speed", r.last.max_speed},
            {"bounds", {{"min", {b.min.x, b.min.y, b.min.z}}, {"max", {b.max.x, b.max.y, b.max.z}}}},
            {"ms_per_step", {{"median", row.median_ms}, {"worst", row.worst_ms}}},
        });
    }
    j["emitters"] = std::move(emitters);
    j["snapshot"] = s.snapshot.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(s.snapshot);
    if (s.exported) {
        j["export"] = {{"dir", s.exported->dir},
                       {"format", s.exported->format},
                       {"every", s.exported->every},
                       {"files", s.exported->files}};
    } else {
        j["export"] = nullptr;
    }
    out << j.dump(2) << "\n";
}

}  // namespace mote::cli
