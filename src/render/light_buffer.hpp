#pragma once
// The frame's lights on the GPU: one buffer of kMaxLights Light records read
// through a buffer texture (GL 3.3 core: samplerBuffer + texelFetch), so the
// ground and mesh shaders loop over thousands of lights where uniform arrays
// held 32, and the lights binned into screen tiles (light_tiles.hpp) in two
// integer buffer textures, so each pixel walks only its tile's lights.
// Storage is made once at kMaxLights for the lights and grown for the bins;
// each frame orphans it and writes what the frame uses.

#include "gl_objects.hpp"
#include "light_tiles.hpp"
#include "lights.hpp"

namespace mote::render {

/// The texture units the light buffers are bound to while a pass draws:
/// the lights, the tiles' ranges, the lights by tile.
inline constexpr GLint kLightTextureUnit = 3;
inline constexpr GLint kLightTilesTextureUnit = 4;
inline constexpr GLint kLightIndexTextureUnit = 5;

class LightBuffer {
public:
    void create();
    /// Uploads the lights and their bins for a `width` x `height` viewport.
    void upload(const LightList& lights, const glm::mat4& view_proj, int width, int height);
    /// Binds the buffer textures and sets the program's light uniforms (the
    /// program must be in use).
    void bind(GLuint program) const;

private:
    struct Store {
        gl::Buffer buffer;
        gl::Texture texture;
        std::size_t capacity = 0;  ///< bytes
    };
    static void make(Store& store, GLenum format, std::size_t bytes);
    static void fill(Store& store, GLenum format, const void* data, std::size_t bytes);

    Store lights_, tiles_, index_;
    LightTiles bins_;
    GLint count_ = 0;
};

}  // namespace mote::render
