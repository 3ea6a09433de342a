// The Spawning tab (thesis 5.3.3, Figure 30): playback, spawn mode and
// interval, lifetime, shape, initial speed, space and seed. Only the fields
// the chosen modes use are drawn, as in the thesis.

#include <string>

#include <imgui.h>

#include "field_widgets.hpp"
#include "windows.hpp"
#include "workspace_initial_values.hpp"

namespace mote::editor::ui {
namespace {

void playback(Form& f, Playback& p) {
    section("Playback");
    f.checkbox("Loop", "playback.loop", p.loop, {"", "", "restart the emission cycle when it reaches the duration"});
    f.drag("Duration", "playback.duration", p.duration, {"s", "> 0, <= 1e9", "length of one emission cycle"}, 0.05f,
           0.0f, 3600.0f);
    f.drag("Start delay", "playback.start_delay", p.start_delay,
           {"s", ">= 0", "emitter time before the first spawn after play"}, 0.02f, 0.0f, 3600.0f);
    f.drag("Time multiplier", "playback.time_multiplier", p.time_multiplier,
           {"", "0 .. 1000", "scales the emitter's clock"}, 0.01f, 0.0f, kMaxTimeMultiplier);
    f.checkbox("Start on play", "playback.start_on_play", p.start_on_play,
               {"", "", "the scene's Play starts this instance"});
}

void custom_durations(Form& f, std::vector<float>& durations) {
    for (std::size_t i = 0; i < durations.size(); ++i) {
        const std::string path = "spawning.interval.durations[" + std::to_string(i) + "]";
        const std::string label = std::string(i % 2 == 0 ? "On " : "Off ") + std::to_string(i / 2 + 1);
        f.drag(label.c_str(), path, durations[i], {"s", ">= 0"}, 0.01f, 0.0f, 3600.0f);
    }
    ImGui::PushID("durations");
    bool changed = false;
    if (ImGui::SmallButton("Add on/off")) {
        durations.push_back(0.5f);
        durations.push_back(0.5f);
        changed = true;
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(durations.size() < 2);
    if (ImGui::SmallButton("Remove last")) {
        durations.resize(durations.size() - 2);
        changed = true;
    }
    ImGui::EndDisabled();
    ImGui::PopID();
    f.record("spawning.interval.durations", changed, changed,
             {"s", "each >= 0, an even count, sum > 0", "on, off, on, off... repeating"});
}

void spawning(Form& f, Spawning& s) {
    section("Spawning");
    f.drag("Max particles", "spawning.max_particles", s.max_particles,
           {"particles", "1 .. 100,000,000", "alive at most"}, 10.0f, 1, kMaxParticlesLimit);
    f.combo("Mode", "spawning.mode", s.mode, {"single", "burst", "flow"},
            {"", "", "single: one shot a cycle; burst: a shot every period; flow: a steady rate"});
    switch (s.mode) {
        case SpawnMode::single:
            f.drag("Count", "spawning.count", s.count, {"particles", ">= 0", "particles in the shot"}, 1.0f);
            break;
        case SpawnMode::burst:
            f.drag("Count", "spawning.count", s.count, {"particles", ">= 0", "particles per burst"}, 1.0f);
            f.drag("Period", "spawning.burst_period", s.burst_period, {"s", "> 0", "time between bursts"}, 0.01f, 0.0f,
                   3600.0f);
            break;
        case SpawnMode::flow:
            f.drag("Rate", "spawning.rate", s.rate, {"particles/s", ">= 0", "fractions carry over exactly"}, 1.0f, 0.0f,
                   1.0e7f, "%.1f");
            break;
    }
    SpawnInterval& in = s.interval;
    f.combo("Interval", "spawning.interval.mode", in.mode, {"none", "intermittent", "custom"},
            {"", "", "when, inside a cycle, spawning is allowed"});
    switch (in.mode) {
        case IntervalMode::none: break;
        case IntervalMode::intermittent:
            f.drag("On", "spawning.interval.on", in.on, {"s", "> 0"}, 0.01f, 0.0f, 3600.0f);
            f.drag("Off", "spawning.interval.off", in.off, {"s", ">= 0"}, 0.01f, 0.0f, 3600.0f);
            break;
        case IntervalMode::custom: custom_durations(f, in.durations); break;
    }
    if (in.mode != IntervalMode::none) {
        f.drag("Offset", "spawning.interval.offset", in.offset,
               {"s", ">= 0", "phase of the pattern when the cycle starts"}, 0.01f, 0.0f, 3600.0f);
    }
}

void lifetime(Form& f, Lifetime& l) {
    section("Lifetime");
    f.combo("Lifetime", "instantiation.lifetime.mode", l.mode, {"infinite", "fixed", "random"},
            {"", "", "random draws one per particle from [min, max]"});
    if (l.mode == Lifetime::Mode::fixed) {
        f.drag("Seconds", "instantiation.lifetime.value", l.value, {"s", "> 0"}, 0.01f, 0.0f, 3600.0f);
    } else if (l.mode == Lifetime::Mode::random) {
        f.drag("Min", "instantiation.lifetime.min", l.min, {"s", "> 0"}, 0.01f, 0.0f, 3600.0f);
        f.drag("Max", "instantiation.lifetime.max", l.max, {"s", ">= min"}, 0.01f, 0.0f, 3600.0f);
    }
}

void shape(Form& f, SpawnShape& s) {
    section("Shape");
    f.combo("Shape", "instantiation.shape.type", s.type, {"point", "circle", "ring", "sphere", "hollow sphere", "box"},
            {"", "", "where new particles appear, relative to the emitter's transform"});
    f.drag("Position", "instantiation.shape.position", s.position, {"m", "finite", "the shape's centre"}, 0.01f);
    const bool disc = s.type == ShapeType::circle || s.type == ShapeType::ring;
    if (disc) {
        f.drag("Normal", "instantiation.shape.normal", s.normal, {"", "non-zero", "the disc faces it"}, 0.01f);
    }
    if (s.type != ShapeType::point && s.type != ShapeType::box) {
        f.drag("Radius", "instantiation.shape.radius", s.radius, {"m", "> 0"}, 0.01f, 0.0f, 1000.0f);
    }
    if (s.type == ShapeType::ring) {
        f.drag("Ring width", "instantiation.shape.ring_width", s.ring_width,
               {"m", "0 .. 2 radius", "a band centred on the circle"}, 0.01f, 0.0f, 1000.0f);
    }
    if (s.type == ShapeType::hollow_sphere) {
        f.drag("Thickness", "instantiation.shape.thickness", s.thickness, {"m", "0 .. radius", "the shell, inwards"},
               0.01f, 0.0f, 1000.0f);
    }
    if (s.type == ShapeType::box) {
        f.drag("Box size", "instantiation.shape.box_size", s.box_size, {"m", "each >= 0", "full edge lengths"}, 0.01f,
               0.0f, 1000.0f);
        f.euler_degrees("Orientation", "instantiation.shape.orientation", s.orientation,
                        {"degrees", "x, then y, then z about the emitter's axes", "orients the box"});
    }
}

void velocity(Form& f, InitialVelocity& v) {
    section("Initial speed");
    f.combo("Speed", "instantiation.velocity.mode", v.mode, {"none", "fixed", "random per axis"},
            {"", "", "in the emitter's frame, before inherited velocity"});
    if (v.mode == InitialVelocity::Mode::fixed) {
        f.drag("Velocity", "instantiation.velocity.fixed", v.fixed, {"m/s", "finite"}, 0.02f);
    } else if (v.mode == InitialVelocity::Mode::per_axis) {
        const FieldInfo info{"m/s", "min <= max", "fixed, or drawn per particle from [min, max]"};
        f.value("X", "instantiation.velocity.per_axis.x", v.per_axis.x, info, 0.02f);
        f.value("Y", "instantiation.velocity.per_axis.y", v.per_axis.y, info, 0.02f);
        f.value("Z", "instantiation.velocity.per_axis.z", v.per_axis.z, info, 0.02f);
    }
}

void space(Form& f, Space& s, std::uint64_t& seed) {
    section("Space");
    f.combo("Space", "space.space", s.space, {"local", "global"},
            {"", "", "local: particles follow the parent's transform; global: they stay where spawned"});
    f.checkbox("Inherit velocity", "space.inherit_velocity", s.inherit_velocity,
               {"", "", "new particles add the parent's velocity"});
    if (s.inherit_velocity) {
        f.drag("Factor", "space.inherit_factor", s.inherit_factor, {"", "finite, usually 0 .. 1", "fraction inherited"},
               0.01f);
    }
    section("Random");
    f.input("Seed", "seed", seed, {"", "any whole number", "keys the emitter's random stream"});
}

}  // namespace

void workspace_spawning(Context& c, InstanceUid uid) {
    Editor& editor = c.editor;
    const SceneEmitter* instance = editor.document().instance(uid);
    if (instance == nullptr || instance->emitter == nullptr) return;
    EmitterDesc draft = *instance->emitter;
    Form form(editor.problems(uid));
    playback(form, draft.playback);
    spawning(form, draft.spawning);
    lifetime(form, draft.instantiation.lifetime);
    shape(form, draft.instantiation.shape);
    velocity(form, draft.instantiation.velocity);
    initial_values(form, draft.instantiation);
    space(form, draft.space, draft.seed);
    apply(editor, form, [&](const std::string& key) { editor.edit_emitter(uid, draft, key); });
    other_problems(form, {"playback", "spawning", "instantiation", "space", "seed"});
}

}  // namespace mote::editor::ui
