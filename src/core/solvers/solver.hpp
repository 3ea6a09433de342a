#pragma once
// The inter-collision phase behind one interface, so the world can swap the
// reference all-pairs loop for a faster broad phase without touching the rest
// of the update. A solver instance belongs to one emitter instance and may
// keep scratch memory between updates.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "kernels.hpp"
#include "mote/world.hpp"

namespace mote {
class TaskSystem;
}

namespace mote::detail {

/// The particles of one emitter as the collision phase sees them.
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
    /// sorted. The oracle test compares solvers with it.
    virtual void find_contacts(const CollisionParticles& particles, std::vector<Contact>& contacts) = 0;

    /// Separates touching pairs and applies the restitution impulse to those
    /// approaching. Returns the number of touching pairs found.
    virtual std::uint32_t resolve(CollisionParticles& particles, TaskSystem& tasks) = 0;
};

std::unique_ptr<Solver> make_solver(SolverKind kind);

/// The restitution of a pair: the mean of the two (see docs/physics.md).
inline float combine_restitution(float a, float b) { return 0.5f * (a + b); }

}  // namespace mote::detail
