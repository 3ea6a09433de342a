#pragma once
/// Emitter files (docs/file-format.md): one EmitterDesc, the emission
/// resource. JSON: {"format": "mote.emitter", "version": 1, "playback": ...}.
/// The fields sit at the top level so that validate() paths are the JSON
/// paths; the render settings will join them under one "render" key.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "mote/emitter_desc.hpp"
#include "mote/io/diagnostic.hpp"
#include "mote/io/format.hpp"
#include "mote/io/save.hpp"

namespace mote::io {

/// The version this build writes, and the newest it reads (JSON and binary).
inline constexpr std::uint32_t kEmitterVersion = 1;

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

}  // namespace mote::io
