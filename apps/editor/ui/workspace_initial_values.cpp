// The Spawning tab's initial values per particle (version 7): rotation with
// its angular velocity and rotation over lifetime, size multiplier and colour
// tint. Each module's fields show only while it is enabled; angles are kept in
// radians and shown in degrees, as files write them.

#include <string>

#include <imgui.h>

#include "mote/io/angles.hpp"

#include "field_widgets.hpp"
#include "windows.hpp"

namespace mote::editor::ui {
namespace {

FloatValue to_degrees(const FloatValue& v) {
    return {v.mode, io::degrees_from_radians(v.value), io::degrees_from_radians(v.min),
            io::degrees_from_radians(v.max)};
}

FloatValue to_radians(const FloatValue& v) {
    return {v.mode, io::radians_from_degrees(v.value), io::radians_from_degrees(v.min),
            io::radians_from_degrees(v.max)};
}

// A FloatValue in radians edited in degrees; written back only when changed,
// so that an untouched value keeps its bits.
void degree_value(Form& f, const char* label, const std::string& path, FloatValue& radians, const FieldInfo& info) {
    FloatValue shown = to_degrees(radians);
    if (f.value(label, path, shown, info, 0.5f)) radians = to_radians(shown);
}

void rotation(Form& f, Rotation& r) {
    f.checkbox(
        "Rotation", "instantiation.rotation.enabled", r.enabled,
        {"", "", "a spin angle per particle: billboards turn in their plane, meshes about the look's spin axis"});
    if (!r.enabled) return;
    degree_value(f, "Angle", "instantiation.rotation.angle", r.angle,
                 {"degrees", "finite, min <= max", "at birth: fixed, or drawn per particle from [min, max]"});
    degree_value(f, "Angular velocity", "instantiation.rotation.angular_velocity", r.angular_velocity,
                 {"degrees/s", "finite, min <= max", "at birth; positive turns counter-clockwise as seen"});
    f.curve("Spin over lifetime", "instantiation.rotation.over_lifetime", r.over_lifetime,
            {"multiplier", "finite, at most 16 keys", "of the angular velocity, over age / lifetime; empty: 1"}, -2.0f,
            2.0f);
}

void size(Form& f, InitialSize& s) {
    f.checkbox("Size", "instantiation.size.enabled", s.enabled,
               {"", "", "a size multiplier per particle, times the look's scale"});
    if (!s.enabled) return;
    f.value("Size multiplier", "instantiation.size.value", s.value,
            {"", "> 0, min <= max", "fixed, or drawn per particle from [min, max]"}, 0.01f, 0.0f, 100.0f);
}

// One linear RGBA colour edited as a colour with its alpha.
void rgba(Form& f, const char* label, const std::string& path, vec4& c, const FieldInfo& info) {
    ImGui::PushID(path.c_str());
    const bool changed = ImGui::ColorEdit4(label, &c.x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_AlphaBar);
    ImGui::PopID();
    f.record(path, changed, info);
}

void color(Form& f, InitialColor& c) {
    f.checkbox("Colour tint", "instantiation.color.enabled", c.enabled,
               {"", "", "a tint per particle, times the look's colour and opacity"});
    if (!c.enabled) return;
    const FieldInfo info{"linear RGBA", "each 0 .. 1", "one uniform draw blends min to max for all four channels"};
    rgba(f, "Tint min", "instantiation.color.min", c.min, info);
    rgba(f, "Tint max", "instantiation.color.max", c.max, info);
}

}  // namespace

void initial_values(Form& form, Instantiation& in) {
    section("Initial values");
    rotation(form, in.rotation);
    size(form, in.size);
    color(form, in.color);
}

}  // namespace mote::editor::ui
