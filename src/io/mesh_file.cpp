// Mesh files for mesh colliders (mote/io/mesh_file.hpp): the file's
// triangles (mesh_soup.cpp) made into one TriangleMesh, which checks them
// and builds its hierarchy.

#include "mote/io/mesh_file.hpp"

#include "mesh_file_access.hpp"

namespace mote::io {

ResolvedMesh load_mesh(const std::filesystem::path& path) {
    detail::MeshSoup soup;
    if (std::string why = detail::read_mesh_soup(path, soup); !why.empty()) return {nullptr, std::move(why)};
    std::vector<Problem> problems;
    std::shared_ptr<const TriangleMesh> mesh =
        make_triangle_mesh(std::move(soup.positions), std::move(soup.indices), &problems);
    if (mesh == nullptr) return {nullptr, problems.empty() ? "not a usable mesh" : problems.front().message()};
    return {std::move(mesh), {}};
}

}  // namespace mote::io
