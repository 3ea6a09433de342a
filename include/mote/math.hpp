#pragma once
/// Vector types Mote uses in its API. glm is the math library the renderer
/// and most C++ engines already use, so a host can pass its values through.
/// Units everywhere: metres, seconds, kilograms. Right-handed, y up.

#define GLM_FORCE_XYZW_ONLY
#include <glm/ext/quaternion_float.hpp>
#include <glm/ext/quaternion_geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace mote {

using vec3 = glm::vec3;
using vec4 = glm::vec4;
using quat = glm::quat;

/// An axis-aligned box. Empty when min > max on any axis.
struct Aabb {
    vec3 min{0.0f};
    vec3 max{0.0f};
    bool operator==(const Aabb&) const = default;
};

/// Where an emitter instance sits in the world.
struct Transform {
    vec3 position{0.0f};                       ///< (unit: m)
    quat orientation{1.0f, 0.0f, 0.0f, 0.0f};  ///< unit quaternion (w, x, y, z)
    bool operator==(const Transform&) const = default;
};

}  // namespace mote
