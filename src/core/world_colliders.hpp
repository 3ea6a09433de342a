#pragma once
// The world's colliders as the World keeps them (slots with generations,
// like instances), and as one update of one emitter sees them: in its
// simulation space, at the update's start and end, with the particle's
// material combined in.

#include <cstdint>
#include <vector>

#include "mote/collider.hpp"
#include "mote/emitter_desc.hpp"
#include "mote/math.hpp"

#include "posed_set.hpp"

namespace mote::detail {

/// Every collider of a world (posed_set.hpp).
using ColliderSlot = PosedSlot<ColliderDesc>;
using ColliderSet = PosedSet<ColliderDesc, ColliderId>;

/// One collider for one update: its pose at the update's start (0) and end
/// (1) in the simulation space, and the surface as this emitter's particles
/// meet it.
struct PlacedCollider {
    ColliderDesc shape;
    ColliderId id;  // the World's handle, for hit events
    vec3 p0{0.0f}, p1{0.0f};
    quat q0{1.0f, 0.0f, 0.0f, 0.0f}, q1{1.0f, 0.0f, 0.0f, 0.0f};
    Aabb bounds;  // swept over the update, in the simulation space; infinite for a plane
    float restitution = 0.0f, static_friction = 0.0f, dynamic_friction = 0.0f;
    /// The pose at fraction `t` of the update (0 .. 1).
    vec3 position(float t) const;
    quat orientation(float t) const;
    /// The placed collider for the part [t0, t1] of this update.
    PlacedCollider part(float t0, float t1) const;
};

/// Where an update falls in its step: fractions of the colliders' motion.
struct StepSpan {
    float from = 0.0f;
    float to = 1.0f;
};

/// The colliders `collider` (an emitter's particle collider) meets in the
/// update `span` of the step, in the simulation space (`local`: the
/// emitter's frame, `frame` its transform). Written into `out`, reused.
void place_colliders(const ColliderSet& set, const Collider& collider, bool local, const Transform& frame,
                     StepSpan span, std::vector<PlacedCollider>& out);

}  // namespace mote::detail
