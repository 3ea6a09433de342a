#pragma once
// The geometry of looks' user meshes (render::MeshDesc, version 6) in files.
// JSON stores the mesh's path only: a reader opens it (OBJ, PLY, glTF),
// relative to the folder of the file being read, and a file it cannot use
// is an error on "<look>.mesh.path". Binary files are self-contained: after
// their looks they store a table of the distinct geometries (shared
// pointers stored once) and, per look, its index in the table.

#include <filesystem>
#include <map>
#include <span>
#include <string>

#include "mote/io/render_mesh_file.hpp"
#include "mote/render/render_desc.hpp"

#include "binary_fields.hpp"
#include "json_reader.hpp"

namespace mote::io::detail {

/// The folder a file named `file_name` (as given to a reader) lies in.
std::filesystem::path folder_of(const std::string& file_name);

/// Opens looks' mesh files for one read, each path once.
class LookMeshes {
public:
    explicit LookMeshes(std::filesystem::path folder) : folder_(std::move(folder)) {}
    /// Gives a look of shape mesh its geometry; `path` is the look's ("render").
    void resolve(JsonReader& r, const std::string& path, render::RenderDesc& look);

private:
    std::filesystem::path folder_;
    std::map<std::string, ResolvedRenderMesh> loaded_;
};

/// After the looks: the geometry table, then one index per look (null looks
/// get none), in the order given.
void put_look_meshes(BinaryWriter& out, std::span<const render::RenderDesc* const> looks);
void get_look_meshes(BinaryReader& in, std::span<render::RenderDesc* const> looks);

}  // namespace mote::io::detail
