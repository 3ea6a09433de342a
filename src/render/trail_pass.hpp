#pragma once
// Draws every emitter's trails or ribbons: per emitter slot a TrailHistory
// (trails only), the strips built on the CPU into kept scratch, one upload
// and one GL_TRIANGLE_STRIP draw.

#include <cstddef>
#include <string>
#include <vector>

#include "mote/render/renderer.hpp"
#include "mote/render/trail_history.hpp"
#include "mote/render/trail_strips.hpp"

#include "frame_view.hpp"
#include "gl_objects.hpp"

namespace mote::render {

class TrailPass {
public:
    /// Null program and `error` set when a shader fails.
    bool create(std::string& error);

    /// Slots for `count` emitters (kept when fewer are drawn).
    void reserve(std::size_t count);
    /// Records emitter slot k's history and draws its trails or ribbons
    /// (nothing when the look's trail mode is none: the slot's history is
    /// forgotten, so turning trails on again starts clean).
    void draw(const FrameView& frame, std::size_t k, const EmitterDraw& draw, const RenderDesc& look,
              RenderStats& stats);

private:
    struct Slot {
        TrailHistory history;
        TrailStrips strips;
        gl::Buffer buffer;
        gl::VertexArray vertex_array;
        std::size_t capacity = 0;  ///< vertices the buffer holds
    };
    void upload(Slot& slot, RenderStats& stats);

    gl::Program program_;
    std::vector<Slot> slots_;
};

}  // namespace mote::render
