// Render meshes through assimp (mote/io/render_mesh_file.hpp): every
// triangle of every mesh in the file placed by the node transforms, normals
// turned by the transforms' inverse transpose. A file some of whose meshes
// lack normals keeps none, so the renderer computes smooth ones for all.

#include "mote/io/render_mesh_file.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

#include "mesh_file_access.hpp"

namespace mote::io {
namespace {

struct Soup {
    std::vector<vec3> positions;
    std::vector<vec3> normals;
    std::vector<std::uint32_t> indices;
    bool every_mesh_has_normals = true;
};

void gather(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, Soup& out) {
    const aiMatrix4x4 transform = parent * node.mTransformation;
    aiMatrix3x3 normal_transform(transform);
    normal_transform.Inverse().Transpose();
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
        const auto base = std::uint32_t(out.positions.size());
        out.every_mesh_has_normals = out.every_mesh_has_normals && mesh.HasNormals();
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D p = transform * mesh.mVertices[v];
            out.positions.push_back({p.x, p.y, p.z});
            const aiVector3D n = mesh.HasNormals() ? normal_transform * mesh.mNormals[v] : aiVector3D(0, 1, 0);
            out.normals.push_back({n.x, n.y, n.z});
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3) continue;  // points and lines are not drawn
            for (unsigned k = 0; k < 3; ++k) out.indices.push_back(base + face.mIndices[k]);
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) gather(scene, *node.mChildren[c], transform, out);
}

}  // namespace

ResolvedRenderMesh load_render_mesh(const std::filesystem::path& path) {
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
    if (!soup.every_mesh_has_normals) soup.normals.clear();
    std::vector<Problem> problems;
    std::shared_ptr<const render::RenderMesh> mesh = render::make_render_mesh(
        std::move(soup.positions), std::move(soup.indices), std::move(soup.normals), &problems);
    if (mesh == nullptr) {
        return {nullptr, problems.empty() ? "not a usable mesh" : problems.front().path + ": " + problems.front().rule};
    }
    return {std::move(mesh), {}};
}

}  // namespace mote::io
