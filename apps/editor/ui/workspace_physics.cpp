// The Physics tab (thesis 5.3.3, Figure 32): external forces, the boundary
// with only its shape's fields, and the collider with its values fixed or
// random per particle.

#include <string>

#include <imgui.h>

#include "field_widgets.hpp"
#include "windows.hpp"
#include "workspace_forces.hpp"

namespace mote::editor::ui {
namespace {

void forces(Form& f, Forces& forces) {
    section("External forces");
    f.combo("Forces", "physics.forces.mode", forces.mode, {"none", "gravity", "wind", "gravity and wind"},
            {"", "", "constant accelerations: every particle moves the same whatever its mass"});
    if (forces.mode == ForceMode::gravity || forces.mode == ForceMode::gravity_and_wind) {
        f.drag("Gravity", "physics.forces.gravity", forces.gravity, {"m/s^2", "finite", "along the gravity direction"},
               0.05f);
    }
    if (forces.mode == ForceMode::wind || forces.mode == ForceMode::gravity_and_wind) {
        f.drag("Wind", "physics.forces.wind", forces.wind, {"m/s^2", "finite"}, 0.05f);
    }
    force_modules(f, forces);
}

void plane_normal(Form& f, vec3& normal) {
    f.drag("Normal", "physics.boundary.plane_normal", normal,
           {"", "non-zero, normalised on use", "inside is dot(n, p) >= distance"}, 0.01f);
    // The thesis's yaw and pitch, for turning the plane by hand.
    const float length = glm::length(normal);
    if (!(length > 0.0f)) return;
    YawPitch angles = yaw_pitch_from_plane_normal(normal);
    bool changed = false;
    changed |= f.degrees("Pitch", "physics.boundary.plane_normal", angles.pitch,
                         {"degrees", "", "tilts the normal away from +y (0: a floor)"}, 0.5f);
    changed |= f.degrees("Yaw", "physics.boundary.plane_normal", angles.yaw,
                         {"degrees", "", "turns the tilt about +y from +z; no effect at pitch 0"}, 0.5f);
    if (changed) normal = plane_normal_from_yaw_pitch(angles.yaw, angles.pitch);
}

void boundary(Form& f, Boundary& b) {
    section("Boundary");
    f.combo("Boundary", "physics.boundary.type", b.type, {"none", "plane", "sphere", "box"},
            {"", "", "in the simulation space; acts only on particles with a collider"});
    if (b.type == BoundaryType::none) return;
    f.combo("Effect", "physics.boundary.effect", b.effect, {"contain", "kill"},
            {"", "", "contain: bounce back inside; kill: particles that leave die"});
    if (b.effect == BoundaryEffect::contain) {
        f.slider("Restitution", "physics.boundary.restitution", b.restitution,
                 {"", "0 .. 1", "normal speed kept after a bounce"}, 0.0f, 1.0f);
        f.drag("Static friction", "physics.boundary.static_friction", b.static_friction,
               {"", ">= 0",
                "Coulomb friction of the walls while sticking, combined with the particles' by the "
                "geometric mean"},
               0.01f, 0.0f, 10.0f);
        f.drag("Dynamic friction", "physics.boundary.dynamic_friction", b.dynamic_friction,
               {"", ">= 0, <= static friction", "the same while sliding"}, 0.01f, 0.0f, 10.0f);
    }
    switch (b.type) {
        case BoundaryType::none: break;
        case BoundaryType::plane:
            plane_normal(f, b.plane_normal);
            f.drag("Distance", "physics.boundary.plane_distance", b.plane_distance, {"m", "finite"}, 0.01f);
            break;
        case BoundaryType::sphere:
            f.drag("Center", "physics.boundary.sphere_center", b.sphere_center, {"m", "finite"}, 0.02f);
            f.drag("Radius", "physics.boundary.sphere_radius", b.sphere_radius, {"m", "> 0"}, 0.02f, 0.0f, 10000.0f);
            break;
        case BoundaryType::box:
            f.drag("Min", "physics.boundary.box_min", b.box_min, {"m", "< max on every axis"}, 0.02f);
            f.drag("Max", "physics.boundary.box_max", b.box_max, {"m", "> min on every axis"}, 0.02f);
            break;
    }
}

void collider(Form& f, Collider& c) {
    section("Collider");
    f.combo("Collider", "physics.collider.type", c.type, {"none", "point", "sphere"},
            {"", "", "none: no collisions, boundaries ignore the particle"});
    if (c.type == ColliderType::none) {
        hint("Boundaries and inter-collisions act only on particles with a collider.");
        return;
    }
    f.value("Mass", "physics.collider.mass", c.mass, {"kg", "> 0", "fixed, or drawn per particle from [min, max]"},
            0.01f, 0.0f, 1.0e6f);
    if (c.type == ColliderType::sphere) {
        f.value("Radius", "physics.collider.radius", c.radius,
                {"m", "> 0", "fixed, or drawn per particle from [min, max]"}, 0.002f, 0.0f, 100.0f);
    }
    f.value("Restitution", "physics.collider.restitution", c.restitution,
            {"", "0 .. 1", "fixed, or drawn per particle from [min, max]"}, 0.01f, 0.0f, 1.0f);
    if (c.type == ColliderType::point) {
        f.drag("Contact distance", "physics.collider.point_contact_distance", c.point_contact_distance,
               {"m", ">= 0", "two points closer than this touch"}, 0.0005f, 0.0f, 10.0f, "%.4f");
    }
    f.drag("Static friction", "physics.collider.static_friction", c.static_friction,
           {"", ">= 0", "Coulomb friction against walls and colliders while sticking, combined with theirs"}, 0.01f,
           0.0f, 10.0f);
    f.drag("Dynamic friction", "physics.collider.dynamic_friction", c.dynamic_friction,
           {"", ">= 0, <= static friction", "the same while sliding"}, 0.01f, 0.0f, 10.0f);
    f.drag("Layer mask", "physics.collider.layer_mask", c.layer_mask,
           {"", "0 .. 4294967295", "the world colliders met: bit k selects those of layer k"});
    f.checkbox("Inter-collisions", "physics.collider.inter_collisions", c.inter_collisions,
               {"", "", "particles of this emitter collide with each other"});
    if (!c.inter_collisions) return;
    f.checkbox("Friction between particles", "physics.collider.friction_between_particles",
               c.friction_between_particles, {"", "", "the same friction acts between two particles"});
    f.drag("Collision group", "physics.collider.collision_group", c.collision_group,
           {"", "0 .. 65535", "emitters of one group (not 0) collide with each other's particles; global space only"},
           0.1f, 0, kMaxCollisionGroup);
}

void events(Form& f, EventSettings& e) {
    section("Events");
    f.checkbox("Hits", "events.hits", e.hits, {"", "", "particle-collider hits, read by the game after each step"});
    f.checkbox("Contacts", "events.contacts", e.contacts,
               {"", "", "particle-particle contacts, the emitter's own and its collision group's"});
    f.checkbox("Deaths", "events.deaths", e.deaths, {"", "", "by age, kill boundary or kill volume"});
    f.checkbox("Triggers", "events.triggers", e.triggers, {"", "", "particles entering and leaving trigger volumes"});
    if (e.hits || e.contacts) {
        f.drag("Impulse threshold", "events.hit_impulse_threshold", e.hit_impulse_threshold,
               {"N s", ">= 0", "hits and contacts below it are not recorded"}, 0.001f, 0.0f, 1.0e6f);
    }
    f.drag("Capacity", "events.capacity", e.capacity,
           {"", "1 .. 1048576", "most events of each kind per step; the rest are counted as dropped"}, 1.0f, 1,
           kMaxEventCapacity);
    f.drag("Volume mask", "events.volume_mask", e.volume_mask,
           {"", "0 .. 4294967295", "the kill and trigger volumes met: bit k selects those of layer k"});
}

}  // namespace

void workspace_physics(Context& c, InstanceUid uid) {
    Editor& editor = c.editor;
    const SceneEmitter* instance = editor.document().instance(uid);
    if (instance == nullptr || instance->emitter == nullptr) return;
    EmitterDesc draft = *instance->emitter;
    Form form(editor.problems(uid));
    forces(form, draft.physics.forces);
    boundary(form, draft.physics.boundary);
    collider(form, draft.physics.collider);
    events(form, draft.events);
    apply(editor, form, [&](const std::string& key) { editor.edit_emitter(uid, draft, key); });
    other_problems(form, {"physics", "events"});
}

}  // namespace mote::editor::ui
