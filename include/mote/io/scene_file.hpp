#pragma once
/// Scene files (docs/file-format.md): world settings and emitter instances,
/// each with its emitter inline or named by a path relative to the scene.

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
#include "mote/scene.hpp"

namespace mote::io {

/// The version this build writes, and the newest it reads (JSON and binary).
/// Scenes embed emitters, so it moves whenever kEmitterVersion does.
inline constexpr std::uint32_t kSceneVersion = 1;

/// What a scene's reference to an emitter file gave.
struct ResolvedEmitter {
    std::shared_ptr<EmitterDesc> desc;    ///< null when the file could not be used
    std::vector<Diagnostic> diagnostics;  ///< the emitter file's own (its name, its lines)
    std::string error;                    ///< why the file could not be read at all, e.g. "No such file or directory"
};
/// Turns the path written in a scene ("fx/smoke.emitter.json") into a desc.
using EmitterResolver = std::function<ResolvedEmitter(const std::string& path)>;

class ResourceCache;

/// Instances with a non-empty emitter_path are written as that path (save
/// their emitters with save_emitter); the others inline.
std::string write_scene_json(const SceneDesc& scene);
Loaded<SceneDesc> read_scene_json(std::string_view text, const std::string& file_name, const EmitterResolver& resolve,
                                  const ReadOptions& options = {});

/// Self-contained: emitters are stored in the file (once each, however many
/// instances share them), their paths kept alongside.
std::string encode_scene(const SceneDesc& scene);
Loaded<SceneDesc> decode_scene(std::string_view bytes, const std::string& file_name, const ReadOptions& options = {});

/// Reads a JSON or binary scene; emitter paths resolve relative to the
/// scene's folder through `cache`, so a file named twice is read once.
Loaded<SceneDesc> load_scene(const std::filesystem::path& path, ResourceCache& cache, const ReadOptions& options = {});
SaveResult save_scene(const std::filesystem::path& path, const SceneDesc& scene, Format format = Format::json);

}  // namespace mote::io
