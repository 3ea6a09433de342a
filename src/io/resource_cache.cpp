#include "mote/io/resource_cache.hpp"

#include "mote/io/emitter_file.hpp"
#include "mote/io/hash.hpp"
#include "mote/io/mesh_file.hpp"

namespace mote::io {

std::string ResourceCache::key(const std::filesystem::path& path) {
    std::error_code error;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, error);
    return (error ? path.lexically_normal() : canonical).string();
}

ResolvedEmitter ResourceCache::emitter(const std::filesystem::path& path, const ReadOptions& options) {
    const std::string k = key(path);
    if (const auto cached = by_file_.find(k); cached != by_file_.end())
        return {cached->second.desc, {}, {}, cached->second.render, cached->second.look_path};

    // The system's own reason when the file cannot even be looked at (a loop
    // of symbolic links, no permission on a folder), not a guess.
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path, error);
    if (status.type() == std::filesystem::file_type::not_found)
        return {nullptr, {}, "No such file or directory", nullptr};
    if (error) return {nullptr, {}, error.message(), nullptr};
    if (status.type() != std::filesystem::file_type::regular) return {nullptr, {}, "not a regular file", nullptr};
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    Loaded<EmitterFile> loaded = load_emitter_file(path, options, look_resolver(folder, options));
    ResolvedEmitter result{nullptr, std::move(loaded.diagnostics), {}, nullptr};
    if (loaded.ok()) {
        result.desc = std::move(loaded.value->emitter);
        result.render = std::move(loaded.value->render);
        result.look_path = std::move(loaded.value->look_path);
        by_file_[k] = {result.desc, result.render, result.look_path, content_hash(*result.desc)};
    }
    return result;
}

EmitterResolver ResourceCache::resolver(std::filesystem::path scene_folder, ReadOptions options) {
    return [this, folder = std::move(scene_folder), options](const std::string& path) {
        return emitter(folder / std::filesystem::path(path), options);
    };
}

ResolvedMesh ResourceCache::mesh(const std::filesystem::path& path) {
    const std::string k = key(path);
    if (const auto cached = meshes_.find(k); cached != meshes_.end()) return {cached->second, {}};
    ResolvedMesh loaded = load_mesh(path);
    if (loaded.mesh != nullptr) meshes_[k] = loaded.mesh;
    return loaded;
}

MeshResolver ResourceCache::mesh_resolver(std::filesystem::path scene_folder) {
    return [this, folder = std::move(scene_folder)](const std::string& path) {
        return mesh(folder / std::filesystem::path(path));
    };
}

ResolvedLook ResourceCache::look(const std::filesystem::path& path, const ReadOptions& options) {
    const std::string k = key(path);
    if (const auto cached = looks_.find(k); cached != looks_.end()) return {cached->second, {}, {}};
    ResolvedLook loaded = load_look_file(path, options);
    if (loaded.look != nullptr) looks_[k] = loaded.look;
    return loaded;
}

LookResolver ResourceCache::look_resolver(std::filesystem::path folder, ReadOptions options) {
    return [this, folder = std::move(folder), options](const std::string& path) {
        return look(folder / std::filesystem::path(path), options);
    };
}

std::shared_ptr<EmitterDesc> ResourceCache::find_identical(const EmitterDesc& desc) const {
    const std::uint64_t hash = content_hash(desc);
    for (const auto& [file, entry] : by_file_) {
        // Hashed now, not as loaded: the shared desc may have been edited since.
        if (content_hash(*entry.desc) == hash && *entry.desc == desc) return entry.desc;
    }
    return nullptr;
}

std::uint64_t ResourceCache::loaded_hash(const std::filesystem::path& path) const {
    const auto found = by_file_.find(key(path));
    return found == by_file_.end() ? 0 : found->second.hash;
}

}  // namespace mote::io
