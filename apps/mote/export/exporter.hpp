#pragma once
// Writes the particle states of chosen frames, one file per frame holding
// every emitter: DIR/frame_000120.csv (or .ply, .vtk). Each file is written
// to a temporary file and renamed into place (io::save_file), so a reader
// watching DIR never sees half a frame.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "../simulation.hpp"

namespace mote::cli::exporting {

enum class Format { csv, ply, vtk };

/// "csv", "ply" or "vtk"; empty when unknown.
std::optional<Format> parse_format(std::string_view name);
std::string_view to_string(Format format);

/// Whether `file_name` is one an export writes (frame_000120.csv, .ply or .vtk).
bool is_frame_file_name(const std::string& file_name);

struct ExportedFile {
    std::string path;
    std::int64_t frame = 0;
    std::uint64_t particles = 0;
};

class Exporter {
public:
    Exporter(std::filesystem::path dir, Format format, std::int64_t every);

    /// Creates the folder and makes sure a file can be created in it; false
    /// with `error` set when not.
    bool prepare(std::string& error) const;
    /// Whether frame `frame` (frames stepped so far) is one to write: every K-th.
    bool due(std::int64_t frame) const { return frame % every_ == 0; }
    /// Writes the simulation's particles now; false with `error` set when it cannot.
    bool write(const Simulation& sim, std::string& error);

    const std::vector<ExportedFile>& files() const { return files_; }
    const std::filesystem::path& dir() const { return dir_; }
    Format format() const { return format_; }
    std::int64_t every() const { return every_; }

private:
    std::filesystem::path dir_;
    Format format_;
    std::int64_t every_;
    std::vector<ExportedFile> files_;
};

}  // namespace mote::cli::exporting
