#pragma once
/// Mesh files for mesh colliders: OBJ, PLY (and whatever else assimp reads),
/// as one TriangleMesh of every triangle in the file, in the file's units
/// and axes. io reads them through assimp; nothing else sees it.

#include <filesystem>

#include "mote/io/scene_file.hpp"

namespace mote::io {

/// The largest mesh file read (256 MiB): a bigger one is refused unread.
inline constexpr std::uintmax_t kMaxMeshFileBytes = 256ull << 20;

/// Reads the mesh at `path`. The error says why it failed: "No such file or
/// directory", "not a regular file", the importer's message for a file it
/// cannot read, "holds no triangles", or the mesh's own rule
/// ("indices: must make at least one triangle of non-zero area, ...").
ResolvedMesh load_mesh(const std::filesystem::path& path);

}  // namespace mote::io
