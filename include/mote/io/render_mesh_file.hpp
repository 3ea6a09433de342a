#pragma once
/// Mesh files for mesh particles (render::ParticleShape::mesh): OBJ, PLY,
/// glTF 2 (and whatever else assimp reads), as one render::RenderMesh of
/// every triangle in the file with the file's normals when it has them, in
/// the file's units and axes. The loaders resolve a look's MeshDesc::path
/// with it, against the folder of the file that names the mesh.

#include <filesystem>
#include <memory>
#include <string>

#include "mote/render/render_mesh.hpp"

namespace mote::io {

struct ResolvedRenderMesh {
    std::shared_ptr<const render::RenderMesh> mesh;  ///< null when the file could not be used
    std::string error;                               ///< why, e.g. "No such file or directory"
};

/// Reads the mesh at `path`; the errors are load_mesh's (mesh_file.hpp),
/// or the mesh's own rule.
ResolvedRenderMesh load_render_mesh(const std::filesystem::path& path);

}  // namespace mote::io
