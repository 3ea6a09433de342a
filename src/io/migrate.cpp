#include "migrate.hpp"

#include <array>

#include "mote/io/emitter_file.hpp"
#include "mote/io/scene_file.hpp"

namespace mote::io::detail {
namespace {

// Version 2 added the world colliders: a scene's "colliders" list and a
// particle collider's layer_mask and friction. A version 1 file has none of
// them, and their defaults are what version 1 meant (no world colliders to
// meet), so the step has nothing to change.
void version_1_to_2(Json&) {}

// Version 3 added friction between particles and against the boundary. The
// boundary's is off by default, as version 2 meant; between particles it is
// on by default, so a version 2 emitter gets it turned off. Nodes that are
// not objects are left for the reader to report.
void no_friction_between_particles(Json& emitter) {
    if (!emitter.is_object()) return;
    if (emitter.contains("physics") && !emitter["physics"].is_object()) return;
    Json& physics = emitter["physics"];
    if (physics.contains("collider") && !physics["collider"].is_object()) return;
    physics["collider"]["friction_between_particles"] = false;
}

void emitter_2_to_3(Json& root) { no_friction_between_particles(root); }

// A scene's emitters stored inline; those named by path migrate by their own
// version. Its world took no more substeps than collision_substeps.
void scene_2_to_3(Json& root) {
    if (!root.is_object()) return;
    if (!root.contains("world") || root["world"].is_object()) root["world"]["max_collision_substeps"] = 1u;
    if (!root.contains("emitters") || !root["emitters"].is_array()) return;
    for (Json& instance : root["emitters"]) {
        if (instance.is_object() && instance.contains("emitter")) no_friction_between_particles(instance["emitter"]);
    }
}

// Version 4 added collision groups across emitters and particle-particle
// contact events; both are off by default, as version 3 meant.
void version_3_to_4(Json&) {}

// Version 5 added "generator", the program that wrote the file: nothing to
// migrate, files before it simply have none.
void version_4_to_5(Json&) {}

// Version 6 added the looks' new blocks (flipbooks, soft particles, trails,
// user meshes) and look files, whose defaults draw as version 5 did; the
// thesis's lights, which rename two fields (light_5_to_6); and the view's
// output, whose default is sRGB (view_5_to_6).
void version_5_to_6(Json&) {}

// Version 5 drew linear values without the transfer curve, so a scene keeps
// that, and the view's default colours it was drawn with (version 6's
// defaults are those colours in linear light): render::version5_view().
void view_5_to_6(Json& root) {
    if (!root.is_object()) return;
    if (!root.contains("view")) root["view"] = Json::object();
    Json& view = root["view"];
    if (!view.is_object()) return;  // the reader reports it
    if (!view.contains("output")) view["output"] = Json::object();
    if (view["output"].is_object()) view["output"]["srgb"] = false;
    if (!view.contains("background")) view["background"] = {0.06f, 0.065f, 0.08f};
    if (!view.contains("ground")) view["ground"] = Json::object();
    if (view["ground"].is_object() && !view["ground"].contains("color"))
        view["ground"]["color"] = {0.32f, 0.33f, 0.36f};
}

// Version 6's lights (the thesis's): use_particle_color became color_source
// ("particle" or "fixed"), and max_lights, a subsample of 8 by default,
// became subsample, whose default 0 makes every particle a light. A version 5
// per_particle light keeps its subsample. Nodes of the wrong type are left
// for the reader to report.
void light_5_to_6(Json& look) {
    if (!look.is_object() || !look.contains("light") || !look["light"].is_object()) return;
    Json& light = look["light"];
    if (light.contains("use_particle_color")) {
        const Json& use = light["use_particle_color"];
        if (use.is_boolean()) {
            light["color_source"] = use.get<bool>() ? "particle" : "fixed";
            light.erase("use_particle_color");
        }
    }
    if (light.contains("max_lights")) {
        light["subsample"] = light["max_lights"];
        light.erase("max_lights");
    } else if (light.contains("mode") && light["mode"] == "per_particle" && !light.contains("subsample")) {
        light["subsample"] = 8u;  // version 5's default
    }
}

// Version 7 added motion authoring: force fields and drag, velocity and its
// limit over the lifetime, gravity's direction and scale, the cone, line and
// mesh shapes, emit from, bursts, rate over distance, prewarm, initial
// rotation, size and colour, sub-emitters, world force fields, and the look's
// spin and per-axis size. Every default moves and draws as version 6 did.
void version_6_to_7(Json&) {}

void emitter_5_to_6(Json& root) {
    version_5_to_6(root);
    if (root.is_object() && root.contains("render")) light_5_to_6(root["render"]);
}

void scene_5_to_6(Json& root) {
    view_5_to_6(root);
    if (!root.is_object() || !root.contains("emitters") || !root["emitters"].is_array()) return;
    for (Json& instance : root["emitters"]) {
        if (!instance.is_object() || !instance.contains("emitter") || !instance["emitter"].is_object()) continue;
        if (instance["emitter"].contains("render")) light_5_to_6(instance["emitter"]["render"]);
    }
}

constexpr std::array<JsonMigration, 6> kEmitterSteps{{{1, version_1_to_2},
                                                      {2, emitter_2_to_3},
                                                      {3, version_3_to_4},
                                                      {4, version_4_to_5},
                                                      {5, emitter_5_to_6},
                                                      {6, version_6_to_7}}};
constexpr std::array<JsonMigration, 6> kSceneSteps{{{1, version_1_to_2},
                                                    {2, scene_2_to_3},
                                                    {3, version_3_to_4},
                                                    {4, version_4_to_5},
                                                    {5, scene_5_to_6},
                                                    {6, version_6_to_7}}};
static_assert(kEmitterSteps.size() == kEmitterVersion - 1, "one emitter migration per older version");
static_assert(kSceneSteps.size() == kSceneVersion - 1, "one scene migration per older version");

}  // namespace

void migrate(Json& root, std::uint32_t version, std::span<const JsonMigration> steps) {
    for (const JsonMigration& step : steps) {
        if (step.from_version == version) {
            step.apply(root);
            ++version;
        }
    }
}

std::span<const JsonMigration> emitter_migrations() { return kEmitterSteps; }
std::span<const JsonMigration> scene_migrations() { return kSceneSteps; }

}  // namespace mote::io::detail
