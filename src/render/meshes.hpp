#pragma once
// The geometry each particle instance is drawn with: a quad for sprites, a
// cube or sphere for mesh particles, a unit circle for collider outlines.
// Built once when the renderer is made.

#include <cstdint>
#include <vector>

#include "mote/math.hpp"

#include "gl_objects.hpp"

namespace mote::render {

struct MeshVertex {
    vec3 position{0.0f};  ///< unit size: quads and cubes span -0.5 .. 0.5, spheres have radius 0.5
    vec3 normal{0.0f, 0.0f, 1.0f};
    float u = 0.0f, v = 0.0f;  ///< v = 0 at the top, as image rows
};

struct MeshData {
    std::vector<MeshVertex> vertices;
    std::vector<std::uint16_t> indices;  ///< triangles, or line pairs for the circle
};

MeshData quad_mesh();
MeshData cube_mesh();
MeshData sphere_mesh(int slices, int stacks);
MeshData circle_lines(int segments);

/// A mesh uploaded once: its buffers stay bound to whatever vertex array
/// attach() is called on.
struct GpuMesh {
    gl::Buffer vertices;
    gl::Buffer indices;
    GLsizei index_count = 0;
    GLenum mode = GL_TRIANGLES;
    GLenum index_type = GL_UNSIGNED_SHORT;

    static GpuMesh upload(const MeshData& data, GLenum mode);
    /// Triangles with 32-bit indices, for user meshes of any size.
    static GpuMesh upload(const std::vector<MeshVertex>& vertices, const std::vector<std::uint32_t>& indices);
    /// Points the per-vertex attributes of the bound vertex array at this mesh.
    void attach() const;
};

}  // namespace mote::render
