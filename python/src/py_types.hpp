#pragma once
// What the Python objects hold. A World keeps the scene it plays (names,
// scripted motions, what a snapshot saves) and steps it exactly as
// `mote run` does (apps/mote/simulation.cpp), so the same scene, frames and
// dt give the same state hash from Python as from the CLI.

#include <nanobind/nanobind.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mote/io/scene_file.hpp"
#include "mote/io/snapshot_file.hpp"
#include "mote/mote.hpp"
#include "mote/render/render_desc.hpp"
#include "mote/render/view_desc.hpp"

namespace mote::python {

/// An emitter file's two resources (the look is null when it has none).
struct PyEmitter {
    std::shared_ptr<EmitterDesc> desc;
    std::shared_ptr<render::RenderDesc> render;
};

/// A scene with its view and looks, and the folder its relative paths
/// (textures) are read from.
struct PyScene {
    io::SceneFile file;
    std::string label;  ///< the file, or what made it; labels problems
    std::filesystem::path folder;
};

/// One instance of the world, in creation order: its name and look.
struct Instance {
    EmitterId id;
    std::string name;
    std::shared_ptr<render::RenderDesc> look;  ///< null: the default look
    bool from_scene = false;                   ///< scene instances follow the scene's motion
};

struct PyWorld {
    PyScene source;                    ///< scene, view, looks; the scene is what snapshots save
    std::unique_ptr<ThreadPool> pool;  ///< threads=; declared before the world that uses it
    BuiltWorld built;
    std::vector<Instance> instances;  ///< every live instance, in creation order
    double time = 0.0;                ///< the scene clock (unit: s)
    std::int64_t frame = 0;           ///< frames stepped
    std::uint32_t threads = 1;        ///< threads stepping the world
    /// step() and run() let go of the GIL: another Python thread may call in
    /// meanwhile, and must be refused rather than race the step.
    bool stepping = false;

    World& world() { return built.world; }
    const World& world() const { return built.world; }
    /// The instance a Python argument names: an EmitterId or a unique name.
    /// UsageError, naming `function`, when it names none that is alive.
    EmitterId resolve(nanobind::handle emitter, const char* function) const;
    const Instance& instance(EmitterId id) const;
    /// UsageError while another Python thread is stepping this world.
    void check_idle(const char* function) const;
    /// One frame as `mote run` steps it: parent and collider motion at the
    /// scene clock, World::step(dt), the clock on.
    StepResult step(float dt);
};

/// A snapshot in memory: io::Snapshot (scene, state, scene clock) and what
/// the World needs besides to carry on (names, looks, frames).
struct PySnapshot {
    io::Snapshot snapshot;
    std::vector<Instance> instances;  ///< ids are those at capture time
    std::int64_t frame = 0;
};

std::string describe(EmitterId id);

}  // namespace mote::python
