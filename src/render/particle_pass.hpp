#pragma once
// Draws one emitter's particles with a single instanced call, straight from
// the simulation's columns (x, y, z, ... as separate float arrays), and the
// outlines of their colliders.

#include <cstdint>
#include <string>
#include <vector>

#include "mote/render/renderer.hpp"

#include "frame_view.hpp"
#include "gl_objects.hpp"
#include "light_buffer.hpp"
#include "mesh_cache.hpp"
#include "meshes.hpp"
#include "textures.hpp"

namespace mote::render {

/// The GPU side of one emitter slot: a buffer holding one region per column,
/// each `capacity` floats long, so the attribute offsets only change when the
/// capacity grows.
struct EmitterBuffers {
    gl::Buffer columns;
    gl::VertexArray vertex_array;
    std::size_t capacity = 0;  ///< particles per column region
};

class ParticlePass {
public:
    /// Null program and `error` set when a shader fails.
    bool create(std::string& error);

    /// What a draw reads besides the emitter: textures, user meshes, the
    /// frame's lights (for lit meshes), and where problems go.
    struct Resources {
        TextureCache& textures;
        MeshCache& meshes;
        const LightBuffer& lights;
        RenderStats& stats;
        std::vector<std::string>& warnings;
    };
    /// Uploads the columns `draw` needs into `buffers` (one mapped write) and
    /// draws them. `with_radius` also uploads radii for collider outlines.
    void draw(const FrameView& frame, const EmitterDraw& draw, const RenderDesc& look, EmitterBuffers& buffers,
              bool with_radius, Resources& resources);
    /// The depth soft particles fade against from now on (0: none, they draw hard).
    void set_scene_depth(GLuint texture) { scene_depth_ = texture; }
    /// Outlines of the colliders uploaded by the last draw() into `buffers`.
    void draw_colliders(const FrameView& frame, const EmitterDraw& draw, EmitterBuffers& buffers, RenderStats& stats);

private:
    void upload(const EmitterDraw& draw, const RenderDesc& look, EmitterBuffers& buffers, bool sort, bool with_radius,
                const FrameView& frame, RenderStats& stats);
    void set_look_uniforms(const RenderDesc& look);
    // The mesh each particle is drawn with, and the factor its size is scaled by.
    const GpuMesh& shape_mesh(const RenderDesc& look, Resources& resources, float& fit);

    gl::Program program_;
    gl::Program collider_program_;
    GpuMesh quad_, cube_, sphere_, circle_;
    // Per-frame scratch, kept between frames: the back-to-front order of alpha-blended particles.
    std::vector<std::uint32_t> order_;
    std::vector<float> depth_;
    // Which columns the last upload filled (bit k = shaders::location::first_column + k).
    std::uint32_t uploaded_ = 0;
    GLuint scene_depth_ = 0;
};

}  // namespace mote::render
