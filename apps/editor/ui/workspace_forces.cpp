// Version 7's forces in the Physics tab. Every module's fields are hidden
// while it is off; a field's kind, volume and falloff decide which of its
// numbers are drawn. Units and ranges as include/mote/emitter_desc.hpp and
// force_field.hpp state them.

#include "workspace_forces.hpp"

#include <string>

#include <imgui.h>

namespace mote::editor::ui {
namespace {

/// `name` under `prefix`; a scene field's own problems have no prefix.
std::string at(const std::string& prefix, const char* name) {
    return prefix.empty() ? std::string(name) : prefix + "." + name;
}

void kind_fields(Form& f, const std::string& p, ForceFieldDesc& d) {
    switch (d.kind) {
        case ForceFieldKind::directional:
            f.drag("Strength", at(p, "strength"), d.strength, {"m/s^2", "finite", "along the direction"}, 0.02f);
            f.drag("Direction", at(p, "direction"), d.direction, {"", "non-zero, normalised on use"}, 0.01f);
            break;
        case ForceFieldKind::vortex:
            f.drag("Strength", at(p, "strength"), d.strength, {"m/s^2", "finite", "tangential push about the axis"},
                   0.02f);
            f.drag("Axis", at(p, "direction"), d.direction,
                   {"", "non-zero, normalised on use", "turned right-handed about it"}, 0.01f);
            f.drag("Axis pull", at(p, "axis_pull"), d.axis_pull,
                   {"m/s^2", "finite", "towards the axis; negative pushes out"}, 0.02f);
            f.checkbox("Keep orbit", at(p, "keep_orbit"), d.keep_orbit,
                       {"", "", "adds the centripetal v_t^2 / d that keeps each particle's distance from the axis"});
            break;
        case ForceFieldKind::attractor:
            f.drag("Strength", at(p, "strength"), d.strength,
                   {"m/s^2", "finite", "towards the origin; negative repels"}, 0.02f);
            f.checkbox("Inverse square", at(p, "inverse_square"), d.inverse_square,
                       {"", "", "strength x (1 m / d)^2, Newton's, instead of the same at every distance"});
            f.drag("Softening", at(p, "softening"), d.softening,
                   {"m", "> 0", "within it the pull falls linearly to 0 at the centre"}, 0.005f, 0.0f, 1000.0f);
            break;
        case ForceFieldKind::turbulence:
            f.drag("Strength", at(p, "strength"), d.strength, {"m/s^2", "finite", "the curl noise's amplitude"}, 0.02f);
            f.drag("Frequency", at(p, "frequency"), d.frequency, {"1/m", "> 0", "noise features per metre"}, 0.01f,
                   0.0f, 1000.0f);
            f.drag("Octaves", at(p, "octaves"), d.octaves,
                   {"", "1 .. 8", "each doubles the frequency and halves the amplitude"}, 0.05f, 1, kMaxNoiseOctaves);
            f.drag("Scroll", at(p, "scroll"), d.scroll, {"m/s", "finite", "the pattern's drift"}, 0.01f);
            f.drag("Noise seed", at(p, "noise_seed"), d.noise_seed,
                   {"", "0 .. 4294967295", "another seed, another pattern"});
            break;
        case ForceFieldKind::drag:
            f.drag("Strength", at(p, "strength"), d.strength, {"1/s", ">= 0", "a = -strength v inside the volume"},
                   0.01f, 0.0f, 1000.0f);
            break;
    }
}

void volume_fields(Form& f, const std::string& p, ForceFieldDesc& d) {
    f.combo("Volume", at(p, "volume"), d.volume, {"everywhere", "sphere", "box", "capsule"},
            {"", "", "where the field acts, in its own frame"});
    if (d.volume == FieldVolume::everywhere) return;
    if (d.volume == FieldVolume::sphere || d.volume == FieldVolume::capsule) {
        f.drag("Radius", at(p, "radius"), d.radius, {"m", "> 0"}, 0.01f, 0.0f, 10000.0f);
    }
    if (d.volume == FieldVolume::capsule) {
        f.drag("Half height", at(p, "half_height"), d.half_height, {"m", ">= 0", "of the segment along local y"}, 0.01f,
               0.0f, 10000.0f);
    }
    if (d.volume == FieldVolume::box) {
        f.drag("Half extents", at(p, "half_extents"), d.half_extents, {"m", "each > 0"}, 0.01f, 0.0f, 10000.0f);
    }
    f.combo("Falloff", at(p, "falloff"), d.falloff, {"none", "linear", "smooth"},
            {"", "", "how the strength fades from the middle (q = 0) to the surface (q = 1)"});
    if (d.falloff != FieldFalloff::none) {
        f.slider("Falloff start", at(p, "falloff_start"), d.falloff_start,
                 {"", "0 .. 1, below 1", "full strength up to this q"}, 0.0f, 0.99f);
    }
}

void drag_fields(Form& f, Drag& d) {
    f.drag("Linear drag", "physics.forces.drag.linear", d.linear,
           {"1/s (by radius: kg/(m^2 s))", ">= 0", "a = -(linear + quadratic |v|) v; terminal speed g / linear"}, 0.01f,
           0.0f, 1000.0f);
    f.drag("Quadratic drag", "physics.forces.drag.quadratic", d.quadratic,
           {"1/m (by radius: kg/m^3)", ">= 0", "terminal speed sqrt(g / quadratic)"}, 0.01f, 0.0f, 1000.0f);
    if (d.linear != 0.0f || d.quadratic != 0.0f) {
        f.checkbox("Drag by radius", "physics.forces.drag.by_radius", d.by_radius,
                   {"", "", "times pi r^2 / m, the collider's radius and mass: big light particles slow most"});
    }
}

void field_list(Form& f, std::vector<ForceFieldDesc>& fields) {
    section("Force fields");
    hint("The emitter's own fields, in its frame: they move with it.");
    for (std::size_t k = 0; k < fields.size(); ++k) {
        const std::string path = "physics.forces.fields[" + std::to_string(k) + "]";
        ImGui::PushID(static_cast<int>(k));
        ImGui::Separator();
        force_field_fields(f, path, fields[k], false);
        const bool removed = ImGui::SmallButton("Remove field");
        ImGui::PopID();
        if (removed) {
            fields.erase(fields.begin() + static_cast<std::ptrdiff_t>(k));
            f.record("physics.forces.fields", true, true, {"", "", "removes this field"});
            return;
        }
    }
    if (fields.size() < kMaxEmitterFields && ImGui::Button("Add field")) {
        fields.emplace_back();
        f.record("physics.forces.fields", true, true, {"", "at most 8", "adds an attractor at the emitter"});
    }
}

void velocity_over_lifetime(Form& f, VelocityOverLifetime& v) {
    section("Velocity over lifetime");
    f.checkbox("Velocity over lifetime", "physics.forces.velocity_over_lifetime.enabled", v.enabled,
               {"", "", "added to the motion, not to the stored velocity: it steers without accumulating"});
    if (!v.enabled) return;
    const std::string p = "physics.forces.velocity_over_lifetime";
    f.drag("Linear", at(p, "linear"), v.linear, {"m/s", "finite", "added to the motion"}, 0.01f);
    f.curve("Linear curve", at(p, "linear_curve"), v.linear_curve,
            {"", "finite", "multiplies Linear over age / lifetime"}, -2.0f, 2.0f);
    f.checkbox("Linear in emitter frame", at(p, "local"), v.local, {"", "", "otherwise in the world's"});
    f.curve("Speed modifier", at(p, "speed_modifier"), v.speed_modifier,
            {"", "finite", "multiplies the particle's own velocity in the motion"}, 0.0f, 4.0f);
}

void limit_velocity(Form& f, LimitVelocity& l) {
    section("Limit velocity");
    f.checkbox("Limit velocity", "physics.forces.limit_velocity.enabled", l.enabled,
               {"", "", "speeds above the limit lose some of the excess"});
    if (!l.enabled) return;
    const std::string p = "physics.forces.limit_velocity";
    f.drag("Speed", at(p, "speed"), l.speed, {"m/s", ">= 0"}, 0.02f, 0.0f, 100000.0f);
    f.curve("Over lifetime", at(p, "over_lifetime"), l.over_lifetime, {"", ">= 0", "multiplies Speed"}, 0.0f, 2.0f);
    f.slider("Dampen", at(p, "dampen"), l.dampen,
             {"", "0 .. 1", "the excess lost each 1/60 s, the same at any step; 1 clamps at once"}, 0.0f, 1.0f);
}

}  // namespace

void force_field_fields(Form& f, const std::string& p, ForceFieldDesc& d, bool world) {
    f.combo("Kind", at(p, "kind"), d.kind, {"directional", "vortex", "attractor", "turbulence", "drag"},
            {"", "", "accelerations on the particles' centres, whatever their mass"});
    kind_fields(f, p, d);
    volume_fields(f, p, d);
    if (world) {
        f.drag("Layer", at(p, "layer"), d.layer, {"", "0 .. 31", "felt by emitters whose field mask has this bit"},
               0.05f, 0, 31);
    }
}

void force_modules(Form& f, Forces& forces) {
    if (forces.mode == ForceMode::gravity || forces.mode == ForceMode::gravity_and_wind) {
        f.drag("Gravity direction", "physics.forces.gravity_direction", forces.gravity_direction,
               {"", "non-zero, normalised on use", "world space"}, 0.01f);
        f.drag("Gravity scale", "physics.forces.gravity_scale", forces.gravity_scale,
               {"", "finite", "multiplies gravity"}, 0.01f);
    }
    section("Drag");
    drag_fields(f, forces.drag);
    field_list(f, forces.fields);
    f.drag("Field mask", "physics.forces.field_mask", forces.field_mask,
           {"", "0 .. 4294967295", "the world force fields felt: bit k selects those of layer k"});
    velocity_over_lifetime(f, forces.velocity_over_lifetime);
    limit_velocity(f, forces.limit_velocity);
}

}  // namespace mote::editor::ui
