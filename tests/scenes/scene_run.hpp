#pragma once
// A scene file of scenes/ loaded, built and stepped as `mote run` steps it:
// parent motion applied at the scene time before each World::step of one
// fixed time step. The tests then check what each scene is meant to show.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mote/io/scene_file.hpp"
#include "mote/scene.hpp"

namespace mote::scenes_test {

inline const std::filesystem::path kScenes = std::filesystem::path(MOTE_SOURCE_DIR) / "scenes";

class SceneRun {
public:
    /// Loads scenes/<file> strictly (an unknown field is an error), reporting
    /// every diagnostic and validation problem as a test failure; null if it
    /// cannot be run.
    static std::unique_ptr<SceneRun> load(const std::string& file);

    World& world() { return built_.world; }
    const SceneDesc& scene() const { return file_.scene; }
    const io::SceneFile& file() const { return file_; }
    /// The instance of the scene's emitter named `name`; fails the test if none.
    EmitterId id(std::string_view name) const;
    const SceneEmitter& emitter(std::string_view name) const;
    /// The look of the emitter named `name`; fails the test (and aborts) if
    /// there is no such emitter or it has no look.
    const render::RenderDesc& look(std::string_view name) const;
    const EmitterStats& stats(std::string_view name) const { return built_.world.stats(id(name)); }
    ParticleView particles(std::string_view name) const { return built_.world.particles(id(name)); }

    /// The frame time: one fixed step of the scene's world (unit: s).
    float dt() const { return file_.scene.world.fixed_dt; }
    /// Scene time of the next step (unit: s).
    double time() const { return time_; }
    int frame() const { return frame_; }

    /// apply_motion at the scene time and apply_collider_motion at the end
    /// of the step, then one World::step of dt().
    void step();

private:
    SceneRun(io::SceneFile file, BuiltWorld built) : file_(std::move(file)), built_(std::move(built)) {}
    io::SceneFile file_;
    BuiltWorld built_;
    double time_ = 0.0;
    int frame_ = 0;
};

/// Non-finite values in any position, velocity or birth-time column.
std::size_t count_non_finite(const ParticleView& p);

/// Indices of the particles spawned at or after spawn index `first_id`.
std::vector<std::size_t> spawned_since(const ParticleView& p, std::uint64_t first_id);

/// Where a particle born in the last update of `dt` appeared, in the
/// simulation space: semi-implicit Euler moved it by its new velocity times
/// dt, so this is exact for particles that met no collider or boundary.
inline vec3 spawn_position(const ParticleView& p, std::size_t i, float dt) {
    return p.position(i) - p.velocity(i) * dt;
}

vec3 mean_world_position(const ParticleView& p);
vec3 mean_velocity(const ParticleView& p);

}  // namespace mote::scenes_test
