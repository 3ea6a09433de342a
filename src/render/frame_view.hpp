#pragma once
// The camera quantities every pass of one frame needs, computed once.

#include <glm/mat4x4.hpp>

#include "mote/math.hpp"
#include "mote/render/camera.hpp"

namespace mote::render {

struct FrameView {
    glm::mat4 view_proj{1.0f};
    vec3 eye{0.0f};
    vec3 right{1.0f, 0.0f, 0.0f};  ///< the camera's axes in the world
    vec3 up{0.0f, 1.0f, 0.0f};
    vec3 forward{0.0f, 0.0f, -1.0f};  ///< looking direction
    float near_plane = 0.1f, far_plane = 100.0f;
    /// ViewDesc::output.srgb: PNG textures and debug colours are display
    /// (sRGB) colours, decoded to linear light when the output encodes them
    /// again, read as they are when it writes linear values (before version 6).
    bool srgb_output = true;

    static FrameView of(const OrbitCamera& camera, int width, int height) {
        FrameView f;
        const glm::mat4 view = view_matrix(camera);
        const float aspect = static_cast<float>(width) / static_cast<float>(height > 0 ? height : 1);
        f.view_proj = projection_matrix(camera, aspect) * view;
        f.eye = eye_position(camera);
        f.right = {view[0][0], view[1][0], view[2][0]};
        f.up = {view[0][1], view[1][1], view[2][1]};
        f.forward = -vec3{view[0][2], view[1][2], view[2][2]};
        f.near_plane = camera.near_plane;
        f.far_plane = camera.far_plane;
        return f;
    }
};

}  // namespace mote::render
