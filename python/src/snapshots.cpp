// Snapshots: the whole state of a world (io::Snapshot: the scene, every
// particle and random stream, the scene clock), kept in memory to restore
// into the same world, saved to and loaded from snapshot files, and resumed
// into a new world as `mote run --resume` does, bit for bit.

#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cmath>
#include <optional>
#include <string>

#include "mote/io/snapshot_file.hpp"

#include "bindings.hpp"
#include "errors.hpp"
#include "py_types.hpp"

namespace nb = nanobind;

namespace mote::python {
namespace {

PySnapshot take(const PyWorld& w) {
    w.check_idle("World.snapshot");
    return {io::take_snapshot(w.source.file.scene, w.world(), w.time), w.instances, w.frame};
}

// The instances after a restore: the state's, in its order (new ids); the
// names and looks are those at capture, or the scene's for a file.
std::vector<Instance> renamed(const PySnapshot& s, const std::vector<EmitterId>& ids) {
    std::vector<Instance> out;
    const std::vector<SceneEmitter>& scene = s.snapshot.scene.emitters;
    for (std::size_t k = 0; k < ids.size(); ++k) {
        if (k < s.instances.size()) {
            Instance i = s.instances[k];
            i.id = ids[k];
            out.push_back(std::move(i));
        } else {
            out.push_back({ids[k], k < scene.size() ? scene[k].name : "", nullptr, k < scene.size()});
        }
    }
    return out;
}

void adopt(PyWorld& w, const PySnapshot& s, const std::vector<EmitterId>& ids) {
    w.source.file.scene = s.snapshot.scene;
    w.instances = renamed(s, ids);
    w.built.ids.clear();
    for (const Instance& i : w.instances) {
        if (i.from_scene) w.built.ids.push_back(i.id);
    }
    w.time = s.snapshot.time;
    w.frame = s.frame;
}

void restore(PyWorld& w, const PySnapshot& s) {
    w.check_idle("World.restore");
    std::vector<EmitterId> ids;
    const std::vector<Problem> problems = w.world().restore_state(s.snapshot.state, &ids);
    if (!problems.empty()) throw_problems("World.restore", problems);
    adopt(w, s, ids);
}

// As `mote run --resume`: the snapshot's world settings, threads as World().
void resume(PyWorld* self, const PySnapshot& s, std::optional<std::uint32_t> threads) {
    if (threads && *threads > 256)
        throw UsageError("World: threads must be in [0, 256], got " + std::to_string(*threads));
    auto* w = new (self) PyWorld();
    try {
        if (threads) {
            w->threads = *threads == 0 ? ThreadPool::hardware_threads() : *threads;
            w->pool = std::make_unique<ThreadPool>(w->threads);
        } else {
            const std::uint32_t asked = s.snapshot.scene.world.threads.value_or(WorldDesc{}.threads);
            w->threads = asked == 0 ? ThreadPool::hardware_threads() : asked;
        }
        w->built = io::resume(s.snapshot, w->pool.get());
        if (!w->built.problems.empty()) throw_problems("World", w->built.problems);
        w->source.label = "snapshot";
        const std::vector<EmitterId> ids = w->built.ids;
        adopt(*w, s, ids);
    } catch (...) {
        w->~PyWorld();
        throw;
    }
}

PySnapshot load(const std::filesystem::path& path, double dt) {
    io::Loaded<io::Snapshot> loaded = io::load_snapshot(path);
    if (!loaded.ok()) throw_failure(loaded.diagnostics);
    warn(loaded.diagnostics);
    PySnapshot s{std::move(*loaded.value), {}, 0};
    // Validation keeps the time in [0, kMaxStateTime]: as `mote run --resume` counts frames.
    if (dt > 0.0) s.frame = static_cast<std::int64_t>(std::llround(s.snapshot.time / double(float(dt))));
    return s;
}

}  // namespace

void bind_snapshots(nb::module_& m, WorldClass& world) {
    nb::class_<PySnapshot>(m, "Snapshot", "a world's whole state: restore it, save it, resume a World from it")
        .def_prop_ro(
            "time", [](const PySnapshot& s) { return s.snapshot.time; }, "the scene clock (unit: s)")
        .def_ro("frame", &PySnapshot::frame)
        .def(
            "save",
            [](const PySnapshot& s, const std::filesystem::path& path) {
                const std::vector<Problem> problems = io::validate(s.snapshot);
                if (!problems.empty()) throw_problems(path.string(), problems);
                const io::SaveResult saved = io::save_snapshot(path, s.snapshot);
                if (!saved.ok()) throw UsageError("Snapshot.save: " + saved.error);
            },
            nb::arg("path"), "a binary snapshot file, as `mote run --snapshot` writes");
    m.def("load_snapshot", &load, nb::arg("path"), nb::arg("dt") = 1.0f / 60.0f,
          "a snapshot file; `dt` counts its frames (scene time / dt) as `mote run --resume` does");
    world
        .def("__init__", &resume, nb::arg("snapshot"), nb::arg("threads") = nb::none(),
             "a world carrying on from a snapshot, bit for bit (`mote run --resume`)")
        .def("snapshot", &take, "the whole state now, in memory")
        .def("restore", &restore, nb::arg("snapshot"),
             "puts the snapshot's state back; instances get new ids (names are kept), views taken before are "
             "invalid");
}

}  // namespace mote::python
