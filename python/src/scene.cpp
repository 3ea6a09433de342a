// Scenes and emitter files through mote::io, and the world settings a scene
// stores, with the names `mote run`'s options use.

#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <filesystem>
#include <optional>
#include <string>

#include "mote/io/emitter_file.hpp"
#include "mote/io/resource_cache.hpp"
#include "mote/io/scene_file.hpp"

#include "bindings.hpp"
#include "errors.hpp"
#include "py_types.hpp"

namespace nb = nanobind;

namespace mote::python {
namespace {

namespace fs = std::filesystem;

io::ReadOptions read_options(bool strict) {
    io::ReadOptions options;
    options.strict = strict;
    return options;
}

PyScene load_scene(const std::filesystem::path& path, bool strict) {
    io::ResourceCache cache;
    io::Loaded<io::SceneFile> loaded = io::load_scene_file(path, cache, read_options(strict));
    if (!loaded.ok()) throw_failure(loaded.diagnostics);
    warn(loaded.diagnostics);
    return {std::move(*loaded.value), path.string(), path.parent_path()};
}

PyEmitter load_emitter(const std::filesystem::path& path, bool strict) {
    io::Loaded<io::EmitterFile> loaded = io::load_emitter_file(path, read_options(strict));
    if (!loaded.ok()) throw_failure(loaded.diagnostics);
    warn(loaded.diagnostics);
    return {loaded.value->emitter, loaded.value->render};
}

PyEmitter emitter_from_json(const std::string& text, const std::string& name) {
    io::Loaded<io::EmitterFile> loaded = io::read_emitter_file_json(text, name);
    if (!loaded.ok()) throw_failure(loaded.diagnostics);
    warn(loaded.diagnostics);
    return {loaded.value->emitter, loaded.value->render};
}

// As `mote run` plays an emitter file: one instance at the origin, in the
// default world.
PyScene scene_of(const PyEmitter& emitter, const std::string& name) {
    if (emitter.desc == nullptr) throw UsageError("Scene.from_emitter: the emitter is empty");
    PyScene scene;
    SceneEmitter instance;
    instance.name = name;
    instance.emitter = emitter.desc;
    scene.file.scene.emitters.push_back(std::move(instance));
    scene.file.looks.push_back(emitter.render);
    scene.label = name;
    return scene;
}

template <typename Enum>
Enum parse(const std::string& text, std::initializer_list<std::pair<const char*, Enum>> names, const char* what) {
    std::string known;
    for (const auto& [name, value] : names) {
        if (text == name) return value;
        known += (known.empty() ? "" : ", ") + std::string(name);
    }
    throw UsageError(std::string("Scene.") + what + ": must be one of " + known + ", got '" + text + "'");
}

UpdateMode parse_mode(const std::string& text) {
    return parse<UpdateMode>(text,
                             {{"engine_par", UpdateMode::engine_par},
                              {"engine", UpdateMode::engine_par},
                              {"fixed_update", UpdateMode::fixed_update},
                              {"fixed-update", UpdateMode::fixed_update},
                              {"fixed_time_step", UpdateMode::fixed_time_step},
                              {"fixed-step", UpdateMode::fixed_time_step}},
                             "update_mode");
}

// One numeric world setting as a read-write property of the Scene.
template <typename Field>
void setting(nb::class_<PyScene>& c, const char* name, Field WorldSettings::*field, const char* doc) {
    c.def_prop_rw(
        name, [field](const PyScene& s) { return s.file.scene.world.*field; },
        [field](PyScene& s, Field value) { s.file.scene.world.*field = value; }, doc);
}

void bind_emitter(nb::module_& m) {
    nb::class_<PyEmitter>(m, "EmitterDesc", "An emitter file's emission settings (and its look, when it has one)")
        .def_static("from_json", &emitter_from_json, nb::arg("text"), nb::arg("name") = "<string>",
                    "An emitter from the text of a JSON emitter file; `name` labels its problems")
        .def_prop_rw(
            "seed", [](const PyEmitter& e) { return e.desc->seed; },
            [](PyEmitter& e, std::uint64_t seed) { e.desc->seed = seed; }, "keys the emitter's random stream")
        .def("to_json",
             [](const PyEmitter& e) {
                 return io::write_emitter_json(io::EmitterFile{e.desc, e.render});
             })
        .def(
            "save",
            [](const PyEmitter& e, const std::filesystem::path& path, bool binary) {
                const io::SaveResult saved = io::save_emitter(path, io::EmitterFile{e.desc, e.render},
                                                              binary ? io::Format::binary : io::Format::json);
                if (!saved.ok()) throw UsageError("EmitterDesc.save: " + saved.error);
            },
            nb::arg("path"), nb::arg("binary") = false)
        .def(
            "problems",
            [](const PyEmitter& e) {
                std::vector<io::Diagnostic> list;
                for (const Problem& p : validate(*e.desc))
                    list.push_back({io::Severity::error, "", 0, 0, p.path, p.rule, p.value});
                return list;
            },
            "every rule the settings break (empty when valid)");
    m.def("load_emitter", &load_emitter, nb::arg("path"), nb::arg("strict") = false,
          "An emitter file, JSON or binary; ValidationError lists every problem");
}

// The world's settings as properties of the Scene, with `mote run`'s names
// for the choices; bad values are caught when a World is built from it.
void bind_world_settings(nb::class_<PyScene>& scene) {
    scene
        .def_prop_rw(
            "update_mode", [](const PyScene& s) { return std::string(to_string(s.file.scene.world.update_mode)); },
            [](PyScene& s, const std::string& mode) { s.file.scene.world.update_mode = parse_mode(mode); },
            "engine_par, fixed_update or fixed_time_step (`mote run --mode`)")
        .def_prop_rw(
            "solver", [](const PyScene& s) { return std::string(to_string(s.file.scene.world.solver)); },
            [](PyScene& s, const std::string& name) {
                s.file.scene.world.solver = parse<SolverKind>(
                    name, {{"reference", SolverKind::reference}, {"grid", SolverKind::grid}}, "solver");
            },
            "reference or grid")
        .def_prop_rw(
            "collision_scheme",
            [](const PyScene& s) { return std::string(to_string(s.file.scene.world.collision_scheme)); },
            [](PyScene& s, const std::string& name) {
                s.file.scene.world.collision_scheme = parse<CollisionScheme>(
                    name, {{"gauss_seidel", CollisionScheme::gauss_seidel}, {"jacobi", CollisionScheme::jacobi}},
                    "collision_scheme");
            },
            "gauss_seidel or jacobi")
        .def_prop_rw(
            "threads", [](const PyScene& s) { return s.file.scene.world.threads; },
            [](PyScene& s, std::optional<std::uint32_t> n) { s.file.scene.world.threads = n; },
            "threads the scene asks for (None: the default, 1)");
    setting(scene, "fixed_dt", &SceneWorld::fixed_dt, "(unit: s)");
    setting(scene, "max_substeps", &SceneWorld::max_substeps, "fixed steps one step may consume");
    setting(scene, "collision_iterations", &SceneWorld::collision_iterations, "`mote run --iterations`");
    setting(scene, "collision_substeps", &SceneWorld::collision_substeps, "`mote run --substeps`");
    setting(scene, "max_collision_substeps", &SceneWorld::max_collision_substeps, "for fast pairs");
    setting(scene, "restitution_threshold", &SceneWorld::restitution_threshold, "(unit: m/s)");
    setting(scene, "max_depenetration_speed", &SceneWorld::max_depenetration_speed, "(unit: m/s)");
}

}  // namespace

void bind_scene(nb::module_& m) {
    bind_emitter(m);
    nb::class_<PyScene> scene(m, "Scene", "A scene file: world settings, named instances, colliders, view, looks");
    scene
        .def_static("from_emitter", &scene_of, nb::arg("emitter"), nb::arg("name") = "emitter",
                    "One instance of `emitter` at the origin in the default world, as `mote run` plays an emitter "
                    "file")
        .def_ro("label", &PyScene::label)
        .def_prop_ro("emitter_names",
                     [](const PyScene& s) {
                         std::vector<std::string> names;
                         for (const SceneEmitter& e : s.file.scene.emitters) names.push_back(e.name);
                         return names;
                     })
        .def(
            "emitter",
            [](const PyScene& s, std::size_t k) {
                if (k >= s.file.scene.emitters.size())
                    throw UsageError("Scene.emitter: no instance " + std::to_string(k));
                return PyEmitter{s.file.scene.emitters[k].emitter, s.file.looks.size() > k ? s.file.looks[k] : nullptr};
            },
            nb::arg("index"), "instance `index`'s emitter, shared with the scene: an edit shows in both")
        .def(
            "set_seed",
            [](PyScene& s, std::uint64_t seed) {
                for (SceneEmitter& e : s.file.scene.emitters) {
                    if (e.emitter != nullptr) e.emitter->seed = seed;
                }
            },
            nb::arg("seed"), "every emitter's seed, as `mote run --seed`")
        .def(
            "save",
            [](const PyScene& s, const std::filesystem::path& path, bool binary) {
                const io::SaveResult saved =
                    io::save_scene(path, s.file, binary ? io::Format::binary : io::Format::json);
                if (!saved.ok()) throw UsageError("Scene.save: " + saved.error);
            },
            nb::arg("path"), nb::arg("binary") = false);
    bind_world_settings(scene);
    m.def("load_scene", &load_scene, nb::arg("path"), nb::arg("strict") = false,
          "A scene file, JSON or binary, with the emitter and mesh files it names; ValidationError lists every "
          "problem");
}

}  // namespace mote::python
