// The Physics tab (thesis 5.3.3, Figure 32): external forces, the boundary
// with only its shape's fields, and the collider with its values fixed or
// random per particle.

#include <string>

#include <imgui.h>

#include "field_widgets.hpp"
#include "windows.hpp"

namespace mote::editor::ui {
namespace {

void forces(Form& f, Forces& forces) {
    section("External forces");
    f.combo("Forces", "physics.forces.mode", forces.mode, {"none", "gravity", "wind", "gravity and wind"},
            {"", "", "constant accelerations: every particle moves the same whatever its mass"});
    if (forces.mode == ForceMode::gravity || forces.mode == ForceMode::gravity_and_wind) {
        f.drag("Gravity", "physics.forces.gravity", forces.gravity, {"m/s^2", "finite", "along world -y"}, 0.05f);
    }
    if (forces.mode == ForceMode::wind || forces.mode == ForceMode::gravity_and_wind) {
        f.drag("Wind", "physics.forces.wind", forces.wind, {"m/s^2", "finite"}, 0.05f);
    }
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
    f.checkbox("Inter-collisions", "physics.collider.inter_collisions", c.inter_collisions,
               {"", "", "particles of this emitter collide with each other"});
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
    apply(editor, form, [&](const std::string& key) { editor.edit_emitter(uid, draft, key); });
    other_problems(form, {"physics"});
}

}  // namespace mote::editor::ui
