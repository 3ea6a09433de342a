#include "light_buffer.hpp"

namespace mote::render {

void LightBuffer::create() {
    buffer_ = gl::make_buffer();
    texture_ = gl::make_texture();
    glBindBuffer(GL_TEXTURE_BUFFER, buffer_.get());
    glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(kMaxLights * sizeof(Light)), nullptr, GL_STREAM_DRAW);
    glBindTexture(GL_TEXTURE_BUFFER, texture_.get());
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, buffer_.get());
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void LightBuffer::upload(const LightList& lights) {
    count_ = static_cast<GLint>(lights.count());
    if (count_ == 0) return;
    glBindBuffer(GL_TEXTURE_BUFFER, buffer_.get());
    // Orphan last frame's storage so the driver never waits on the GPU.
    glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(kMaxLights * sizeof(Light)), nullptr, GL_STREAM_DRAW);
    glBufferSubData(GL_TEXTURE_BUFFER, 0, static_cast<GLsizeiptr>(lights.lights.size() * sizeof(Light)),
                    lights.lights.data());
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void LightBuffer::bind(GLuint program) const {
    glActiveTexture(GL_TEXTURE0 + kLightTextureUnit);
    glBindTexture(GL_TEXTURE_BUFFER, texture_.get());
    glActiveTexture(GL_TEXTURE0);
    glUniform1i(glGetUniformLocation(program, "u_lights"), kLightTextureUnit);
    glUniform1i(glGetUniformLocation(program, "u_light_count"), count_);
}

}  // namespace mote::render
