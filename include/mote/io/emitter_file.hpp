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
#include "mote/io/look_file.hpp"
#include "mote/io/save.hpp"
#include "mote/render/render_desc.hpp"

namespace mote::io {

/// The version this build writes, and the newest it reads (JSON and binary).
inline constexpr std::uint32_t kEmitterVersion = 7;

/// Every field, in declaration order; orientations as Euler degrees.
std::string write_emitter_json(const EmitterDesc& desc);
/// Reads and validates; `file_name` only labels the diagnostics.
Loaded<EmitterDesc> read_emitter_json(std::string_view text, const std::string& file_name,
                                      const ReadOptions& options = {});

std::string encode_emitter(const EmitterDesc& desc);
Loaded<EmitterDesc> decode_emitter(std::string_view bytes, const std::string& file_name,
                                   const ReadOptions& options = {});

/// Reads a JSON or a binary emitter file, told apart by their first bytes
/// (a look file its "render" names is read too, relative to its folder).
Loaded<EmitterDesc> load_emitter(const std::filesystem::path& path, const ReadOptions& options = {});
SaveResult save_emitter(const std::filesystem::path& path, const EmitterDesc& desc, Format format = Format::json);

/// An emitter file's two resources, kept apart as the thesis kept emission
/// and render resources: several emitters may share one look, and a host
/// with its own renderer ignores `render`.
struct EmitterFile {
    std::shared_ptr<EmitterDesc> emitter;        ///< never null in a loaded file
    std::shared_ptr<render::RenderDesc> render;  ///< null when the file has no "render"
    /// Where `render` came from when "render" named a look file (version 6),
    /// as written there, relative to the emitter file's folder: writers write
    /// this path back instead of the look (save the look with save_look).
    /// Empty for an inline look. Defaulted, so {emitter, render} still builds.
    std::string look_path = {};
};

/// As the functions above, plus the "render" object (written when `render`
/// is not null, or the look_path when there is one). The EmitterDesc-only
/// functions read files with "render" too and drop it; files without it are
/// the same bytes either way. A "render" that names a look file is opened
/// through `looks` (none given: such a file is refused); load_emitter_file
/// resolves it against the emitter file's folder, through `looks` when given.
std::string write_emitter_json(const EmitterFile& file);
Loaded<EmitterFile> read_emitter_file_json(std::string_view text, const std::string& file_name,
                                           const ReadOptions& options = {}, const LookResolver& looks = {});
std::string encode_emitter(const EmitterFile& file);
Loaded<EmitterFile> decode_emitter_file(std::string_view bytes, const std::string& file_name,
                                        const ReadOptions& options = {});
Loaded<EmitterFile> load_emitter_file(const std::filesystem::path& path, const ReadOptions& options = {},
                                      const LookResolver& looks = {});
SaveResult save_emitter(const std::filesystem::path& path, const EmitterFile& file, Format format = Format::json);

}  // namespace mote::io
