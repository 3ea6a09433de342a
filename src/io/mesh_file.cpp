// Mesh files through assimp (mote/io/mesh_file.hpp): every triangle of
// every mesh in the file, placed by the file's node transforms, made into
// one TriangleMesh (which checks it and builds its hierarchy).

#include "mote/io/mesh_file.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

#include "mesh_file_access.hpp"

namespace mote::io {
namespace {

struct Soup {
    std::vector<vec3> vertices;
    std::vector<std::uint32_t> indices;
};

void gather(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, Soup& out) {
    const aiMatrix4x4 transform = parent * node.mTransformation;
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
        const auto base = std::uint32_t(out.vertices.size());
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D p = transform * mesh.mVertices[v];
            out.vertices.push_back({p.x, p.y, p.z});
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3) continue;  // points and lines meet nothing
            for (unsigned k = 0; k < 3; ++k) out.indices.push_back(base + face.mIndices[k]);
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) gather(scene, *node.mChildren[c], transform, out);
}

}  // namespace

namespace detail {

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

}  // namespace detail

ResolvedMesh load_mesh(const std::filesystem::path& path) {
    if (std::string why = detail::mesh_file_problem(path); !why.empty()) return {nullptr, std::move(why)};
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
    if (scene == nullptr || scene->mRootNode == nullptr) {
        const std::string why = importer.GetErrorString();
        return {nullptr, "not a mesh file assimp can read" + (why.empty() ? std::string() : ": " + why)};
    }
    Soup soup;
    gather(*scene, *scene->mRootNode, aiMatrix4x4(), soup);
    if (soup.indices.empty()) return {nullptr, "holds no triangles"};
    std::vector<Problem> problems;
    std::shared_ptr<const TriangleMesh> mesh =
        make_triangle_mesh(std::move(soup.vertices), std::move(soup.indices), &problems);
    if (mesh == nullptr) return {nullptr, problems.empty() ? "not a usable mesh" : problems.front().message()};
    return {std::move(mesh), {}};
}

}  // namespace mote::io
