#pragma once
// The frame's lights on the GPU: one buffer of kMaxLights Light records read
// through a buffer texture (GL 3.3 core: samplerBuffer + texelFetch), so the
// ground and mesh shaders loop over thousands of lights where uniform arrays
// held 32. Storage is made once at kMaxLights; each frame orphans it and
// writes the lights in use.

#include "gl_objects.hpp"
#include "lights.hpp"

namespace mote::render {

/// The texture unit the light buffer is bound to while a pass draws.
inline constexpr GLint kLightTextureUnit = 3;

class LightBuffer {
public:
    void create();
    void upload(const LightList& lights);
    /// Binds the buffer texture to kLightTextureUnit and sets the program's
    /// u_lights and u_light_count (the program must be in use).
    void bind(GLuint program) const;

private:
    gl::Buffer buffer_;
    gl::Texture texture_;
    GLint count_ = 0;
};

}  // namespace mote::render
