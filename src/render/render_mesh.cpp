// User meshes as render geometry: the factory's rules and the normals a mesh
// is lit with. Smooth normals weight each face by its area (the unnormalised
// cross product), so a long thin sliver does not tilt a vertex's normal as
// much as a large face beside it.

#include "mote/render/render_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "mote/checker.hpp"
#include "mote/render/render_desc.hpp"

namespace mote::render {
namespace {

vec3 unit_or_up(vec3 n) {
    const float length = glm::length(n);
    return length > 0.0f && std::isfinite(length) ? n / length : vec3{0.0f, 1.0f, 0.0f};
}

vec3 face_cross(const std::vector<vec3>& p, const std::uint32_t* corner) {
    return glm::cross(p[corner[1]] - p[corner[0]], p[corner[2]] - p[corner[0]]);
}

bool check_input(const std::vector<vec3>& positions, const std::vector<std::uint32_t>& indices,
                 const std::vector<vec3>& normals, Checker& c) {
    if (indices.empty() || indices.size() % 3 != 0) {
        c.fail("indices", "must be a non-zero multiple of 3 (whole triangles)", std::to_string(indices.size()));
        return false;
    }
    if (indices.size() / 3 > kMaxRenderMeshTriangles) {
        c.fail("indices", "must make at most " + std::to_string(kMaxRenderMeshTriangles) + " triangles",
               std::to_string(indices.size() / 3));
        return false;
    }
    for (std::size_t k = 0; k < indices.size(); ++k) {
        if (indices[k] >= positions.size()) {
            c.fail("indices[" + std::to_string(k) + "]",
                   "must be < the number of positions (" + std::to_string(positions.size()) + ")",
                   std::to_string(indices[k]));
            return false;
        }
    }
    for (std::size_t k = 0; k < positions.size(); ++k) {
        if (!c.finite("positions[" + std::to_string(k) + "]", positions[k])) return false;
    }
    if (!normals.empty() && normals.size() != positions.size()) {
        c.fail("normals", "must be one per position (" + std::to_string(positions.size()) + ") or none",
               std::to_string(normals.size()));
        return false;
    }
    return true;
}

}  // namespace

bool RenderMesh::same_content(const RenderMesh& other) const {
    return positions_ == other.positions_ && normals_ == other.normals_ && indices_ == other.indices_;
}

std::shared_ptr<const RenderMesh> make_render_mesh(std::vector<vec3> positions, std::vector<std::uint32_t> indices,
                                                   std::vector<vec3> normals, std::vector<Problem>* problems) {
    Checker c("");
    if (!check_input(positions, indices, normals, c)) {
        if (problems) *problems = c.take();
        return nullptr;
    }
    std::shared_ptr<RenderMesh> mesh(new RenderMesh());
    Aabb box{positions.front(), positions.front()};
    for (const vec3& p : positions) {
        box.min = glm::min(box.min, p);
        box.max = glm::max(box.max, p);
    }
    for (vec3& n : normals) n = unit_or_up(n);
    mesh->bounds_ = box;
    mesh->positions_ = std::move(positions);
    mesh->normals_ = std::move(normals);
    mesh->indices_ = std::move(indices);
    return mesh;
}

LitVertices lit_vertices(const RenderMesh& mesh, MeshNormals mode) {
    LitVertices out;
    const std::vector<vec3> positions(mesh.positions().begin(), mesh.positions().end());
    const std::span<const std::uint32_t> indices = mesh.indices();
    if (mode == MeshNormals::flat) {
        out.positions.reserve(indices.size());
        out.normals.reserve(indices.size());
        out.indices.reserve(indices.size());
        for (std::size_t t = 0; t < indices.size(); t += 3) {
            const vec3 n = unit_or_up(face_cross(positions, &indices[t]));
            for (std::size_t k = 0; k < 3; ++k) {
                out.indices.push_back(static_cast<std::uint32_t>(out.positions.size()));
                out.positions.push_back(positions[indices[t + k]]);
                out.normals.push_back(n);
            }
        }
        return out;
    }
    out.positions = positions;
    out.indices.assign(indices.begin(), indices.end());
    if (mode == MeshNormals::file && !mesh.normals().empty()) {
        out.normals.assign(mesh.normals().begin(), mesh.normals().end());
        return out;
    }
    out.normals.assign(positions.size(), vec3{0.0f});
    for (std::size_t t = 0; t < indices.size(); t += 3) {
        const vec3 weighted = face_cross(positions, &indices[t]);  // length: twice the area
        for (std::size_t k = 0; k < 3; ++k) out.normals[indices[t + k]] += weighted;
    }
    for (vec3& n : out.normals) n = unit_or_up(n);
    return out;
}

float unit_fit_scale(const RenderMesh& mesh) {
    const vec3 extent = mesh.bounds().max - mesh.bounds().min;
    const float longest = std::max({extent.x, extent.y, extent.z});
    return longest > 0.0f && std::isfinite(longest) ? 1.0f / longest : 1.0f;
}

}  // namespace mote::render

namespace mote::render {

bool MeshDesc::operator==(const MeshDesc& other) const {
    if (path != other.path || normals != other.normals || fit_to_unit != other.fit_to_unit) return false;
    if (geometry == other.geometry) return true;
    return geometry != nullptr && other.geometry != nullptr && geometry->same_content(*other.geometry);
}

}  // namespace mote::render
