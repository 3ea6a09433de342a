#include "light_buffer.hpp"

#include <algorithm>

namespace mote::render {

void LightBuffer::make(Store& store, GLenum format, std::size_t bytes) {
    store.buffer = gl::make_buffer();
    store.texture = gl::make_texture();
    store.capacity = bytes;
    glBindBuffer(GL_TEXTURE_BUFFER, store.buffer.get());
    glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(bytes), nullptr, GL_STREAM_DRAW);
    glBindTexture(GL_TEXTURE_BUFFER, store.texture.get());
    glTexBuffer(GL_TEXTURE_BUFFER, format, store.buffer.get());
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void LightBuffer::fill(Store& store, GLenum format, const void* data, std::size_t bytes) {
    if (bytes == 0) return;
    glBindBuffer(GL_TEXTURE_BUFFER, store.buffer.get());
    // Orphan last frame's storage so the driver never waits on the GPU; grow
    // geometrically past the largest frame seen.
    if (bytes > store.capacity) store.capacity = std::max(bytes, 2 * store.capacity);
    glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(store.capacity), nullptr, GL_STREAM_DRAW);
    glBufferSubData(GL_TEXTURE_BUFFER, 0, static_cast<GLsizeiptr>(bytes), data);
    // Re-attached: a buffer texture's size is its buffer's at attachment.
    glBindTexture(GL_TEXTURE_BUFFER, store.texture.get());
    glTexBuffer(GL_TEXTURE_BUFFER, format, store.buffer.get());
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void LightBuffer::create() {
    make(lights_, GL_RGBA32F, kMaxLights * sizeof(Light));
    make(tiles_, GL_RG32I, std::size_t{4096} * 2 * sizeof(std::int32_t));
    make(index_, GL_R32I, std::size_t{4096} * sizeof(std::int32_t));
}

void LightBuffer::upload(const LightList& lights, const glm::mat4& view_proj, int width, int height) {
    count_ = static_cast<GLint>(lights.count());
    if (count_ == 0) return;
    fill(lights_, GL_RGBA32F, lights.lights.data(), lights.lights.size() * sizeof(Light));
    bins_.build(lights, view_proj, width, height);
    if (!bins_.binned) return;
    fill(tiles_, GL_RG32I, bins_.ranges.data(), bins_.ranges.size() * sizeof(std::int32_t));
    fill(index_, GL_R32I, bins_.indices.data(), bins_.indices.size() * sizeof(std::int32_t));
}

void LightBuffer::bind(GLuint program) const {
    const auto attach = [](GLint unit, const Store& store) {
        glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
        glBindTexture(GL_TEXTURE_BUFFER, store.texture.get());
    };
    attach(kLightTextureUnit, lights_);
    attach(kLightTilesTextureUnit, tiles_);
    attach(kLightIndexTextureUnit, index_);
    glActiveTexture(GL_TEXTURE0);
    auto u = [&](const char* name) { return glGetUniformLocation(program, name); };
    glUniform1i(u("u_lights"), kLightTextureUnit);
    glUniform1i(u("u_light_tiles"), kLightTilesTextureUnit);
    glUniform1i(u("u_light_index"), kLightIndexTextureUnit);
    glUniform1i(u("u_light_count"), count_);
    glUniform1i(u("u_light_binned"), count_ > 0 && bins_.binned ? 1 : 0);
    glUniform1i(u("u_light_tile_columns"), bins_.columns);
    glUniform1i(u("u_light_tile_size"), kLightTileSize);
}

}  // namespace mote::render
