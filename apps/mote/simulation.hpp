#pragma once
// What `mote run` and `mote export` simulate: a scene file, an emitter file
// (one instance at the origin), the built-in fountain, or a snapshot to
// resume, with the command line's overrides applied, stepped frame by frame.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "mote/mote.hpp"

#include "input_files.hpp"

namespace mote::cli {

/// Where the simulation comes from and what the command line changes in it.
struct SimulationSource {
    std::string scene;                        ///< scene or emitter file; empty: the built-in fountain
    std::string resume;                       ///< snapshot file to continue from (then `scene` is empty)
    std::optional<std::string> mode;          ///< "engine", "fixed-update" or "fixed-step"
    std::optional<std::string> solver;        ///< "reference" or "grid"
    std::optional<std::uint32_t> threads;     ///< 0: the machine's count; empty: the scene's setting
    std::optional<std::uint32_t> iterations;  ///< collision passes per substep (1 .. 64); empty: the scene's
    std::optional<std::uint32_t> substeps;    ///< collision substeps per update (1 .. 64); empty: the scene's
    std::optional<std::string> scheme;        ///< "gauss_seidel" or "jacobi"; empty: the scene's
    std::optional<std::uint64_t> seed;        ///< replaces every emitter's seed
};

/// A world playing a scene. The scene clock and the frame count carry on
/// from a snapshot when resumed.
struct Simulation {
    std::string label;                 ///< the file, or "built-in fountain"
    SceneDesc scene;                   ///< what the snapshot saves; names and motions
    std::unique_ptr<ThreadPool> pool;  ///< --threads; declared before the world that uses it
    BuiltWorld built;
    double time = 0.0;          ///< the scene clock (unit: s)
    std::int64_t frame = 0;     ///< frames stepped, those before the snapshot included
    std::uint32_t threads = 1;  ///< threads stepping the world
    bool resumed = false;
    InputFiles inputs;  ///< the files read: no output may replace one

    World& world() { return built.world; }
    const World& world() const { return built.world; }
    /// One frame: parent motion at the scene clock, then World::step(dt).
    StepResult step(float dt);
    /// Live particles of every instance.
    std::uint64_t alive() const;
};

/// The simulation `source` describes, playing. Problems go to stderr, each
/// prefixed "mote COMMAND: "; empty when there were any. `dt` numbers the
/// frames of a resumed run (scene time / dt).
std::optional<Simulation> open_simulation(const std::string& command, const SimulationSource& source, float dt);

/// Update modes by their command-line names; empty when unknown.
std::optional<UpdateMode> parse_mode(const std::string& name);

}  // namespace mote::cli
