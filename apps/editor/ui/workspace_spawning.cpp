// The Spawning tab (thesis 5.3.3, Figure 30): playback, spawn mode and
// interval, lifetime, shape, initial speed, space and seed; version 7's
// prewarm, burst list, rate over distance, cone, line and mesh shapes, emit
// from, along-shape speed, randomize and spherize. Only the fields the
// chosen modes use are drawn, as in the thesis.

#include <string>

#include <imgui.h>

#include "mote/io/mesh_file.hpp"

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
    f.checkbox("Prewarm", "playback.prewarm", p.prewarm,
               {"", "", "start as if the start delay and one duration had run (steps of 1/60 s, at most 100,000)"});
}

void burst_row(Form& f, Burst& b, const std::string& path) {
    f.drag("Time", path + ".time", b.time, {"s", ">= 0", "into each emission cycle"}, 0.01f, 0.0f, 3600.0f);
    f.drag("Count min", path + ".count_min", b.count_min, {"particles", "0 .. count max", "fewest a shot spawns"}, 1.0f,
           0, kMaxParticlesLimit);
    f.drag("Count max", path + ".count_max", b.count_max,
           {"particles", "count min .. 100,000,000", "most a shot spawns (uniform in between)"}, 1.0f, 0,
           kMaxParticlesLimit);
    f.drag("Cycles", path + ".cycles", b.cycles, {"shots", ">= 0", "shots per emission cycle; 0: until it ends"}, 1.0f,
           0, 1'000'000);
    if (b.cycles != 1) {
        f.drag("Interval", path + ".interval", b.interval, {"s", ">= 0.0001", "between the shots"}, 0.01f, 0.0001f,
               3600.0f);
    }
    f.slider("Probability", path + ".probability", b.probability, {"", "0 .. 1", "the chance each shot fires"}, 0.0f,
             1.0f);
}

void bursts(Form& f, std::vector<Burst>& list) {
    std::size_t remove = list.size();
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string path = "spawning.bursts[" + std::to_string(i) + "]";
        ImGui::PushID(static_cast<int>(i));
        ImGui::TextUnformatted(("Burst " + std::to_string(i + 1)).c_str());
        ImGui::SameLine();
        if (ImGui::SmallButton("Remove")) remove = i;
        burst_row(f, list[i], path);
        ImGui::PopID();
    }
    bool changed = false;
    if (remove < list.size()) {
        list.erase(list.begin() + static_cast<std::ptrdiff_t>(remove));
        changed = true;
    }
    ImGui::PushID("bursts");
    ImGui::BeginDisabled(list.size() >= kMaxBursts);
    if (ImGui::SmallButton("Add burst")) {
        list.push_back(Burst{});
        changed = true;
    }
    ImGui::EndDisabled();
    ImGui::PopID();
    f.record("spawning.bursts", changed, changed,
             {"", "at most 32", "shots on top of the mode's, at their times in each cycle"});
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
    f.drag("Rate over distance", "spawning.rate_over_distance", s.rate_over_distance,
           {"particles/m", "0 .. 1e6", "per metre the emitter moves, spread along its path; 0: off"}, 0.1f, 0.0f,
           1.0e6f, "%.2f");
    bursts(f, s.bursts);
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

// A mesh shape's file: typed, then loaded (relative to the scene's folder)
// with the button, so that typing does not read a file at every key.
void mesh_file(Form& f, Editor& editor, MeshShape& m) {
    f.text("Mesh file", "instantiation.shape.mesh.path", m.path,
           {"", "OBJ, PLY or glTF 2", "relative to the scene file's folder; Load reads it"});
    ImGui::PushID("spawn_mesh");
    const bool load = ImGui::SmallButton("Load");
    ImGui::PopID();
    if (load) {
        const io::ResolvedMesh loaded = io::load_mesh(editor.mesh_file_path(m.path));
        std::shared_ptr<SpawnMesh> mesh;
        if (loaded.mesh != nullptr) {
            mesh = std::make_shared<SpawnMesh>();
            mesh->vertices.assign(loaded.mesh->vertices().begin(), loaded.mesh->vertices().end());
            mesh->indices.assign(loaded.mesh->indices().begin(), loaded.mesh->indices().end());
        }
        m.geometry = std::move(mesh);  // none on failure: the problem names the file
    }
    f.record("instantiation.shape.mesh", load, load, {"", "at least one triangle", "the triangles sampled"});
    f.drag("Mesh scale", "instantiation.shape.mesh.scale", m.scale, {"", "> 0", "multiplies the file's coordinates"},
           0.01f, 0.0f, 1000.0f);
}

void shape(Form& f, Editor& editor, SpawnShape& s) {
    section("Shape");
    f.combo("Shape", "instantiation.shape.type", s.type,
            {"point", "circle", "ring", "sphere", "hollow sphere", "box", "cone", "line", "mesh"},
            {"", "", "where new particles appear, relative to the emitter's transform"});
    if (s.type != ShapeType::point && s.type != ShapeType::line) {
        f.combo("Emit from", "instantiation.shape.emit_from", s.emit_from, {"volume", "surface", "edge"},
                {"", "", "volume: inside; surface: a shell, faces, a disc's rim; edge: a box's or mesh's edges"});
    }
    f.drag("Position", "instantiation.shape.position", s.position, {"m", "finite", "the shape's centre"}, 0.01f);
    const bool disc = s.type == ShapeType::circle || s.type == ShapeType::ring;
    if (disc) {
        f.drag("Normal", "instantiation.shape.normal", s.normal, {"", "non-zero", "the disc faces it"}, 0.01f);
    }
    if (disc || s.type == ShapeType::sphere || s.type == ShapeType::hollow_sphere || s.type == ShapeType::cone) {
        f.drag("Radius", "instantiation.shape.radius", s.radius, {"m", "> 0", "a cone's: at its base"}, 0.01f, 0.0f,
               1000.0f);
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
    }
    if (s.type == ShapeType::cone) {
        f.degrees("Cone angle", "instantiation.shape.cone_angle", s.cone_angle,
                  {"degrees", "0 .. 90 (exclusive)", "half-angle of the opening"}, 0.5f, 0.0f, 89.9f);
        f.drag("Cone length", "instantiation.shape.cone_length", s.cone_length,
               {"m", ">= 0", "height of its volume along +y; 0: its base only"}, 0.01f, 0.0f, 1000.0f);
    }
    if (s.type == ShapeType::line) {
        f.drag("Line length", "instantiation.shape.line_length", s.line_length,
               {"m", ">= 0", "along the shape's x axis, centred on its position"}, 0.01f, 0.0f, 1000.0f);
    }
    if (s.type == ShapeType::mesh) mesh_file(f, editor, s.mesh);
    if (s.type == ShapeType::box || s.type == ShapeType::cone || s.type == ShapeType::line ||
        s.type == ShapeType::mesh) {
        f.euler_degrees("Orientation", "instantiation.shape.orientation", s.orientation,
                        {"degrees", "x, then y, then z about the emitter's axes", "orients the shape"});
    }
}

void velocity(Form& f, InitialVelocity& v) {
    section("Initial speed");
    f.combo("Speed", "instantiation.velocity.mode", v.mode, {"none", "fixed", "random per axis", "along shape"},
            {"", "", "in the emitter's frame, before inherited velocity; along shape: the shape's normal"});
    if (v.mode == InitialVelocity::Mode::fixed) {
        f.drag("Velocity", "instantiation.velocity.fixed", v.fixed, {"m/s", "finite"}, 0.02f);
    } else if (v.mode == InitialVelocity::Mode::per_axis) {
        const FieldInfo info{"m/s", "min <= max", "fixed, or drawn per particle from [min, max]"};
        f.value("X", "instantiation.velocity.per_axis.x", v.per_axis.x, info, 0.02f);
        f.value("Y", "instantiation.velocity.per_axis.y", v.per_axis.y, info, 0.02f);
        f.value("Z", "instantiation.velocity.per_axis.z", v.per_axis.z, info, 0.02f);
    } else if (v.mode == InitialVelocity::Mode::along_shape) {
        f.value("Speed along shape", "instantiation.velocity.speed", v.speed,
                {"m/s", "finite", "along the shape's direction: its normal, a cone's side, +y of a point or line"},
                0.02f);
    }
    if (v.mode != InitialVelocity::Mode::none) {
        f.slider("Randomize", "instantiation.velocity.randomize", v.randomize,
                 {"", "0 .. 1", "blends the direction towards a random one; the speed is kept"}, 0.0f, 1.0f);
        f.slider("Spherize", "instantiation.velocity.spherize", v.spherize,
                 {"", "0 .. 1", "blends the direction towards the one from the shape's centre"}, 0.0f, 1.0f);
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
    shape(form, editor, draft.instantiation.shape);
    velocity(form, draft.instantiation.velocity);
    initial_values(form, draft.instantiation);
    space(form, draft.space, draft.seed);
    apply(editor, form, [&](const std::string& key) { editor.edit_emitter(uid, draft, key); });
    other_problems(form, {"playback", "spawning", "instantiation", "space", "seed"});
}

}  // namespace mote::editor::ui
