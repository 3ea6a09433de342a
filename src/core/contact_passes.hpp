#pragma once
// The per-particle passes of a substep with inter-collisions (see the order in
// solvers/solver.hpp), each one sweep over the particles in fixed parallel
// ranges, written without branches so they vectorise:
//  - predict: v += a h; x += v h; the contacts' motion m = 0; ageing on the first substep;
//    the bounds of the live particles, their largest radius and how far they
//    moved since the broad phase was built, measured on the way;
//  - project: the boundary as positions only, after each position pass but
//    the last, remembering which walls each particle touched;
//  - derive: the last projection, then v += m / h (the velocity of the motion
//    the contacts made), with the walls' restitution applied to the velocity
//    the particle hit them with, and
//    (on the last substep) the statistics' measurements.

#include <cstdint>

#include "measure.hpp"
#include "solvers/solver.hpp"

namespace mote {
class TaskSystem;
}

namespace mote::detail {

struct PredictPass {
    vec3 acceleration{0.0f};
    bool first = false;  ///< the update's first substep: flags the expired (if `ages`), clears the rest
    bool ages = false;
    float now = 0.0f;
    ColumnRef lifetime;
    const float* birth_time = nullptr;
    const float* anchor[3] = {nullptr, nullptr, nullptr};  ///< positions at the last build; null: not measured
};

struct PredictResult {
    std::uint32_t expired = 0;
    Aabb bounds;                     ///< of the live particles; min > max when there are none
    float max_radius = 0.0f;         ///< of the live particles, when radii are stored
    float max_displacement2 = 0.0f;  ///< squared, from the anchors
    float max_speed2 = 0.0f;         ///< of the live particles, after the substep's acceleration
};

/// `hits` (walls touched in the substep) gets cleared; `dead` is written on the first substep.
PredictResult predict(CollisionParticles& p, std::uint8_t* dead, std::uint32_t* hits, const PredictPass& pass,
                      TaskSystem& tasks);

struct BoundaryPass {
    const Boundary* boundary = nullptr;  ///< null: none
    float restitution_threshold = 0.0f;
    /// The walls' friction combined with the particles' (0: frictionless).
    float static_friction = 0.0f;
    float dynamic_friction = 0.0f;
};

/// Projects the live particles inside the boundary (or flags those outside a
/// kill boundary dead). Returns how many touched it.
std::uint32_t project_boundary(CollisionParticles& p, std::uint8_t* dead, std::uint32_t* hits, const BoundaryPass& pass,
                               TaskSystem& tasks);

struct DeriveResult {
    std::uint32_t boundary_hits = 0;  ///< live particles that touched the boundary in the substep
    Extent extent;                    ///< when measured
};

struct DerivePass {
    BoundaryPass boundary;
    bool measure = false;
    vec3 origin{0.0f};  ///< max distance is measured from here
};

DeriveResult derive(CollisionParticles& p, std::uint8_t* dead, std::uint32_t* hits, const DerivePass& pass,
                    TaskSystem& tasks);

}  // namespace mote::detail
