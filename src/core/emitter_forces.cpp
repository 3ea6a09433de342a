// Version 7's forces for one update of one emitter: its own fields and the
// world's placed in its simulation space once per update, and the plan the
// force and motion passes (forces.cpp) run with.

#include <cmath>

#include "update_frame.hpp"

namespace mote::detail {
namespace {

// The emitter's own fields sit in its frame: the simulation space itself for
// a local emitter, the emitter's transform in the world for a global one.
void place_own(const EmitterInstance& instance, bool local, float time, std::vector<PlacedField>& out) {
    const Transform& t = instance.transform;
    for (const ForceFieldDesc& d : instance.active.physics.forces.fields) {
        out.push_back(local ? place_field(d, vec3{0.0f}, quat{1.0f, 0.0f, 0.0f, 0.0f}, time)
                            : place_field(d, t.position, t.orientation, time));
    }
}

// The world's fields of the layers in the mask, where they are at the end of
// the update's part of the step.
void place_world(const ForceFieldSet& set, const EmitterInstance& instance, bool local, float time, StepSpan span,
                 std::vector<PlacedField>& out) {
    const std::uint32_t mask = instance.active.physics.forces.field_mask;
    const quat to_local = glm::inverse(instance.transform.orientation);
    for (std::uint32_t index : set.order) {
        const ForceFieldSet::Slot& slot = set.slots[index];
        if ((mask >> slot.desc.layer & 1u) == 0) continue;
        vec3 position;
        quat orientation;
        slot.pose_at(span.to, local, to_local, instance.transform.position, position, orientation);
        out.push_back(place_field(slot.desc, position, orientation, time));
    }
}

}  // namespace

void place_forces(EmitterInstance& instance, UpdateFrame& frame, const UpdateSettings& settings) {
    std::vector<PlacedField>& fields = instance.forces.fields;
    fields.clear();
    const Forces& f = instance.active.physics.forces;
    const bool local = instance.active.space.space == SimulationSpace::local;
    const auto time = static_cast<float>(frame.t1);
    place_own(instance, local, time, fields);
    if (settings.force_fields != nullptr)
        place_world(*settings.force_fields, instance, local, time, settings.span, fields);
    frame.forces = needs_force_pass(f, !fields.empty());
    frame.motion = f.velocity_over_lifetime.enabled;
}

ForcePlan force_plan(const EmitterInstance& instance, const UpdateFrame& frame) {
    const EmitterDesc& d = instance.active;
    const Forces& f = d.physics.forces;
    const ParticlePool& pool = instance.pool;
    ForcePlan plan;
    plan.active = frame.forces;
    plan.motion = frame.motion;
    plan.acceleration = frame.acceleration;
    plan.drag_linear = f.drag.linear;
    plan.drag_quadratic = f.drag.quadratic;
    plan.drag_by_radius = f.drag.by_radius;
    plan.inv_mass = column_ref(pool.inv_mass, constant_inv_mass(d));
    plan.radius = column_ref(pool.radius, constant_radius(d));
    plan.fields = instance.forces.fields.data();
    plan.field_count = static_cast<std::uint32_t>(instance.forces.fields.size());
    const LimitVelocity& limit = f.limit_velocity;
    plan.limit = limit.enabled;
    plan.limit_speed = limit.speed;
    plan.limit_curve = &limit.over_lifetime;
    plan.limit_clamps = !(limit.dampen < 1.0f);
    plan.limit_keep_per_second = plan.limit_clamps ? 0.0f : 60.0f * std::log1p(-limit.dampen);
    const VelocityOverLifetime& vol = f.velocity_over_lifetime;
    const bool local = d.space.space == SimulationSpace::local;
    const quat q = instance.transform.orientation;
    plan.motion_linear = vol.local == local ? vol.linear : (local ? glm::inverse(q) * vol.linear : q * vol.linear);
    plan.motion_linear_curve = &vol.linear_curve;
    plan.motion_speed_curve = &vol.speed_modifier;
    plan.ages = frame.ages;
    plan.now = static_cast<float>(frame.t1);
    plan.birth = pool.birth_time.data();
    plan.lifetime = column_ref(pool.lifetime, constant_lifetime(d));
    return plan;
}

}  // namespace mote::detail
