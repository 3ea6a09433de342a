#pragma once
// What one update of one emitter works with, worked out once at its start,
// and what its motion phase reports to the phases after it.

#include <cstdint>

#include "contact_passes.hpp"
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
    bool forces = false;              ///< drag, fields or limit velocity: the force pass runs (forces.hpp)
    bool motion = false;              ///< velocity over lifetime: the motion pass runs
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

/// An update split around its motion, so that a collision group
/// (collision_group.cpp) can move its members' particles together.
struct PreparedUpdate {
    UpdateFrame frame;
    PhaseTimer timer;
    // For the trace (trace_marks.hpp): the update's start and the phase times
    // before it, copied whether tracing or not (cheaper than a branch).
    PhaseTimer::Clock::time_point started;
    PhaseTimes before;
};
/// begin, frame, spawn, the substeps fast pairs need, the colliders'
/// placement, the events' start. False: the instance does not update (not
/// playing, or it never had a valid desc).
bool prepare_update(EmitterInstance& instance, float dt, const UpdateSettings& settings, PreparedUpdate& update);
/// The motion of an emitter whose particles meet only each other.
MotionOutcome move_alone(EmitterInstance& instance, PreparedUpdate& update, const UpdateSettings& settings);
/// The hits, volumes, clock, removal of the dead and stats, after the motion.
void finish_update(EmitterInstance& instance, PreparedUpdate& update, MotionOutcome& motion,
                   const UpdateSettings& settings);

/// Version 7's forces (emitter_forces.cpp): the emitter's and the world's
/// fields placed in the simulation space (instance.forces), frame.forces and
/// frame.motion set; and the plan of the passes, with the pool's columns as
/// they are now (a reorder may move them).
void place_forces(EmitterInstance& instance, UpdateFrame& frame, const UpdateSettings& settings);
ForcePlan force_plan(const EmitterInstance& instance, const UpdateFrame& frame);
/// Velocity over lifetime in a substep with inter-collisions (contact_update.cpp).
void move_over_lifetime(const CollisionParticles& view, const ForcePlan& plan, float h, TaskSystem& tasks);

/// The fastest a particle of the update may move (its speed now and what the
/// acceleration adds over the step); how close two of its particles come
/// before they touch (0: points of no contact distance); the substeps in
/// which two particles closing at twice `fastest` meet, at least `base`, at
/// most `cap` (WorldSettings::max_collision_substeps).
float fastest_speed(const EmitterInstance& instance, const UpdateFrame& frame);
float collider_reach(const Collider& collider);
std::uint32_t substeps_for(float fastest, float reach, float step, std::uint32_t base, std::uint32_t cap);

// The pieces of a substep with inter-collisions (contact_update.cpp), for the
// emitter alone and for a member of a collision group.
/// The lists' skin for a substep of h (0: rebuilt every substep).
float skin_for(std::uint32_t substeps, float reach, float h, float max_speed2);
/// The instance's particles, its own scratch, its materials.
CollisionParticles collision_view(EmitterInstance& instance, const UpdateSettings& settings, float h);
BoundaryPass boundary_pass(const EmitterInstance& instance, const UpdateFrame& frame, const UpdateSettings& settings);
PredictPass predict_pass(const EmitterInstance& instance, const UpdateFrame& frame, std::uint32_t sub);
/// instance.contacts.placed: the world colliders over substep `sub`.
void place_substep(EmitterInstance& instance, const UpdateFrame& frame, std::uint32_t sub);

}  // namespace mote::detail
