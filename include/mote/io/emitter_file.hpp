#pragma once
/// Emitter files (docs/file-format.md): one EmitterDesc, the emission
/// resource. JSON: {"format": "mote.emitter", "version": 1, "playback": ...}.
/// The fields sit at the top level so that validate() paths are the JSON
/// paths; the render settings (a RenderDesc) sit beside them under "render".

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "mote/emitter_desc.hpp"
#include "mote/io/diagnostic.hpp"
#include "mote/io/format.hpp"
#include "mote/io/save.hpp"
#include "mote/render/render_desc.hpp"

namespace mote::io {

/// The version this build writes, and the newest it reads (JSON and binary).
inline constexpr std::uint32_t kEmitterVersion = 6;

/// Every field, in declaration order; orientations as Euler degrees.
std::string write_emitter_json(const EmitterDesc& desc);
/// Reads and validates; `file_name` only labels the diagnostics.
Loaded<EmitterDesc> read_emitter_json(std::string_view text, const std::string& file_name,
                                      const ReadOptions& options = {});

std::string encode_emitter(const EmitterDesc& desc);
Loaded<EmitterDesc> decode_emitter(std::string_view bytes, const std::string& file_name,
                                   const ReadOptions& options = {});

/// Reads a JSON or a binary emitter file, told apart by their first bytes.
Loaded<EmitterDesc> load_emitter(const std::filesystem::path& path, const ReadOptions& options = {});
SaveResult save_emitter(const std::filesystem::path& path, const EmitterDesc& desc, Format format = Format::json);

/// An emitter file's two resources, kept apart as the thesis kept emission
/// and render resources: several emitters may share one look, and a host
/// with its own renderer ignores `render`.
struct EmitterFile {
    std::shared_ptr<EmitterDesc> emitter;        ///< never null in a loaded file
    std::shared_ptr<render::RenderDesc> render;  ///< null when the file has no "render"
};

/// As the functions above, plus the "render" object (written when `render`
/// is not null). The EmitterDesc-only functions read files with "render" too
/// and drop it; files without it are the same bytes either way.
std::string write_emitter_json(const EmitterFile& file);
Loaded<EmitterFile> read_emitter_file_json(std::string_view text, const std::string& file_name,
                                           const ReadOptions& options = {});
std::string encode_emitter(const EmitterFile& file);
Loaded<EmitterFile> decode_emitter_file(std::string_view bytes, const std::string& file_name,
                                        const ReadOptions& options = {});
Loaded<EmitterFile> load_emitter_file(const std::filesystem::path& path, const ReadOptions& options = {});
SaveResult save_emitter(const std::filesystem::path& path, const EmitterFile& file, Format format = Format::json);

}  // namespace mote::io
