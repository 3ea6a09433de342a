#pragma once
// The passes around the particles: the lit ground plane and the debug lines.

#include <string>

#include "mote/render/debug_lines.hpp"
#include "mote/render/renderer.hpp"
#include "mote/render/view_desc.hpp"

#include "frame_view.hpp"
#include "gl_objects.hpp"
#include "light_buffer.hpp"

namespace mote::render {

class GroundPass {
public:
    bool create(std::string& error);
    void draw(const FrameView& frame, const GroundDesc& ground, const LightBuffer& lights, RenderStats& stats);

private:
    gl::Program program_;
    gl::Buffer vertices_;
    gl::VertexArray vertex_array_;
};

/// Uploads a LineList (one orphaning glBufferData of the kept capacity, then
/// one glBufferSubData) and draws it in one call.
class LinePass {
public:
    bool create(std::string& error);
    void draw(const FrameView& frame, const LineList& lines, RenderStats& stats);

private:
    gl::Program program_;
    gl::Buffer vertices_;
    gl::VertexArray vertex_array_;
    std::size_t capacity_ = 0;  ///< vertices the buffer holds
};

}  // namespace mote::render
