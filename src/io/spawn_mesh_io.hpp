#pragma once
// The triangles of mesh spawn shapes (SpawnShape::mesh, version 7) in files.
// JSON names the mesh file only ("instantiation.shape.mesh.path"): a reader
// opens it through the one assimp reader (mesh_soup.cpp), relative to the
// folder of the file naming it, and a file it cannot use is an error on that
// field. Binary files carry the triangles right after the shape's fields
// (BinaryWriter::spawn_mesh), so they need no mesh file.

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "mote/emitter_desc.hpp"

#include "json_reader.hpp"

namespace mote::io::detail {

/// Opens spawn meshes' files for one read, each path once.
class SpawnMeshes {
public:
    explicit SpawnMeshes(std::filesystem::path folder) : folder_(std::move(folder)) {}
    /// Gives `desc`'s mesh shape its geometry; `path` is the emitter's ("" or "emitters[2].emitter").
    void resolve(JsonReader& r, const std::string& path, EmitterDesc& desc);

private:
    struct Entry {
        std::shared_ptr<const SpawnMesh> mesh;
        std::string error;
    };
    std::filesystem::path folder_;
    std::map<std::string, Entry> loaded_;
};

/// The triangles of a mesh file, or null with `error` saying why.
std::shared_ptr<const SpawnMesh> load_spawn_mesh(const std::filesystem::path& file, std::string& error);

}  // namespace mote::io::detail
