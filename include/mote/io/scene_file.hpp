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
#include "mote/io/look_file.hpp"
#include "mote/io/save.hpp"
#include "mote/render/render_desc.hpp"
#include "mote/render/view_desc.hpp"
#include "mote/scene.hpp"

namespace mote::io {

/// The version this build writes, and the newest it reads (JSON and binary).
/// Scenes embed emitters, so it moves whenever kEmitterVersion does.
inline constexpr std::uint32_t kSceneVersion = 7;

/// What a scene's reference to an emitter file gave.
struct ResolvedEmitter {
    std::shared_ptr<EmitterDesc> desc;    ///< null when the file could not be used
    std::vector<Diagnostic> diagnostics;  ///< the emitter file's own (its name, its lines)
    std::string error;                    ///< why the file could not be read at all, e.g. "No such file or directory"
    std::shared_ptr<render::RenderDesc> render = nullptr;  ///< the file's "render"; null when it has none
    /// The look file the emitter file's "render" names (relative to the
    /// emitter file's folder); empty for an inline look or none.
    std::string look_path = {};
};
/// Turns the path written in a scene ("fx/smoke.emitter.json") into a desc.
using EmitterResolver = std::function<ResolvedEmitter(const std::string& path)>;

/// What a mesh collider's reference to a mesh file (OBJ, PLY) gave.
struct ResolvedMesh {
    std::shared_ptr<const TriangleMesh> mesh;  ///< null when the file could not be used
    std::string error;                         ///< why, e.g. "No such file or directory"
};
/// Turns the mesh path written in a scene ("meshes/roof.obj") into a mesh.
using MeshResolver = std::function<ResolvedMesh(const std::string& path)>;

class ResourceCache;

/// Instances with a non-empty emitter_path are written as that path (save
/// their emitters with save_emitter); the others inline.
std::string write_scene_json(const SceneDesc& scene);
/// Mesh colliders name their mesh files; `meshes` opens them (none given:
/// a scene with a mesh collider is refused).
Loaded<SceneDesc> read_scene_json(std::string_view text, const std::string& file_name, const EmitterResolver& resolve,
                                  const ReadOptions& options = {}, const MeshResolver& meshes = {});

/// Self-contained: emitters, looks and meshes are stored in the file, their
/// paths kept alongside. Identical resources are stored once: instances
/// whose emitters are equal in content (content_hash, then compared) and
/// named alike (the same emitter path, or both inline) share one stored
/// desc, and decode to one shared desc; equal looks likewise.
std::string encode_scene(const SceneDesc& scene);
Loaded<SceneDesc> decode_scene(std::string_view bytes, const std::string& file_name, const ReadOptions& options = {});

/// Reads a JSON or binary scene; emitter and mesh paths resolve relative to
/// the scene's folder through `cache`, so a file named twice is read once.
Loaded<SceneDesc> load_scene(const std::filesystem::path& path, ResourceCache& cache, const ReadOptions& options = {});
SaveResult save_scene(const std::filesystem::path& path, const SceneDesc& scene, Format format = Format::json);

/// A scene with its render settings. The core's SceneDesc knows no renderer,
/// so the view and the looks sit beside it here.
struct SceneFile {
    SceneDesc scene;
    /// The scene's "view" (camera, background, ground, debug drawing); the
    /// defaults when the file has none.
    render::ViewDesc view;
    bool has_view = false;  ///< whether the file gave "view" (writers write it only then)
    /// One per scene.emitters entry: the instance's look, from its inline
    /// emitter's "render" or its emitter file's; null when none was given.
    /// Instances naming the same emitter file share one look.
    std::vector<std::shared_ptr<render::RenderDesc>> looks;
    /// Beside `looks` (version 6): the look file an instance's look came
    /// from, as its emitter's "render" named it: relative to the scene's
    /// folder for an inline emitter, to the emitter file's folder for an
    /// emitter named by path (whose file keeps it). Empty, or missing at the
    /// end, for an inline look or none. JSON writers write the path back, not
    /// the look (save the look with save_look); binary scenes store both.
    /// Defaulted, so {scene, view, has_view, looks} still builds.
    std::vector<std::string> look_paths = {};
};

/// file.look_paths[k], or "" when the list is shorter.
const std::string& look_path_of(const SceneFile& file, std::size_t k);

/// As the SceneDesc functions, plus "view" and inline emitters' "render".
/// Looks of emitters named by path belong to their emitter files and are
/// not written into JSON scenes; binary scenes store every look. An inline
/// emitter's "render" may name a look file, opened through `looks` (none
/// given: such a scene is refused); load_scene_file opens them through the
/// cache, relative to the scene's folder.
std::string write_scene_json(const SceneFile& file);
Loaded<SceneFile> read_scene_file_json(std::string_view text, const std::string& file_name,
                                       const EmitterResolver& resolve, const ReadOptions& options = {},
                                       const MeshResolver& meshes = {}, const LookResolver& looks = {});
std::string encode_scene(const SceneFile& file);
Loaded<SceneFile> decode_scene_file(std::string_view bytes, const std::string& file_name,
                                    const ReadOptions& options = {});
Loaded<SceneFile> load_scene_file(const std::filesystem::path& path, ResourceCache& cache,
                                  const ReadOptions& options = {});
SaveResult save_scene(const std::filesystem::path& path, const SceneFile& file, Format format = Format::json);

}  // namespace mote::io
