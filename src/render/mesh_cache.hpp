#pragma once
// User meshes on the GPU: each distinct RenderMesh (by identity) and normals
// mode is uploaded once, on the first frame that draws it, and dropped when
// the mesh is gone or no frame has drawn it for a while. A frame that draws
// the same meshes as the last uploads nothing.

#include <cstdint>
#include <map>
#include <memory>
#include <utility>

#include "mote/render/render_mesh.hpp"

#include "meshes.hpp"

namespace mote::render {

class MeshCache {
public:
    /// Frames an unused mesh is kept before its buffers are freed.
    static constexpr std::uint64_t kKeepFrames = 120;

    /// The uploaded mesh of `mesh` lit with `mode`; uploads it if needed.
    const GpuMesh& get(const std::shared_ptr<const RenderMesh>& mesh, MeshNormals mode);
    /// Ends a frame: frees meshes that no longer exist or went unused.
    void end_frame();

    std::size_t size() const { return entries_.size(); }
    std::uint64_t uploads() const { return uploads_; }

private:
    struct Entry {
        std::weak_ptr<const RenderMesh> mesh;
        GpuMesh gpu;
        std::uint64_t last_used = 0;
    };
    std::map<std::pair<const RenderMesh*, MeshNormals>, Entry> entries_;
    std::uint64_t frame_ = 0;
    std::uint64_t uploads_ = 0;
};

}  // namespace mote::render
