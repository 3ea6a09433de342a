#pragma once
// Kill and trigger volumes as the World keeps them (slots with generations,
// like colliders), and as one update of one emitter sees them: in its
// simulation space, at the update's start and end.

#include <cstdint>
#include <vector>

#include "mote/collider.hpp"
#include "mote/volume.hpp"

#include "world_colliders.hpp"

namespace mote::detail {

/// Every volume of a world (posed_set.hpp).
using VolumeSlot = PosedSlot<VolumeDesc>;
using VolumeSet = PosedSet<VolumeDesc, VolumeId>;

/// One volume for one update, in the simulation space.
struct PlacedVolume {
    VolumeId id;
    VolumeKind kind = VolumeKind::trigger;
    ColliderDesc shape;  // the same shape as a collider, for the shared signed distances
    vec3 p0{0.0f}, p1{0.0f};
    quat q0{1.0f, 0.0f, 0.0f, 0.0f}, q1{1.0f, 0.0f, 0.0f, 0.0f};
    Aabb bounds;  // swept over the update
    /// Whether `p` is inside at the update's start (`end` false) or end.
    bool contains(vec3 p, bool end) const;
    /// The first point of the way from a to b (both outside at the end
    /// pose) inside the volume there; false if the way misses it.
    bool crossed(vec3 a, vec3 b, vec3& entry) const;
};

/// The volumes an emitter with `volume_mask` meets in the update `span` of
/// the step, in its simulation space. Written into `out`, reused.
void place_volumes(const VolumeSet& set, std::uint32_t volume_mask, bool local, const Transform& frame, StepSpan span,
                   std::vector<PlacedVolume>& out);

}  // namespace mote::detail
