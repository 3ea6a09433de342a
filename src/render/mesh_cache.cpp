#include "mesh_cache.hpp"

#include <vector>

namespace mote::render {
namespace {

GpuMesh upload(const RenderMesh& mesh, MeshNormals mode) {
    const LitVertices lit = lit_vertices(mesh, mode);
    std::vector<MeshVertex> vertices(lit.positions.size());
    for (std::size_t k = 0; k < vertices.size(); ++k) vertices[k] = {lit.positions[k], lit.normals[k], 0.0f, 0.0f};
    return GpuMesh::upload(vertices, lit.indices);
}

}  // namespace

const GpuMesh& MeshCache::get(const std::shared_ptr<const RenderMesh>& mesh, MeshNormals mode) {
    Entry& entry = entries_[{mesh.get(), mode}];
    // An expired entry at this address belonged to a mesh freed since: its
    // address was reused, so the buffers are stale.
    if (entry.mesh.expired() || entry.gpu.index_count == 0) {
        entry.mesh = mesh;
        entry.gpu = upload(*mesh, mode);
        ++uploads_;
    }
    entry.last_used = frame_;
    return entry.gpu;
}

void MeshCache::end_frame() {
    for (auto it = entries_.begin(); it != entries_.end();) {
        const bool unused = frame_ - it->second.last_used > kKeepFrames;
        it = it->second.mesh.expired() || unused ? entries_.erase(it) : std::next(it);
    }
    ++frame_;
}

}  // namespace mote::render
