// The World: built from a scene as `mote run` builds it, stepped frame by
// frame as `mote run` steps it, with its instances by id or by name.

#include <nanobind/stl/array.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "errors.hpp"
#include "py_types.hpp"

namespace nb = nanobind;

namespace mote::python {

std::string describe(EmitterId id) {
    return "EmitterId(" + std::to_string(id.index) + ", " + std::to_string(id.generation) + ")";
}

const Instance& PyWorld::instance(EmitterId id) const {
    for (const Instance& i : instances) {
        if (i.id == id) return i;
    }
    throw UsageError(describe(id) + " is not an instance of this world");
}

void PyWorld::check_idle(const char* function) const {
    if (stepping) {
        throw UsageError(std::string(function) +
                         ": the world is stepping on another thread (a World is used from one "
                         "thread at a time)");
    }
}

EmitterId PyWorld::resolve(nb::handle emitter, const char* function) const {
    check_idle(function);
    if (nb::isinstance<nb::str>(emitter)) {
        const std::string name = nb::cast<std::string>(emitter);
        const Instance* found = nullptr;
        for (const Instance& i : instances) {
            if (i.name != name) continue;
            if (found != nullptr) {
                throw UsageError(std::string(function) + ": several instances are named '" + name +
                                 "': pass an EmitterId from World.emitters()");
            }
            found = &i;
        }
        if (found == nullptr) throw UsageError(std::string(function) + ": no instance is named '" + name + "'");
        return found->id;
    }
    EmitterId id;
    if (!nb::try_cast(emitter, id)) {
        throw UsageError(std::string(function) + ": an emitter is an EmitterId or a name, got " +
                         nb::cast<std::string>(nb::str(emitter.type())));
    }
    if (!world().is_valid(id)) {
        throw UsageError(std::string(function) + ": " + describe(id) +
                         " is not alive (destroyed, or replaced by a restore)");
    }
    return id;
}

StepResult PyWorld::step(float dt) {
    // Only the scene's instances follow its motions; built.ids are theirs.
    apply_motion(built.world, source.file.scene, built.ids, time);
    apply_collider_motion(built.world, source.file.scene, built.colliders, time + dt);
    const StepResult result = built.world.step(dt);
    time += dt;
    ++frame;
    return result;
}

namespace {

// As open_simulation: threads= makes a pool of that many (0: one per core);
// none leaves the scene's own setting to the world.
void build(PyWorld* self, const PyScene& scene, std::optional<std::uint32_t> threads, bool play) {
    if (threads && *threads > 256)
        throw UsageError("World: threads must be in [0, 256], got " + std::to_string(*threads));
    auto* w = new (self) PyWorld();
    try {
        w->source = scene;
        if (threads) {
            w->threads = *threads == 0 ? ThreadPool::hardware_threads() : *threads;
            w->pool = std::make_unique<ThreadPool>(w->threads);
        } else {
            const std::uint32_t asked = scene.file.scene.world.threads.value_or(WorldDesc{}.threads);
            w->threads = asked == 0 ? ThreadPool::hardware_threads() : asked;
        }
        w->built = build_world(w->source.file.scene, w->pool.get());
        if (!w->built.problems.empty()) throw_problems(scene.label, w->built.problems);
        for (std::size_t k = 0; k < w->built.ids.size(); ++k) {
            const auto& looks = w->source.file.looks;
            w->instances.push_back(
                {w->built.ids[k], w->source.file.scene.emitters[k].name, k < looks.size() ? looks[k] : nullptr, true});
        }
        if (play) w->built.world.play();
    } catch (...) {
        w->~PyWorld();
        throw;
    }
}

float checked_dt(double dt, const char* function) {
    if (!std::isfinite(dt) || dt < 0.0 || dt > 10.0) {
        throw UsageError(std::string(function) + ": dt must be finite and in [0, 10] s, got " + std::to_string(dt));
    }
    return static_cast<float>(dt);
}

nb::dict step_result(const StepResult& r) {
    nb::dict d;
    d["updates"] = r.updates;
    d["simulated_time"] = r.simulated_time;
    d["dropped_time"] = r.dropped_time;
    return d;
}

// Frames are stepped with the GIL released, so other Python threads go on
// meanwhile; the world is marked busy (under the GIL) for as long.
class Stepping {
public:
    Stepping(PyWorld& w, const char* function) : w_(w) {
        w.check_idle(function);
        w.stepping = true;
    }
    ~Stepping() { w_.stepping = false; }
    Stepping(const Stepping&) = delete;
    Stepping& operator=(const Stepping&) = delete;

private:
    PyWorld& w_;
};

nb::dict run(PyWorld& w, std::int64_t frames, double dt) {
    if (frames < 0) throw UsageError("World.run: frames must be >= 0, got " + std::to_string(frames));
    const float step_dt = checked_dt(dt, "World.run");
    StepResult total;
    {
        Stepping busy(w, "World.run");
        nb::gil_scoped_release unlocked;
        for (std::int64_t k = 0; k < frames; ++k) {
            const StepResult r = w.step(step_dt);
            total.updates += r.updates;
            total.simulated_time += r.simulated_time;
            total.dropped_time += r.dropped_time;
        }
    }
    return step_result(total);
}

using Playback = void (World::*)(EmitterId);

// Per instance with an emitter, the whole world without.
void playback(PyWorld& w, nb::handle emitter, Playback each, void (World::*all)(), const char* function) {
    if (emitter.is_none()) {
        w.check_idle(function);
        (w.world().*all)();
    } else {
        (w.world().*each)(w.resolve(emitter, function));
    }
}

void bind_ids(nb::module_& m) {
    nb::class_<EmitterId>(m, "EmitterId", "The handle of an instance: an index and a generation")
        .def(nb::init<>())
        .def("__init__",
             [](EmitterId* id, std::uint32_t index, std::uint32_t generation) {
                 new (id) EmitterId{index, generation};
             })
        .def_ro("index", &EmitterId::index)
        .def_ro("generation", &EmitterId::generation)
        .def_prop_ro("is_null", &EmitterId::is_null)
        .def("__eq__", [](const EmitterId& a, const EmitterId& b) { return a == b; })
        .def("__hash__", [](const EmitterId& id) { return (std::uint64_t(id.index) << 32) | id.generation; })
        .def("__repr__", &describe);
}

StepResult step_once(PyWorld& w, double dt) {
    const float step_dt = checked_dt(dt, "World.step");
    Stepping busy(w, "World.step");
    nb::gil_scoped_release unlocked;
    return w.step(step_dt);
}

EmitterId create_emitter(PyWorld& w, const PyEmitter& e, const std::string& name, std::array<float, 3> position) {
    w.check_idle("World.create_emitter");
    if (e.desc == nullptr) throw UsageError("World.create_emitter: the emitter is empty");
    // An instance simulates its last valid desc; a new one has none to fall back on.
    const std::vector<Problem> problems = validate(*e.desc);
    if (!problems.empty()) throw_problems("World.create_emitter", problems);
    Transform t;
    t.position = {position[0], position[1], position[2]};
    const EmitterId id = w.world().create_emitter(e.desc, t);
    w.instances.push_back({id, name, e.render, false});
    return id;
}

// The scene's instances stay: their places in the scene are what scripted
// motion, snapshots and events refer to.
void destroy_emitter(PyWorld& w, nb::handle e) {
    const EmitterId id = w.resolve(e, "World.destroy_emitter");
    if (w.instance(id).from_scene) {
        throw UsageError("World.destroy_emitter: " + describe(id) +
                         " is one of the scene's instances (stop it instead)");
    }
    w.world().destroy_emitter(id);
    std::erase_if(w.instances, [id](const Instance& i) { return i.id == id; });
}

void bind_stepping(WorldClass& world) {
    world.def_ro("time", &PyWorld::time, "the scene clock (unit: s)")
        .def_ro("frame", &PyWorld::frame, "frames stepped")
        .def_ro("threads", &PyWorld::threads)
        .def(
            "step", [](PyWorld& w, double dt) { return step_result(step_once(w, dt)); }, nb::arg("dt") = 1.0f / 60.0f,
            "one frame of dt seconds (views taken before are no longer valid)")
        .def("run", &run, nb::arg("frames"), nb::arg("dt") = 1.0f / 60.0f, "`frames` frames of dt, as `mote run`")
        .def(
            "state_hash",
            [](const PyWorld& w) {
                w.check_idle("World.state_hash");
                return w.world().state_hash();
            },
            "the determinism hash, as `mote run` prints it (format(h, '016x'))");
}

void bind_instances(WorldClass& world) {
    world
        .def(
            "emitters",
            [](const PyWorld& w) {
                std::vector<EmitterId> ids;
                for (const Instance& i : w.instances) ids.push_back(i.id);
                return ids;
            },
            "live instances in creation order")
        .def(
            "names",
            [](const PyWorld& w) {
                std::vector<std::string> names;
                for (const Instance& i : w.instances) names.push_back(i.name);
                return names;
            },
            "their names, in the same order")
        .def(
            "emitter", [](const PyWorld& w, nb::handle e) { return w.resolve(e, "World.emitter"); }, nb::arg("name"),
            "the id of the instance with this name")
        .def(
            "name", [](const PyWorld& w, nb::handle e) { return w.instance(w.resolve(e, "World.name")).name; },
            nb::arg("emitter"))
        .def("create_emitter", &create_emitter, nb::arg("emitter"), nb::arg("name") = "",
             nb::arg("position") = std::array<float, 3>{0, 0, 0},
             "adds a stopped instance of `emitter` (shared: edits show at its next update)")
        .def("destroy_emitter", &destroy_emitter, nb::arg("emitter"));
}

void bind_playback(WorldClass& world) {
    world
        .def(
            "play", [](PyWorld& w, nb::handle e) { playback(w, e, &World::play, &World::play, "World.play"); },
            nb::arg("emitter") = nb::none(), "one instance (from stopped: start over), or the scene's play")
        .def(
            "pause", [](PyWorld& w, nb::handle e) { playback(w, e, &World::pause, &World::pause, "World.pause"); },
            nb::arg("emitter") = nb::none())
        .def(
            "stop", [](PyWorld& w, nb::handle e) { playback(w, e, &World::stop, &World::stop, "World.stop"); },
            nb::arg("emitter") = nb::none(), "clears the particles and time")
        .def(
            "restart", [](PyWorld& w, nb::handle e) { w.world().restart(w.resolve(e, "World.restart")); },
            nb::arg("emitter"))
        .def(
            "state",
            [](const PyWorld& w, nb::handle e) {
                return std::string(to_string(w.world().state(w.resolve(e, "World.state"))));
            },
            nb::arg("emitter"), "'stopped', 'playing' or 'paused'");
}

}  // namespace

WorldClass bind_world(nb::module_& m) {
    bind_ids(m);
    WorldClass world(m, "World", "A world playing a scene, stepped as `mote run` steps it");
    world.def("__init__", &build, nb::arg("scene"), nb::arg("threads") = nb::none(), nb::arg("play") = true,
              "Builds the scene's instances, colliders and volumes and plays it. threads: worker threads, the "
              "calling one included (0: one per core; None: the scene's setting); results are the same bits "
              "whatever the count");
    bind_stepping(world);
    bind_instances(world);
    bind_playback(world);
    return world;
}

}  // namespace mote::python
