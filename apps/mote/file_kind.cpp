#include "file_kind.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <system_error>

#include "mote/io/limits.hpp"
#include "mote/io/save.hpp"

namespace mote::cli {

std::string_view to_string(FileKind kind) {
    switch (kind) {
        case FileKind::emitter: return "emitter";
        case FileKind::scene: return "scene";
        case FileKind::snapshot: return "snapshot";
    }
    return "emitter";
}

std::optional<FileHeader> sniff_file(const std::string& path, std::string& error) {
    std::error_code ec;
    FileHeader h;
    h.bytes = std::filesystem::file_size(path, ec);
    if (ec) {
        error = "cannot read the file: " + ec.message();
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = "cannot read the file: cannot open it";
        return std::nullopt;
    }
    char start[12] = {};
    in.read(start, sizeof start);
    const std::string_view bytes(start, static_cast<std::size_t>(in.gcount()));
    if (bytes.size() >= 4 && bytes.substr(0, 4) == "MOTE") {
        h.binary = true;
        if (bytes.size() < 12) {
            error = "truncated: a binary file starts with a 32-byte header";
            return std::nullopt;
        }
        const std::string_view tag = bytes.substr(4, 4);
        if (tag == "EMTR") h.kind = FileKind::emitter;
        else if (tag == "SCNE") h.kind = FileKind::scene;
        else if (tag == "SNAP") h.kind = FileKind::snapshot;
        else {
            error = "not a Mote file: unknown binary kind '" + std::string(tag) + "'";
            return std::nullopt;
        }
        std::uint32_t version = 0;
        for (int k = 3; k >= 0; --k) version = version << 8 | static_cast<unsigned char>(start[8 + k]);
        h.version = version;
        return h;
    }
    const io::FileContents text = io::read_file(path, io::kMaxJsonBytes);
    const nlohmann::json j = text.ok() ? nlohmann::json::parse(text.bytes, nullptr, false) : nlohmann::json();
    const std::string format =
        j.is_object() && j.contains("format") && j["format"].is_string() ? j["format"].get<std::string>() : "";
    if (j.is_object() && j.contains("version") && j["version"].is_number_unsigned()) {
        h.version = j["version"].get<std::uint32_t>();
    }
    const std::string file_name = std::filesystem::path(path).filename().string();
    if (format == "mote.scene") h.kind = FileKind::scene;
    else if (format == "mote.emitter") h.kind = FileKind::emitter;
    else if (file_name.find(".scene.") != std::string::npos) h.kind = FileKind::scene;
    else if (file_name.find(".emitter.") != std::string::npos) h.kind = FileKind::emitter;
    else if (!format.empty()) {
        error = "not a Mote file: format \"" + format + "\" (mote.emitter or mote.scene)";
        return std::nullopt;
    } else {
        error = "not a Mote file: neither a binary header nor JSON with \"format\" \"mote.emitter\" or \"mote.scene\"";
        return std::nullopt;
    }
    return h;
}

}  // namespace mote::cli
