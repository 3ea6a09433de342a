#pragma once
// What one update of one emitter works with, worked out once at its start,
// and what its motion phase reports to the phases after it.

#include <cstdint>

#include "emitter_instance.hpp"
#include "measure.hpp"
#include "phase_timer.hpp"

namespace mote::detail {

struct UpdateFrame {
    double t0 = 0.0, t1 = 0.0;  ///< the emitter clock's interval (unit: s)
    float step = 0.0f;          ///< t1 - t0: the update's dt, time multiplier applied (unit: s)
    vec3 acceleration{0.0f};    ///< gravity and wind in the simulation space (unit: m/s^2)
    bool collides = false;      ///< the particles have a collider: the boundary applies
    bool inter = false;         ///< ... and collide with each other
    bool ages = false;          ///< lifetimes are finite
    bool kill_boundary = false;
    vec3 origin{0.0f};  ///< max distance is measured from here (the emitter in the simulation space)
    std::uint32_t substeps = 1;
    float safe_closing_speed = 0.0f;  ///< with inter-collisions: see EmitterStats
};

struct MotionOutcome {
    std::uint32_t expired = 0;           ///< lifetimes that ended
    std::uint32_t removed = 0;           ///< particles already taken out of the pool
    std::uint32_t inter_collisions = 0;  ///< touching pairs, the busiest substep's first pass
    std::uint32_t boundary_hits = 0;     ///< particles that touched the boundary, the busiest substep
    std::uint32_t collider_hits = 0;     ///< particles that touched a world collider, the busiest substep
    bool dead_left = false;              ///< particles flagged dead are still in the pool
    Extent extent;
};

/// The update with inter-collisions: substeps of predict, broad phase,
/// position passes with the boundary, velocities, velocity pass.
MotionOutcome contact_phase(EmitterInstance& instance, const UpdateFrame& frame, const UpdateSettings& settings,
                            PhaseTimer& timer);

}  // namespace mote::detail
