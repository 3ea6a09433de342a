// Render meshes (mote/io/render_mesh_file.hpp): the file's triangles and
// normals (mesh_soup.cpp, shared with the colliders' loader) made into one
// RenderMesh, which checks them.

#include "mote/io/render_mesh_file.hpp"

#include "mesh_file_access.hpp"

namespace mote::io {

ResolvedRenderMesh load_render_mesh(const std::filesystem::path& path) {
    detail::MeshSoup soup;
    if (std::string why = detail::read_mesh_soup(path, soup); !why.empty()) return {nullptr, std::move(why)};
    std::vector<Problem> problems;
    std::shared_ptr<const render::RenderMesh> mesh = render::make_render_mesh(
        std::move(soup.positions), std::move(soup.indices), std::move(soup.normals), &problems);
    if (mesh == nullptr) {
        return {nullptr, problems.empty() ? "not a usable mesh" : problems.front().path + ": " + problems.front().rule};
    }
    return {std::move(mesh), {}};
}

}  // namespace mote::io
