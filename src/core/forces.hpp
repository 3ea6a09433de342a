#pragma once
// Forces beyond gravity and wind (version 7): drag, force fields (the
// emitter's own and the world's), limit velocity and velocity over lifetime,
// as one update of one emitter applies them in its simulation space.
//
// The accelerations go into the velocity in a pass of their own before the
// motion (the fused pass, or each substep's prediction), which then
// integrates no acceleration: v += a(x, v) dt, v limited, x += v dt, the
// same semi-implicit Euler as the plain path. Emitters with none of these
// take the plain path untouched (ForcePlan::active false).

#include <cstdint>
#include <vector>

#include "mote/emitter_desc.hpp"
#include "mote/force_field.hpp"
#include "mote/tasks.hpp"

#include "kernels.hpp"
#include "particle_pool.hpp"
#include "posed_set.hpp"

namespace mote::detail {

/// The world's force fields (slots with generations, like volumes).
using ForceFieldSet = PosedSet<ForceFieldDesc, ForceFieldId>;

/// One field for one update, in the simulation space: its desc's numbers
/// with the directions turned there, its pose as a matrix.
struct PlacedField {
    ForceFieldKind kind = ForceFieldKind::attractor;
    FieldVolume volume = FieldVolume::everywhere;
    FieldFalloff falloff = FieldFalloff::none;
    bool keep_orbit = true, inverse_square = false;
    float strength = 0.0f, axis_pull = 0.0f, softening = 0.1f, frequency = 1.0f;
    float radius = 1.0f, half_height = 0.5f, falloff_start = 0.0f;
    vec3 half_extents{1.0f};
    std::uint32_t octaves = 1, seed = 0;
    vec3 axis{0.0f, 1.0f, 0.0f};  ///< unit, simulation space: directional's push, vortex's axis
    vec3 drift{0.0f};             ///< turbulence: scroll x time, in the field's frame (unit: m)
    vec3 origin{0.0f};
    float m[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< field frame to simulation space, column-major
};

/// What the force pass of one update needs.
struct ForcePlan {
    bool active = false;      ///< any of drag, fields, limit: the force pass runs
    bool motion = false;      ///< velocity over lifetime: the motion pass runs
    vec3 acceleration{0.0f};  ///< gravity and wind, in the simulation space
    float drag_linear = 0.0f, drag_quadratic = 0.0f;
    bool drag_by_radius = false;
    ColumnRef inv_mass, radius;
    const PlacedField* fields = nullptr;
    std::uint32_t field_count = 0;
    bool limit = false;
    float limit_speed = 0.0f;
    const Curve* limit_curve = nullptr;
    float limit_keep_per_second = 0.0f;  ///< log of (1 - dampen)^60: the excess kept is exp(this dt)
    bool limit_clamps = false;           ///< dampen 1: the excess goes at once
    // Velocity over lifetime, in the simulation space.
    vec3 motion_linear{0.0f};
    const Curve* motion_linear_curve = nullptr;
    const Curve* motion_speed_curve = nullptr;
    // Ages: t = (now - birth) / lifetime, 0 for infinite lifetimes.
    bool ages = false;
    float now = 0.0f;
    const float* birth = nullptr;
    ColumnRef lifetime;
};

/// An instance's reused storage for its placed fields.
struct ForceScratch {
    std::vector<PlacedField> fields;
};

/// Places `desc`'s field in the simulation space: at `position`, turned by
/// `orientation` (both already in the simulation space); `time` for the
/// turbulence's scroll (unit: s).
PlacedField place_field(const ForceFieldDesc& desc, vec3 position, quat orientation, float time);

/// Whether a desc needs the force pass / the motion pass.
bool needs_force_pass(const Forces& forces, bool world_fields);

/// The particles a pass moves: a pool's columns, or a collision group
/// member's part of the group's (the plan's column refs then point there too).
struct ForceTarget {
    std::uint32_t count = 0;
    float *x = nullptr, *y = nullptr, *z = nullptr;
    float *vx = nullptr, *vy = nullptr, *vz = nullptr;
};
ForceTarget force_target(ParticlePool& pool);

/// v += a(x, v) dt over every particle, then the limit; fixed ranges on `tasks`.
void apply_forces(const ForceTarget& p, const ForcePlan& plan, float dt, TaskSystem& tasks);
/// x += ((speed_modifier(t) - 1) v + linear linear_curve(t)) dt: velocity over
/// lifetime's part of the motion, after the motion moved x by v dt.
void apply_motion(const ForceTarget& p, const ForcePlan& plan, float dt, TaskSystem& tasks);

/// The acceleration of one field at p for velocity v (simulation space), for tests and tools.
vec3 field_acceleration(const PlacedField& field, vec3 p, vec3 v);
/// A field's falloff weight at normalised distance q (0 outside: q > 1).
float falloff_weight(FieldFalloff falloff, float start, float q);

}  // namespace mote::detail
