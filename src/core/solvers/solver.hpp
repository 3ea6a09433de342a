#pragma once
// The inter-collision phase behind one interface, so the world can swap the
// reference all-pairs loop for a broad-phase solver without touching the rest
// of the update. A solver instance belongs to one emitter instance and keeps
// its scratch memory (a grid) between updates.
//
// An update calls prepare() once, then sweep() once per collision iteration,
// with the boundary applied after each sweep.

#include <cstdint>
#include <memory>
#include <vector>

#include "kernels.hpp"
#include "mote/world.hpp"
#include "particle_pool.hpp"

namespace mote {
class TaskSystem;
}

namespace mote::detail {

/// The particles of one emitter as a collision pass sees them.
struct CollisionParticles {
    std::uint32_t count = 0;
    float* x = nullptr;
    float* y = nullptr;
    float* z = nullptr;
    float* vx = nullptr;
    float* vy = nullptr;
    float* vz = nullptr;
    ColumnRef inv_mass;
    ColumnRef radius;
    ColumnRef restitution;
    const std::uint8_t* dead = nullptr;  ///< non-zero: the particle takes no part
    /// Added to the sum of two radii to decide contact (points' contact distance).
    float contact_margin = 0.0f;
    /// Pairs closing slower than this get restitution 0 (WorldDesc::restitution_threshold).
    float restitution_threshold = 0.0f;
    /// The largest radius any particle may have, so a broad phase can size its cells.
    float max_radius = 0.0f;
    CollisionScheme scheme = CollisionScheme::gauss_seidel;
    /// 1 / the update's dt: slow contacts turn their position correction into
    /// velocity (position-based dynamics) instead of an impulse. 0 disables.
    float inverse_dt = 0.0f;
    /// The fastest two resting particles may separate when an overlap is
    /// turned into velocity (WorldDesc::max_depenetration_speed).
    float max_depenetration_speed = 0.0f;
    /// Particles may die between two passes (a kill boundary): sweeps must check `dead`.
    bool may_die = true;
};

/// Two touching particles, by index, a < b.
struct Contact {
    std::uint32_t a = 0;
    std::uint32_t b = 0;
    bool operator==(const Contact&) const = default;
    auto operator<=>(const Contact&) const = default;
};

class Solver {
public:
    virtual ~Solver() = default;
    virtual SolverKind kind() const = 0;

    /// Every pair of live particles closer than their contact distance,
    /// sorted, without changing anything. The oracle test compares solvers with it.
    virtual void find_contacts(const CollisionParticles& particles, std::vector<Contact>& contacts, TaskSystem& tasks) = 0;

    /// Called once per update before the sweeps. May reorder the pool (and
    /// `dead` with it), so build the CollisionParticles view after it.
    virtual void prepare(ParticlePool& pool, std::vector<std::uint8_t>& dead, const CollisionParticles& particles,
                         TaskSystem& tasks) = 0;

    /// One pass over every touching pair: separate them and apply the
    /// restitution impulse to those approaching. Returns the pairs touching.
    virtual std::uint32_t sweep(CollisionParticles& particles, TaskSystem& tasks) = 0;
};

std::unique_ptr<Solver> make_solver(SolverKind kind);

}  // namespace mote::detail
