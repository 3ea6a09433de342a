#pragma once
/// Which emitters the camera can see (thesis 5.4.2: an emitter's bounds tell
/// whether its simulation is on screen and must be drawn). Plain math, no
/// OpenGL: the renderer culls with it and a host's own renderer may too.

#include <array>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "mote/emitter_desc.hpp"
#include "mote/math.hpp"
#include "mote/render/render_desc.hpp"

namespace mote::render {

/// The six planes of a view-projection matrix's clip volume (Gribb and
/// Hartmann), each a x + b y + c z + d >= 0 inside, in world space.
struct Frustum {
    std::array<glm::vec4, 6> planes{};

    static Frustum of(const glm::mat4& view_proj);
    /// False only when the whole box lies outside one plane: a box that
    /// straddles a corner outside the view is kept (conservative).
    bool intersects(const Aabb& box) const;
};

/// How far past its particles' centres a look may draw: half the largest
/// size a particle can take (its size curves' peaks, per axis and by speed,
/// the emitter's largest size multiplier, the collider's largest radius when
/// sized by it), any rotation, plus the velocity stretch at
/// `max_speed` (m/s). (unit: m)
float drawn_reach(const RenderDesc& look, const EmitterDesc* emitter, float max_speed);

/// `bounds` grown by `reach` on every side.
Aabb grown(const Aabb& bounds, float reach);

}  // namespace mote::render
