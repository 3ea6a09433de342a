#pragma once
/// What an emitter instance did in the last World::step, read-only
/// (the thesis's Status tab).

#include <cstdint>

#include "mote/math.hpp"

namespace mote {

enum class PlaybackState : std::uint8_t { stopped, playing, paused };

/// Wall-clock time of each phase, summed over the updates of the last step.
struct PhaseTimes {
    double spawn_ms = 0.0;
    double integrate_ms = 0.0;  ///< forces, integration and ageing (the dead are flagged on the way)
    double collide_ms = 0.0;    ///< inter-collisions
    double boundary_ms = 0.0;
    double compact_ms = 0.0;  ///< removing the dead
    double stats_ms = 0.0;    ///< max distance, max speed, bounds
    double total_ms() const { return spawn_ms + integrate_ms + collide_ms + boundary_ms + compact_ms + stats_ms; }
};

struct EmitterStats {
    PlaybackState state = PlaybackState::stopped;
    std::uint32_t alive = 0;          ///< live particles now
    std::uint32_t spawned = 0;        ///< spawned during the last step (all its updates)
    std::uint32_t killed = 0;         ///< died during the last step (lifetime, kill boundary, max particles)
    std::uint64_t total_spawned = 0;  ///< since the last play from stopped
    /// Emission time the per-update caps skipped during the last step, in the
    /// emitter's clock (kMaxCyclesPerUpdate, kMaxShotsPerUpdate; unit: s)
    double dropped_time = 0.0;
    std::uint32_t updates = 0;              ///< updates the last step ran for this instance
    std::uint32_t inter_collisions = 0;     ///< touching pairs resolved in the last update
    std::uint32_t boundary_collisions = 0;  ///< boundary hits (bounces and kills) in the last update
    std::uint32_t collider_hits = 0;        ///< particles touching a world collider in the last update
    /// Substeps of the last update with inter-collisions: collision_substeps,
    /// or more for fast particles (WorldSettings::max_collision_substeps).
    std::uint32_t substeps = 0;
    /// The closing speed up to which any head-on pair of the last update met
    /// in a substep: 2 (r_a + r_b) x substeps / dt for its smallest pair.
    /// Below twice max_speed, the substep cap held (unit: m/s)
    float safe_closing_speed = 0.0f;
    float max_distance = 0.0f;   ///< furthest particle from the emitter (unit: m)
    float max_speed = 0.0f;      ///< (unit: m/s)
    Aabb bounds;                 ///< world-space box around the live particles (see BoundsMethod)
    double total_time = 0.0;     ///< emitter time since play, time multiplier applied (unit: s)
    bool emitting = false;       ///< playing, past the start delay and not finished
    vec3 parent_position{0.0f};  ///< the instance transform's position (unit: m)
    vec3 parent_velocity{0.0f};  ///< as set by the host (unit: m/s)
    PhaseTimes phases;
};

}  // namespace mote
