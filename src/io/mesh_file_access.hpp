#pragma once
// What both mesh loaders (colliders and particles) share: the checks before
// assimp opens a file (that it exists, is a regular file and is not too
// large), and the reading itself, as one soup of triangles.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "mote/math.hpp"

namespace mote::io::detail {

/// Empty when the file may be read; else why not, in the system's words
/// where it has some ("No such file or directory").
std::string mesh_file_problem(const std::filesystem::path& path);

/// Every triangle of every mesh in a file, placed by the file's node
/// transforms; normals turned by their inverse transpose.
struct MeshSoup {
    std::vector<vec3> positions;
    std::vector<vec3> normals;  ///< one per position when the file gave them; empty when any mesh lacked them
    std::vector<std::uint32_t> indices;
};

/// Reads `path` into `out` through assimp; empty on success, else why
/// ("No such file or directory", the importer's message, "holds no triangles").
std::string read_mesh_soup(const std::filesystem::path& path, MeshSoup& out);

}  // namespace mote::io::detail
