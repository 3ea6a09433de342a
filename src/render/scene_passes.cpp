#include "scene_passes.hpp"

#include <algorithm>
#include <cstddef>

#include <glm/gtc/type_ptr.hpp>

#include "shader_sources.hpp"

namespace mote::render {

bool GroundPass::create(std::string& error) {
    program_ = gl::link_program("ground", shaders::ground_vertex, shaders::ground_fragment, shaders::lighting, error);
    if (!program_) return false;
    // Counter-clockwise seen from above.
    const float square[] = {-1, 0, -1, -1, 0, 1, 1, 0, 1, -1, 0, -1, 1, 0, 1, 1, 0, -1};
    vertices_ = gl::make_buffer();
    vertex_array_ = gl::make_vertex_array();
    glBindVertexArray(vertex_array_.get());
    glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
    glBufferData(GL_ARRAY_BUFFER, sizeof square, square, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    glBindVertexArray(0);
    return true;
}

void GroundPass::draw(const FrameView& frame, const GroundDesc& ground, const LightBuffer& lights, RenderStats& stats) {
    const GLuint prog = program_.get();
    glUseProgram(prog);
    auto u = [&](const char* name) { return glGetUniformLocation(prog, name); };
    glUniformMatrix4fv(u("u_view_proj"), 1, GL_FALSE, glm::value_ptr(frame.view_proj));
    glUniform1f(u("u_half_size"), ground.half_size);
    glUniform1f(u("u_height"), ground.height);
    glUniform3fv(u("u_albedo"), 1, glm::value_ptr(ground.color));
    glUniform1f(u("u_ambient"), ground.ambient);
    glUniform3fv(u("u_eye"), 1, glm::value_ptr(frame.eye));
    lights.bind(prog);
    // Pushed back a little so the grid lines on the same plane stay in front.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    glBindVertexArray(vertex_array_.get());
    glDrawArrays(GL_TRIANGLES, 0, 6);
    ++stats.draw_calls;
    glBindVertexArray(0);
    glDisable(GL_POLYGON_OFFSET_FILL);
}

bool LinePass::create(std::string& error) {
    program_ = gl::link_program("line", shaders::line_vertex, shaders::line_fragment, error);
    if (!program_) return false;
    vertices_ = gl::make_buffer();
    vertex_array_ = gl::make_vertex_array();
    glBindVertexArray(vertex_array_.get());
    glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
    const auto stride = static_cast<GLsizei>(sizeof(LineVertex));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(LineVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(LineVertex, color)));
    glBindVertexArray(0);
    return true;
}

void LinePass::draw(const FrameView& frame, const LineList& lines, RenderStats& stats) {
    if (lines.vertices.empty()) return;
    glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
    const std::size_t n = lines.vertices.size();
    if (n > capacity_) {
        capacity_ = std::max<std::size_t>(n, 2 * capacity_);
        ++stats.buffer_growths;
    }
    // Orphan last frame's storage, then fill: the driver never waits on the GPU.
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity_ * sizeof(LineVertex)), nullptr, GL_STREAM_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(n * sizeof(LineVertex)), lines.vertices.data());
    const GLuint prog = program_.get();
    glUseProgram(prog);
    glUniformMatrix4fv(glGetUniformLocation(prog, "u_view_proj"), 1, GL_FALSE, glm::value_ptr(frame.view_proj));
    glUniform1i(glGetUniformLocation(prog, "u_decode"), frame.srgb_output ? 1 : 0);
    glBindVertexArray(vertex_array_.get());
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(n));
    ++stats.draw_calls;
    glBindVertexArray(0);
}

}  // namespace mote::render
