#pragma once
// The inter-collision phase behind one interface, so the world can swap the
// reference all-pairs loop for a broad-phase solver without touching the rest
// of the update. A solver instance belongs to one emitter instance and keeps
// its scratch memory (a grid, pair lists) between updates.
//
// One substep of an update with inter-collisions (contact_update.cpp):
//   predict            v += a h; x += v h; s = x               (contact_passes.cpp)
//   build              broad phase, at most once per substep: every substep of
//                      the first, later only when a particle moved past the skin
//   solve_positions    collision_iterations times, each followed by the boundary
//   derive             v += (x - s) / h, with the boundary's restitution
//   solve_velocities   restitution and resting contacts of the pairs that touched
// so velocities are the particles' motion (position-based dynamics, Mueller et
// al. 2007), and bounces come from the velocities before the substep.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "mote/world.hpp"

#include "kernels.hpp"
#include "particle_pool.hpp"
#include "solvers/pool_reorder.hpp"

namespace mote {
class TaskSystem;
}

namespace mote::detail {

struct PairImpulseLog;

/// The particles of one emitter as a collision pass sees them.
struct CollisionParticles {
    std::uint32_t count = 0;
    float* x = nullptr;
    float* y = nullptr;
    float* z = nullptr;
    /// During the position solve: the velocities predicted for the substep
    /// (read only); after `derive`: the particles' motion.
    float* vx = nullptr;
    float* vy = nullptr;
    float* vz = nullptr;
    /// The positions predicted for the substep, before the position passes:
    /// `derive` adds (x - s - t) / dt, the motion the contacts made, to the
    /// velocity, so a particle nothing touched keeps its velocity exactly.
    /// May be null for find_contacts.
    float* sx = nullptr;
    float* sy = nullptr;
    float* sz = nullptr;
    /// What the pushes that are no motion moved the particle by in the
    /// substep (cleared by predict).
    float* tx = nullptr;
    float* ty = nullptr;
    float* tz = nullptr;
    /// Per particle, for the substep: the walls touched, and kTeleported.
    std::uint32_t* flags = nullptr;
    ColumnRef inv_mass;
    ColumnRef radius;
    ColumnRef restitution;
    const std::uint8_t* dead = nullptr;  ///< non-zero: the particle takes no part
    /// Added to the sum of two radii to decide contact (points' contact distance).
    float contact_margin = 0.0f;
    /// Pairs closing slower than this do not bounce (WorldDesc::restitution_threshold).
    float restitution_threshold = 0.0f;
    /// The largest radius of any live particle, so a broad phase can size its cells.
    float max_radius = 0.0f;
    CollisionScheme scheme = CollisionScheme::gauss_seidel;
    float dt = 0.0f;  ///< the substep (unit: s)
    /// Old overlap (beyond what the substep's approach made) is pushed apart at
    /// most this fast (WorldDesc::max_depenetration_speed; unit: m/s).
    float max_depenetration_speed = 0.0f;
    /// Coulomb friction of a touching pair (pair_constraints.hpp): the
    /// coefficients the pair's materials combine to. 0: frictionless, and the
    /// position passes skip it.
    float static_friction = 0.0f;
    float dynamic_friction = 0.0f;
    /// A collision group of emitters of different materials: each particle's
    /// own coefficients (0 where its emitter has no friction between
    /// particles), combined per pair by combine_friction; null: every pair's
    /// are the two above. With them, static_friction above is the largest of
    /// the particles', so that it still tells whether any pair has friction.
    const float* particle_static_friction = nullptr;
    const float* particle_dynamic_friction = nullptr;
    /// Particles may die between two passes (a kill boundary): sweeps must check `dead`.
    bool may_die = true;
};

/// In CollisionParticles::flags: the particle was moved this substep by a
/// push that is no motion (an impact's; the amount is in t); the walls take
/// the low bits.
inline constexpr std::uint32_t kTeleported = 1u << 31;
inline constexpr std::uint32_t kWallBits = 63;

/// Two touching particles, by index, a < b.
struct Contact {
    std::uint32_t a = 0;
    std::uint32_t b = 0;
    bool operator==(const Contact&) const = default;
    auto operator<=>(const Contact&) const = default;
};

struct BuildRequest {
    Aabb bounds;          ///< holds every live particle
    float skin = 0.0f;    ///< positions may move by up to half of it before the next build
    bool reorder = true;  ///< the pool may be reordered (the update's first build)
};

class Solver {
public:
    virtual ~Solver() = default;
    virtual SolverKind kind() const = 0;

    /// Every pair of live particles closer than their contact distance,
    /// sorted, without changing anything. The oracle test compares solvers with it.
    virtual void find_contacts(const CollisionParticles& particles, std::vector<Contact>& contacts,
                               TaskSystem& tasks) = 0;

    /// Finds the pairs the next passes consider. Removes the particles
    /// flagged dead (every column moves with the rest) and may reorder the
    /// pool if `request.reorder`; returns how many were removed. Build the
    /// CollisionParticles view again after it.
    virtual std::uint32_t build(PoolColumns& columns, PoolReorder& reorder, const CollisionParticles& particles,
                                const BuildRequest& request, TaskSystem& tasks) = 0;

    /// Positions at the last build(), to measure how far particles moved
    /// since (null: the solver needs no rebuild).
    virtual const float* anchor(int axis) const = 0;

    /// As build(), for particles that are not one pool's (a collision
    /// group's, gathered from its emitters): the dead stay where they are
    /// (the passes skip them) and nothing is reordered.
    virtual void build_in_place(const CollisionParticles& particles, const BuildRequest& request,
                                TaskSystem& tasks) = 0;
    /// After build_in_place: the live particles in the broad phase's cell
    /// order (empty: the solver has none), for a caller that reorders them.
    virtual std::span<const std::uint32_t> cell_order() const = 0;

    /// Starts a substep: the next solve_positions() is its first.
    virtual void begin_substep() = 0;

    /// One pass over every touching pair: separate them. Returns the pairs touching.
    virtual std::uint32_t solve_positions(CollisionParticles& particles, TaskSystem& tasks) = 0;

    /// After the velocities were derived: restitution for the pairs that
    /// touched in the substep's position passes, and no resting pair left
    /// approaching. With `impulses`, the pairs' impulses for contact events
    /// are kept there (solvers/pair_impulses.hpp).
    virtual void solve_velocities(CollisionParticles& particles, TaskSystem& tasks, PairImpulseLog* impulses) = 0;
};

std::unique_ptr<Solver> make_solver(SolverKind kind);

}  // namespace mote::detail
