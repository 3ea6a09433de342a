#pragma once
/// Settings of a whole view rather than one emitter: the camera, the
/// background, the ground plane that particle lights fall on, and which debug
/// geometry to draw. Plain data, stored with a scene.

#include "mote/math.hpp"
#include "mote/render/camera.hpp"
#include "mote/validate.hpp"

namespace mote::render {

/// A square ground plane at y = height, lit by the particle lights.
struct GroundDesc {
    bool visible = true;
    float height = 0.0f;              ///< (unit: m, finite)
    float half_size = 12.0f;          ///< half the edge length (unit: m, > 0)
    vec3 color{0.32f, 0.33f, 0.36f};  ///< albedo (linear RGB, each 0 .. 1)
    /// Light the ground gets with no particle light, as a fraction of its
    /// albedo (0 .. 1).
    float ambient = 0.35f;
    bool operator==(const GroundDesc&) const = default;
};

/// Debug geometry, each switchable (thesis 5.3: colliders, boundaries and
/// shapes "render debug geometry for a proper visual feedback").
struct DebugDrawDesc {
    bool colliders = false;       ///< a circle of the collider radius around each particle (sphere colliders)
    bool boundary = true;         ///< plane (a grid patch), sphere or box; and the world colliders
    bool spawn_shape = true;      ///< point, circle, ring, sphere, hollow sphere, box
    bool bounds = false;          ///< each emitter's simulation bounds (EmitterStats::bounds)
    bool ground_grid = true;      ///< lines every `grid_spacing` on y = ground height
    bool axes = true;             ///< x red, y green, z blue at the origin, `axes_length` long
    float grid_spacing = 1.0f;    ///< (unit: m, > 0)
    float grid_half_size = 6.0f;  ///< (unit: m, > 0; at most 1000 lines per direction)
    float axes_length = 1.0f;     ///< (unit: m, > 0)
    /// Half the size of the grid patch drawn for a plane boundary, centred on
    /// the point of the plane nearest the emitter. (unit: m, > 0)
    float plane_patch_half_size = 3.0f;
    bool operator==(const DebugDrawDesc&) const = default;
};

struct ViewDesc {
    OrbitCamera camera;
    vec3 background{0.06f, 0.065f, 0.08f};  ///< clear colour (linear RGB, each 0 .. 1)
    GroundDesc ground;
    DebugDrawDesc debug;
    bool operator==(const ViewDesc&) const = default;
};

/// Problems in the view settings, with paths such as "camera.distance".
std::vector<Problem> validate(const ViewDesc& view, const std::string& prefix = "");

}  // namespace mote::render
