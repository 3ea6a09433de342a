#pragma once
/// Emitter, look and mesh resources loaded once and shared, as the thesis's
/// resource manager counted references: every scene instance that names the
/// same emitter (or look) file gets the same std::shared_ptr, so an edit to
/// the resource shows in all of them.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "mote/emitter_desc.hpp"
#include "mote/io/diagnostic.hpp"
#include "mote/io/look_file.hpp"
#include "mote/io/scene_file.hpp"

namespace mote::io {

class ResourceCache {
public:
    /// The emitter file at `path`, JSON or binary. The first call reads it
    /// (its diagnostics come back then); later calls for the same file,
    /// however its path is spelled, return the same desc. A file with errors
    /// is not kept: the next call reads it again. A look file its "render"
    /// names comes through look(), relative to the emitter file's folder.
    ResolvedEmitter emitter(const std::filesystem::path& path, const ReadOptions& options = {});

    /// Resolves the paths written in a scene against the scene's folder.
    EmitterResolver resolver(std::filesystem::path scene_folder, ReadOptions options = {});
    /// The mesh file at `path` (OBJ, PLY: io::load_mesh), read once and
    /// shared as emitter files are; a file that fails is not kept.
    ResolvedMesh mesh(const std::filesystem::path& path);
    /// Resolves a scene's mesh paths against the scene's folder.
    MeshResolver mesh_resolver(std::filesystem::path scene_folder);
    /// The look file at `path`, JSON or binary, read once and shared as
    /// emitter files are (the same pointer for every emitter and scene that
    /// names it); a file with errors is not kept.
    ResolvedLook look(const std::filesystem::path& path, const ReadOptions& options = {});
    /// Resolves look paths against `folder` (a scene's or an emitter file's).
    LookResolver look_resolver(std::filesystem::path folder, ReadOptions options = {});

    /// A cached desc equal to `desc`: same content_hash(), then compared field
    /// by field. Identical resources from different files are recognised so.
    std::shared_ptr<EmitterDesc> find_identical(const EmitterDesc& desc) const;

    /// The content hash of a cached file's desc as it was loaded; 0 if not cached.
    std::uint64_t loaded_hash(const std::filesystem::path& path) const;

    std::size_t size() const { return by_file_.size(); }
    std::size_t mesh_count() const { return meshes_.size(); }
    std::size_t look_count() const { return looks_.size(); }
    /// Forgets every resource (the descs live on while instances hold them).
    void clear() {
        by_file_.clear();
        meshes_.clear();
        looks_.clear();
    }

private:
    struct Entry {
        std::shared_ptr<EmitterDesc> desc;
        std::shared_ptr<render::RenderDesc> render;  // null: the file has no "render"
        std::string look_path;                       // the look file "render" names, if it does
        std::uint64_t hash = 0;
    };
    static std::string key(const std::filesystem::path& path);

    std::map<std::string, Entry> by_file_;
    std::map<std::string, std::shared_ptr<const TriangleMesh>> meshes_;
    std::map<std::string, std::shared_ptr<render::RenderDesc>> looks_;
};

}  // namespace mote::io
