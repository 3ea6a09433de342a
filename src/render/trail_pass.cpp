// The GPU half of trails: vertices (position and colour) built by
// TrailStrips, uploaded with one invalidating map like the particle columns,
// drawn as a single strip with the look's blending. Trails test depth but do
// not write it, as sprites do, so they never cut holes in the particles.

#include "trail_pass.hpp"

#include <algorithm>
#include <cstring>

#include <glm/gtc/type_ptr.hpp>

#include "shader_sources.hpp"

namespace mote::render {
namespace {
constexpr std::size_t kMinVertices = 1024;
}

bool TrailPass::create(std::string& error) {
    program_ = gl::link_program("trail", shaders::trail_vertex, shaders::trail_fragment, error);
    return static_cast<bool>(program_);
}

void TrailPass::reserve(std::size_t count) {
    if (slots_.size() < count) slots_.resize(count);
}

void TrailPass::upload(Slot& slot, RenderStats& stats) {
    const std::span<const TrailVertex> vertices = slot.strips.vertices();
    if (!slot.buffer) {
        slot.buffer = gl::make_buffer();
        slot.vertex_array = gl::make_vertex_array();
        glBindVertexArray(slot.vertex_array.get());
        glBindBuffer(GL_ARRAY_BUFFER, slot.buffer.get());
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(TrailVertex),
                              reinterpret_cast<const void*>(offsetof(TrailVertex, position)));
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(TrailVertex),
                              reinterpret_cast<const void*>(offsetof(TrailVertex, color)));
    }
    glBindVertexArray(slot.vertex_array.get());
    glBindBuffer(GL_ARRAY_BUFFER, slot.buffer.get());
    if (vertices.size() > slot.capacity) {
        std::size_t capacity = std::max(slot.capacity, kMinVertices);
        while (capacity < vertices.size()) capacity *= 2;
        slot.capacity = capacity;
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity * sizeof(TrailVertex)), nullptr, GL_STREAM_DRAW);
        ++stats.buffer_growths;
    }
    void* mapped = glMapBufferRange(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(vertices.size_bytes()),
                                    GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT);
    if (mapped != nullptr) {
        std::memcpy(mapped, vertices.data(), vertices.size_bytes());
        glUnmapBuffer(GL_ARRAY_BUFFER);
    }
}

void TrailPass::draw(const FrameView& frame, std::size_t k, const EmitterDraw& draw, const RenderDesc& look,
                     RenderStats& stats) {
    Slot& slot = slots_[k];
    const TrailMode mode = look.trail.mode;
    if (mode != TrailMode::trail) slot.history.clear();
    if (mode == TrailMode::none) return;
    const ParticleView& p = draw.particles;
    if (mode == TrailMode::trail) {
        slot.history.update(p, look.trail);
        slot.strips.build_trails(slot.history, p, look, frame.eye);
    } else {
        slot.strips.build_ribbons(p, look, frame.eye);
    }
    const std::size_t count = slot.strips.vertices().size();
    if (count == 0) return;
    upload(slot, stats);

    glUseProgram(program_.get());
    glUniformMatrix4fv(glGetUniformLocation(program_.get(), "u_view_proj"), 1, GL_FALSE,
                       glm::value_ptr(frame.view_proj));
    glEnable(GL_BLEND);
    if (look.blending == Blending::alpha) {
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    } else {
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE, GL_ZERO, GL_ONE);
    }
    glDepthMask(GL_FALSE);
    glDisable(GL_CULL_FACE);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, static_cast<GLsizei>(count));
    ++stats.draw_calls;
    ++stats.trail_draws;
    stats.trail_vertices += static_cast<std::uint32_t>(count);
    stats.trail_strips += static_cast<std::uint32_t>(slot.strips.strips());
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glBindVertexArray(0);
}

}  // namespace mote::render
