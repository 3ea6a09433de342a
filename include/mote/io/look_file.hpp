#pragma once
/// Look files (docs/file-format.md): one RenderDesc, the render resource,
/// apart from any emitter, as the thesis's resource manager kept emission
/// and render resources apart. JSON: {"format": "mote.look", "version": 6,
/// "shape": ...}: the fields of an emitter's "render", at the top level.
/// An emitter's "render" (in an emitter file or inline in a scene) may name
/// one by a path instead of holding the look itself.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mote/io/diagnostic.hpp"
#include "mote/io/format.hpp"
#include "mote/io/save.hpp"
#include "mote/render/render_desc.hpp"

namespace mote::io {

/// The version this build writes and the newest it reads. A look's fields
/// are an emitter's "render" fields, so it moves with kEmitterVersion.
inline constexpr std::uint32_t kLookVersion = 7;
/// Look files began with format version 6; no file has an older one.
inline constexpr std::uint32_t kFirstLookVersion = 6;

std::string write_look_json(const render::RenderDesc& look);
/// Reads and validates; `file_name` only labels the diagnostics.
Loaded<render::RenderDesc> read_look_json(std::string_view text, const std::string& file_name,
                                          const ReadOptions& options = {});

std::string encode_look(const render::RenderDesc& look);
Loaded<render::RenderDesc> decode_look(std::string_view bytes, const std::string& file_name,
                                       const ReadOptions& options = {});

/// Reads a JSON or a binary look file, told apart by their first bytes.
Loaded<render::RenderDesc> load_look(const std::filesystem::path& path, const ReadOptions& options = {});
SaveResult save_look(const std::filesystem::path& path, const render::RenderDesc& look, Format format = Format::json);

/// What an emitter's reference to a look file gave.
struct ResolvedLook {
    std::shared_ptr<render::RenderDesc> look;  ///< null when the file could not be used
    std::vector<Diagnostic> diagnostics;       ///< the look file's own (its name, its lines)
    std::string error;                         ///< why it could not be read at all, e.g. "No such file or directory"
};
/// Turns the path written in a "render" ("looks/spark.look.json") into a look.
using LookResolver = std::function<ResolvedLook(const std::string& path)>;

/// A look file as a reference resolves it: `error` when it cannot be read
/// at all (missing, not a regular file), else its diagnostics and the look.
ResolvedLook load_look_file(const std::filesystem::path& path, const ReadOptions& options = {});

/// Resolves look paths against `folder` by reading each file (no sharing
/// beyond one reader's use; ResourceCache::look_resolver shares them).
LookResolver look_files_in(std::filesystem::path folder, ReadOptions options = {});

}  // namespace mote::io
