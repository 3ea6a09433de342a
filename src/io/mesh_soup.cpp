// Mesh files through assimp, for both loaders (mesh_file.cpp for colliders,
// render_mesh_file.cpp for particles): every triangle of every mesh, placed
// by the node transforms. A file some of whose meshes lack normals keeps
// none, so the renderer computes smooth ones for all.

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

#include "mote/io/mesh_file.hpp"

#include "mesh_file_access.hpp"

namespace mote::io::detail {
namespace {

void gather(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, MeshSoup& out,
            bool& every_mesh_has_normals) {
    const aiMatrix4x4 transform = parent * node.mTransformation;
    aiMatrix3x3 normal_transform(transform);
    normal_transform.Inverse().Transpose();
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
        const auto base = std::uint32_t(out.positions.size());
        every_mesh_has_normals = every_mesh_has_normals && mesh.HasNormals();
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D p = transform * mesh.mVertices[v];
            out.positions.push_back({p.x, p.y, p.z});
            const aiVector3D n = mesh.HasNormals() ? normal_transform * mesh.mNormals[v] : aiVector3D(0, 1, 0);
            out.normals.push_back({n.x, n.y, n.z});
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3) continue;  // points and lines meet nothing and are not drawn
            for (unsigned k = 0; k < 3; ++k) out.indices.push_back(base + face.mIndices[k]);
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) {
        gather(scene, *node.mChildren[c], transform, out, every_mesh_has_normals);
    }
}

}  // namespace

std::string mesh_file_problem(const std::filesystem::path& path) {
    // The system's own reason when the file cannot be looked at, as for emitter files.
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path, error);
    if (status.type() == std::filesystem::file_type::not_found) return "No such file or directory";
    if (error) return error.message();
    if (status.type() != std::filesystem::file_type::regular) return "not a regular file";
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (error) return error.message();
    if (size > kMaxMeshFileBytes) {
        return "is " + std::to_string(size) + " bytes, more than the " + std::to_string(kMaxMeshFileBytes) +
               " a mesh file may hold";
    }
    return {};
}

std::string read_mesh_soup(const std::filesystem::path& path, MeshSoup& out) {
    if (std::string why = mesh_file_problem(path); !why.empty()) return why;
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
    if (scene == nullptr || scene->mRootNode == nullptr) {
        const std::string why = importer.GetErrorString();
        return "not a mesh file assimp can read" + (why.empty() ? std::string() : ": " + why);
    }
    bool every_mesh_has_normals = true;
    gather(*scene, *scene->mRootNode, aiMatrix4x4(), out, every_mesh_has_normals);
    if (out.indices.empty()) return "holds no triangles";
    if (!every_mesh_has_normals) out.normals.clear();
    return {};
}

}  // namespace mote::io::detail
