#pragma once
// What a file is, from its contents rather than its name: binary files name
// their kind in the header's first bytes ("MOTE" then EMTR, SCNE, SNAP or LOOK),
// JSON files in their "format" field. Every subcommand that reads a file
// (info, validate, convert, run, export) asks here, so a scene saved as
// ring.json is a scene everywhere.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace mote::cli {

enum class FileKind { emitter, scene, snapshot, look };

/// "emitter", "scene", "snapshot" or "look".
std::string_view to_string(FileKind kind);

/// What the first bytes say before anything is loaded.
struct FileHeader {
    FileKind kind = FileKind::emitter;
    bool binary = false;
    std::optional<std::uint32_t> version;  ///< as written in the file; empty when it cannot be read
    std::uintmax_t bytes = 0;              ///< the file's size
};

/// The header of the file at `path`. JSON whose "format" is neither
/// "mote.scene", "mote.emitter" nor "mote.look" (it does not parse, the field
/// is missing or wrong) is taken by its name, *.scene.*, *.emitter.* or
/// *.look.*, so that the
/// loader can say what is wrong in it. Empty, with `error` set, for a file
/// that cannot be read, a truncated binary header, an unknown binary kind,
/// or JSON that neither its "format" nor its name makes a Mote file.
std::optional<FileHeader> sniff_file(const std::string& path, std::string& error);

}  // namespace mote::cli
