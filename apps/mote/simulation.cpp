#include "simulation.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>

#include "mote/io/emitter_file.hpp"
#include "mote/io/snapshot_file.hpp"

#include "default_scene.hpp"
#include "file_kind.hpp"
#include "validate_command.hpp"

namespace mote::cli {
namespace {

void print(const std::string& command, const std::vector<io::Diagnostic>& diagnostics) {
    for (const io::Diagnostic& d : diagnostics) std::cerr << "mote " << command << ": " << d.message() << "\n";
}

void print(const std::string& command, const std::vector<Problem>& problems) {
    for (const Problem& p : problems) std::cerr << "mote " << command << ": " << p.message() << "\n";
}

SceneDesc builtin_as_scene() {
    const BuiltinScene builtin = default_scene();
    SceneDesc scene;
    scene.world = to_scene_world(builtin.world);
    for (const NamedEmitter& e : builtin.emitters) {
        SceneEmitter s;
        s.name = e.name;
        s.transform = e.transform;
        s.emitter = e.desc;
        scene.emitters.push_back(std::move(s));
    }
    return scene;
}

// An emitter file plays as a scene of one instance at the origin, named
// after the file ("burst" for burst.emitter.json), in the default world.
std::optional<SceneDesc> emitter_as_scene(const std::string& command, const std::string& path) {
    io::Loaded<io::EmitterFile> loaded = io::load_emitter_file(path);
    print(command, loaded.diagnostics);
    if (!loaded.ok()) return std::nullopt;
    SceneEmitter instance;
    const std::filesystem::path file = std::filesystem::path(path).filename();
    const std::string name = file.string();
    const std::size_t suffix = name.find(".emitter.");
    instance.name = suffix != std::string::npos ? name.substr(0, suffix) : file.stem().string();
    instance.emitter = loaded.value->emitter;
    SceneDesc scene;
    scene.emitters.push_back(std::move(instance));
    return scene;
}

// A scene or an emitter file, told apart by its contents, not its name.
std::optional<SceneDesc> scene_from_file(const std::string& command, const std::string& path) {
    std::string error;
    const std::optional<FileHeader> header = sniff_file(path, error);
    if (!header) {
        std::cerr << "mote " << command << ": " << path << ": " << error << "\n";
        return std::nullopt;
    }
    switch (header->kind) {
        case FileKind::emitter: return emitter_as_scene(command, path);
        case FileKind::scene: {
            std::optional<io::SceneFile> file = load_scene_for(command, path);
            if (!file) return std::nullopt;
            return std::move(file->scene);
        }
        case FileKind::snapshot:
            std::cerr << "mote " << command << ": " << path << " is a snapshot: carry on from it with --resume " << path
                      << "\n";
            return std::nullopt;
        case FileKind::look:
            std::cerr << "mote " << command << ": " << path
                      << " is a look file: it has no emitter to run; name it in an emitter's \"render\"\n";
            return std::nullopt;
    }
    return std::nullopt;
}

void apply_world_overrides(const SimulationSource& source, SceneWorld& world) {
    if (source.mode) world.update_mode = *parse_mode(*source.mode);
    if (source.solver) world.solver = *source.solver == "reference" ? SolverKind::reference : SolverKind::grid;
    if (source.iterations) world.collision_iterations = *source.iterations;
    if (source.substeps) world.collision_substeps = *source.substeps;
    if (source.scheme) {
        world.collision_scheme = *source.scheme == "jacobi" ? CollisionScheme::jacobi : CollisionScheme::gauss_seidel;
    }
}

}  // namespace

std::optional<UpdateMode> parse_mode(const std::string& name) {
    if (name == "engine" || name == "engine_par") return UpdateMode::engine_par;
    if (name == "fixed-update" || name == "fixed_update") return UpdateMode::fixed_update;
    if (name == "fixed-step" || name == "fixed_time_step") return UpdateMode::fixed_time_step;
    return std::nullopt;
}

StepResult Simulation::step(float dt) {
    apply_motion(built.world, scene, built.ids, time);
    apply_collider_motion(built.world, scene, built.colliders, time + dt);
    const StepResult result = built.world.step(dt);
    time += dt;
    ++frame;
    return result;
}

std::uint64_t Simulation::alive() const {
    std::uint64_t n = 0;
    for (const EmitterId id : built.ids) n += built.world.stats(id).alive;
    return n;
}

std::optional<Simulation> open_simulation(const std::string& command, const SimulationSource& source, float dt) {
    Simulation sim;
    if (source.threads) {
        sim.threads = *source.threads == 0 ? ThreadPool::hardware_threads() : *source.threads;
        sim.pool = std::make_unique<ThreadPool>(sim.threads);
    }

    if (!source.resume.empty()) {
        if (source.seed) {
            std::cerr << "mote " << command
                      << ": --seed cannot change a resumed run (its streams are in the snapshot)\n";
            return std::nullopt;
        }
        io::Loaded<io::Snapshot> loaded = io::load_snapshot(source.resume);
        print(command, loaded.diagnostics);
        if (!loaded.ok()) return std::nullopt;
        io::Snapshot& snapshot = *loaded.value;
        apply_world_overrides(source, snapshot.scene.world);
        sim.built = io::resume(snapshot, sim.pool.get());
        if (!sim.built.problems.empty()) {  // only the options' overrides can break what was read
            for (const Problem& p : sim.built.problems) {
                std::cerr << "mote " << command << ": " << source.resume << ": " << p.message() << "\n";
            }
            return std::nullopt;
        }
        sim.label = source.resume;
        sim.inputs.add(source.resume, "the snapshot resumed");
        sim.scene = std::move(snapshot.scene);
        sim.time = snapshot.time;
        // Validation keeps the time in [0, kMaxStateTime] and --dt >= 1e-6: at most 1e15 frames.
        sim.frame = static_cast<std::int64_t>(std::llround(snapshot.time / double(dt)));
        sim.resumed = true;
    } else {
        if (source.scene.empty()) {
            sim.scene = builtin_as_scene();
            sim.label = "built-in fountain";
        } else {
            std::optional<SceneDesc> scene = scene_from_file(command, source.scene);
            if (!scene) return std::nullopt;
            sim.scene = std::move(*scene);
            sim.label = source.scene;
            sim.inputs.add(source.scene, "the file read");
            sim.inputs.add_emitter_files(source.scene, sim.scene);
        }
        apply_world_overrides(source, sim.scene.world);
        if (source.seed) {
            for (SceneEmitter& e : sim.scene.emitters) {
                if (e.emitter != nullptr) e.emitter->seed = *source.seed;
            }
        }
        sim.built = build_world(sim.scene, sim.pool.get());
        if (!sim.built.problems.empty()) {  // a file's problems were reported when read; these are the options'
            print(command, sim.built.problems);
            return std::nullopt;
        }
        sim.built.world.play();
    }
    if (!source.threads) {
        const std::uint32_t asked = sim.scene.world.threads.value_or(WorldDesc{}.threads);
        sim.threads = asked == 0 ? ThreadPool::hardware_threads() : asked;
    }
    return sim;
}

}  // namespace mote::cli
