#include "exporter.hpp"

#include <cstdio>
#include <system_error>

#include "mote/io/save.hpp"

#include "../writable.hpp"
#include "csv_writer.hpp"
#include "frame.hpp"
#include "ply_writer.hpp"
#include "vtk_writer.hpp"

namespace mote::cli::exporting {

std::optional<Format> parse_format(std::string_view name) {
    if (name == "csv") return Format::csv;
    if (name == "ply") return Format::ply;
    if (name == "vtk") return Format::vtk;
    return std::nullopt;
}

std::string_view to_string(Format format) {
    switch (format) {
        case Format::csv: return "csv";
        case Format::ply: return "ply";
        case Format::vtk: return "vtk";
    }
    return "csv";
}

bool is_frame_file_name(const std::string& file_name) {
    if (file_name.rfind("frame_", 0) != 0) return false;
    const std::size_t dot = file_name.rfind('.');
    return dot != std::string::npos && parse_format(std::string_view(file_name).substr(dot + 1)).has_value();
}

Exporter::Exporter(std::filesystem::path dir, Format format, std::int64_t every)
    : dir_(std::move(dir)), format_(format), every_(every < 1 ? 1 : every) {}

bool Exporter::prepare(std::string& error) const {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec) {
        error = "cannot create the folder '" + dir_.string() + "': " + ec.message();
        return false;
    }
    // Every frame's file goes here: a folder that takes none fails now, before the run.
    if (const std::optional<std::string> why = cannot_write_in(dir_)) {
        error = *why;
        return false;
    }
    return true;
}

bool Exporter::write(const Simulation& sim, std::string& error) {
    Frame frame;
    frame.frame = sim.frame;
    frame.time = sim.time;
    for (std::size_t k = 0; k < sim.built.ids.size(); ++k) {
        frame.emitters.push_back({sim.scene.emitters[k].name, sim.world().particles(sim.built.ids[k])});
    }
    std::string bytes;
    switch (format_) {
        case Format::csv: bytes = write_csv(frame); break;
        case Format::ply: bytes = write_ply(frame); break;
        case Format::vtk: bytes = write_vtk(frame); break;
    }
    char name[48];
    std::snprintf(name, sizeof name, "frame_%06lld.", static_cast<long long>(sim.frame));
    const std::filesystem::path path = dir_ / (name + std::string(to_string(format_)));
    const io::SaveResult saved = io::save_file(path, bytes);
    if (!saved.ok()) {
        error = saved.error;
        return false;
    }
    files_.push_back({path.string(), sim.frame, frame.size()});
    return true;
}

}  // namespace mote::cli::exporting
