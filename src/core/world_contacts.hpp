#pragma once
// Particles against the world's colliders (docs/physics.md, "World
// colliders"). Each particle's path over the (sub)step is swept against
// every collider whose box it meets, in the collider's frame, so one moving
// faster than a thin collider is thick is caught where it first touches.
//
// Without inter-collisions (after the fused pass): the particle is put
// where it touched and its velocity relative to the surface gets the
// bounce (the collider's restitution, none below the restitution
// threshold) and Coulomb friction as impulses: a tangential change of at
// most mu times the normal one, sticking below mu_s.
//
// With them (in the substeps, beside the boundary): positions are projected
// out after every position pass with positional friction (Macklin et al.
// 2014, "Unified particle physics for real-time applications", eq. 24): the
// tangential motion relative to the surface is cancelled while it is under
// mu_s times the push, else cut by mu_d times the push. An impact's push is
// no motion; after the velocities are derived it bounces as from the boundary.

#include <cstdint>
#include <vector>

#include "mote/events.hpp"

#include "collider_grid.hpp"
#include "kernels.hpp"
#include "measure.hpp"
#include "particle_pool.hpp"
#include "solvers/solver.hpp"
#include "world_colliders.hpp"

namespace mote {
class TaskSystem;
}

namespace mote::detail {

/// Hit events (mote/events.hpp) as the contacts record them, in the
/// simulation space; event_log.cpp turns them into the step's records.
/// One range's hits, in particle order: the first `room` kept, all counted.
struct RangeHits {
    std::vector<HitEvent> kept;
    std::uint32_t count = 0;
};
struct HitRecording {
    float threshold = 0.0f;  ///< impulses below it are not hits (N s)
    ColumnRef inv_mass;
    std::uint32_t room = 0;                    ///< most hits a range keeps
    std::uint32_t reserve = 0;                 ///< what a range's list grows to at once (no growth at every new peak)
    std::vector<RangeHits>* ranges = nullptr;  ///< one per range of kWorldContactRange, grown as needed
};
/// The substep path's candidate of one particle: its strongest contact of
/// the update (impulse 0: none yet).
struct PendingHit {
    float impulse = 0.0f;
    float normal_speed = 0.0f;
    vec3 position{0.0f};
    vec3 normal{0.0f};
    ColliderId collider;
};
inline constexpr std::uint32_t kWorldContactRange = 1u << 14;  ///< particles per range, whatever the thread count

struct WorldContactPass {
    const PlacedCollider* colliders = nullptr;
    float restitution_threshold = 0.0f;
    const ColliderGrid* grid = nullptr;  // over `colliders`' swept boxes
};

/// The update without inter-collisions: particles went from (sx, sy, sz) to
/// where the fused pass put them in `dt` under `acceleration`. Returns the
/// particles that touched a collider and the extent of those (where they
/// ended, their speed), which the fused pass measured before they moved.
struct FreeContactResult {
    std::uint32_t hits = 0;
    Extent extent;
};
FreeContactResult collide_free(ParticlePool& pool, ColumnRef radius, const float* sx, const float* sy, const float* sz,
                               const std::uint8_t* dead, float dt, vec3 acceleration, const WorldContactPass& pass,
                               vec3 origin, TaskSystem& tasks, const HitRecording* hits = nullptr);

/// Per particle, for a substep with inter-collisions: which collider it
/// touched (index + 1; 0: none) and its normal velocity into it before the
/// substep.
struct WorldContactScratch {
    std::vector<std::uint32_t> collider;
    std::vector<float> normal_speed;
    /// Hit events on: per particle, its strongest contact of the update
    /// (bounce_world keeps those at or over `hit_threshold`); else null.
    PendingHit* pending = nullptr;
    float hit_threshold = 0.0f;
    void fit(std::uint32_t capacity);
};

/// After a position pass of the substep (`first`: the substep's first,
/// which clears the scratch). Returns the particles it moved.
std::uint32_t project_world(CollisionParticles& p, const WorldContactPass& pass, WorldContactScratch& scratch,
                            bool first, TaskSystem& tasks);

/// After the substep's velocities were derived: the bounce of those that
/// touched a collider. Returns how many did.
std::uint32_t bounce_world(CollisionParticles& p, const WorldContactPass& pass, const WorldContactScratch& scratch,
                           TaskSystem& tasks);

}  // namespace mote::detail
