#pragma once
/// The orbit camera: plain data a scene stores, so that a headless render and
/// the editor show the same view. Right-handed, y up, as the core.

#include <glm/mat4x4.hpp>

#include "mote/math.hpp"

namespace mote::render {

struct OrbitCamera {
    vec3 target{0.0f, 1.5f, 0.0f};  ///< the point looked at and orbited (unit: m)
    float distance = 9.0f;          ///< from target to eye (unit: m, > 0)
    /// Turn about +y; 0 puts the eye on +z looking towards -z, positive turns
    /// the eye towards +x. (unit: rad, finite)
    float yaw = 0.6f;
    /// Elevation above the target's horizontal plane (unit: rad, strictly
    /// inside -pi/2 .. pi/2 so "up" stays defined).
    float pitch = 0.35f;
    float fov_y = 0.785398f;   ///< vertical field of view (unit: rad, 0 .. pi exclusive); 45 degrees
    float near_plane = 0.05f;  ///< (unit: m, > 0)
    float far_plane = 200.0f;  ///< (unit: m, > near_plane)
    bool operator==(const OrbitCamera&) const = default;
};

/// Where the eye is.
vec3 eye_position(const OrbitCamera& camera);
/// World to view space.
glm::mat4 view_matrix(const OrbitCamera& camera);
/// View to clip space for a viewport of `aspect` = width / height.
glm::mat4 projection_matrix(const OrbitCamera& camera, float aspect);

/// Where a world point lands in a viewport of width x height pixels, origin
/// at the top-left (as in an image); z is the depth in [0, 1]. Points behind
/// the eye get z outside [0, 1]. Tests use it to find where particles are.
vec3 project_to_pixel(const OrbitCamera& camera, vec3 world, int width, int height);

}  // namespace mote::render
