#include "mote/render/camera.hpp"

#include <cmath>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

namespace mote::render {

vec3 eye_position(const OrbitCamera& camera) {
    const float c = std::cos(camera.pitch);
    const vec3 offset{c * std::sin(camera.yaw), std::sin(camera.pitch), c * std::cos(camera.yaw)};
    return camera.target + camera.distance * offset;
}

glm::mat4 view_matrix(const OrbitCamera& camera) {
    return glm::lookAt(eye_position(camera), camera.target, vec3{0.0f, 1.0f, 0.0f});
}

glm::mat4 projection_matrix(const OrbitCamera& camera, float aspect) {
    return glm::perspective(camera.fov_y, aspect, camera.near_plane, camera.far_plane);
}

vec3 project_to_pixel(const OrbitCamera& camera, vec3 world, int width, int height) {
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const glm::vec4 clip = projection_matrix(camera, aspect) * view_matrix(camera) * glm::vec4(world, 1.0f);
    const vec3 ndc = vec3(clip) / clip.w;
    const float w = static_cast<float>(width), h = static_cast<float>(height);
    const float depth = clip.w > 0.0f ? 0.5f * ndc.z + 0.5f : -1.0f;
    return {(0.5f * ndc.x + 0.5f) * w, (0.5f - 0.5f * ndc.y) * h, depth};
}

}  // namespace mote::render
