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
    float height = 0.0f;      ///< (unit: m, finite)
    float half_size = 12.0f;  ///< half the edge length (unit: m, > 0)
    /// Albedo (linear RGB, each 0 .. 1); the default shows as sRGB (0.32,
    /// 0.33, 0.36), the grey files before version 6 drew.
    vec3 color{0.084f, 0.089f, 0.107f};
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

/// How the frame's light becomes pixel values (version 6).
enum class ToneMap : std::uint8_t {
    clamp,     ///< values over 1 clip to white
    reinhard,  ///< c / (1 + c): never clips, flattens highlights
    aces,      ///< the ACES filmic curve (Narkowicz's fit): contrast kept, highlights roll off
};

/// The frame is lit and blended in linear light; this says how it is written
/// out. Version 5 files read with `srgb` off: they were drawn that way.
struct OutputDesc {
    /// Encode with the sRGB transfer curve, as displays and PNG viewers
    /// expect. Off writes linear values straight to 8 bits (before version 6).
    bool srgb = true;
    /// Draw into a half-float target so additive glows may pass 1, then tone
    /// map; off, every blend clamps to [0, 1] as it happens.
    bool hdr = false;
    ToneMap tone_map = ToneMap::aces;  ///< hdr only
    float exposure = 1.0f;             ///< hdr only: light scaled by this before the tone map (> 0)
    bool operator==(const OutputDesc&) const = default;
};

struct ViewDesc {
    OrbitCamera camera;
    /// Clear colour (linear RGB, each 0 .. 1); the default shows as sRGB
    /// (0.06, 0.065, 0.08), the near-black files before version 6 drew.
    vec3 background{0.0049f, 0.0054f, 0.0072f};
    GroundDesc ground;
    DebugDrawDesc debug;
    OutputDesc output;
    bool operator==(const ViewDesc&) const = default;
};

/// The view scene files before version 6 drew with, which they read as:
/// linear output, and the default background and ground colours of then.
inline ViewDesc version5_view() {
    ViewDesc v;
    v.output.srgb = false;
    v.background = {0.06f, 0.065f, 0.08f};
    v.ground.color = {0.32f, 0.33f, 0.36f};
    return v;
}

/// Problems in the view settings, with paths such as "camera.distance".
std::vector<Problem> validate(const ViewDesc& view, const std::string& prefix = "");

}  // namespace mote::render
