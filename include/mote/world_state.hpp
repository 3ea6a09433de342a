#pragma once
/// The complete state of a world, as plain data: what a snapshot file stores
/// so a run can be saved and resumed bit for bit, and what the editor keeps
/// to restore a scene when play stops.

#include <cstdint>
#include <memory>
#include <vector>

#include "mote/emitter_desc.hpp"
#include "mote/math.hpp"
#include "mote/stats.hpp"

namespace mote {

/// A per-particle column that exists only while its value is random.
struct OptionalFloats {
    bool stored = false;
    std::vector<float> values;
    bool operator==(const OptionalFloats&) const = default;
};

/// The same for whole numbers (version 7's colour tint and sub-emitter counts).
struct OptionalUints {
    bool stored = false;
    std::vector<std::uint32_t> values;
    bool operator==(const OptionalUints&) const = default;
};

/// One emitter's particles, one vector per attribute, all of the same size.
struct ParticleState {
    std::vector<float> x, y, z, vx, vy, vz, birth_time;
    std::vector<std::uint32_t> id;
    OptionalFloats lifetime, inv_mass, radius, restitution;
    // Version 7:
    OptionalFloats rotation{}, angular_velocity{}, size{};
    OptionalUints color{};        ///< packed RGBA8, as ParticleView::color
    OptionalUints sub_spawned{};  ///< children each particle has made (SubEmitterDesc::max_per_parent)
    bool operator==(const ParticleState&) const = default;
};

struct EmitterState {
    std::shared_ptr<EmitterDesc> desc;  ///< the shared desc the instance follows
    EmitterDesc active;                 ///< the version being simulated
    bool has_active = false;
    std::uint64_t ordinal = 0;  ///< creation ordinal: salts the random stream
    std::uint64_t stream_key = 0;
    PlaybackState state = PlaybackState::stopped;
    double clock = 0.0;
    double flow_carry = 0.0;
    double distance_carry = 0.0;  ///< version 7: fraction of a particle owed by rate over distance
    /// Version 7: where the emitter was at its last update, for rate over distance.
    vec3 last_position{0.0f};
    bool has_last_position = false;
    std::uint64_t next_spawn = 0;
    std::uint64_t total_spawned = 0;
    Transform transform;
    vec3 velocity{0.0f};
    ParticleState particles;
};

/// A world collider's pose between two steps. For a kinematic one the host
/// may have set where it goes (World::set_collider_transform) since the last
/// step: it moves from `from` to `to` over the next; a static one is at `to`.
struct ColliderPose {
    Transform from;  ///< where the last step left it
    Transform to;    ///< where it is at the end of the next step (World::collider_transform)
    bool operator==(const ColliderPose&) const = default;
};

struct WorldState {
    double accumulator = 0.0;
    std::uint64_t next_ordinal = 0;
    std::vector<EmitterState> emitters;  ///< in creation order
    /// The world's colliders' poses, in creation order (World::colliders()):
    /// a host that moves them keeps where it put them across a capture and
    /// restore. Empty: restoring leaves the colliders where they are.
    std::vector<ColliderPose> colliders;
};

}  // namespace mote
