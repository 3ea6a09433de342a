#include "scene_run.hpp"

#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include "mote/io/resource_cache.hpp"

namespace mote::scenes_test {

std::unique_ptr<SceneRun> SceneRun::load(const std::string& file) {
    io::ResourceCache cache;
    io::Loaded<io::SceneFile> loaded = io::load_scene_file(kScenes / file, cache, {.strict = true});
    EXPECT_TRUE(loaded.diagnostics.empty()) << loaded.report();
    if (!loaded.ok()) return nullptr;
    const std::vector<Problem> problems = validate(loaded.value->scene);
    for (const Problem& p : problems) ADD_FAILURE() << file << ": " << p.message();
    BuiltWorld built = build_world(loaded.value->scene);
    if (!problems.empty() || !built.problems.empty()) return nullptr;
    std::unique_ptr<SceneRun> run(new SceneRun(std::move(*loaded.value), std::move(built)));
    run->world().play();
    return run;
}

const SceneEmitter& SceneRun::emitter(std::string_view name) const {
    for (const SceneEmitter& e : file_.scene.emitters) {
        if (e.name == name) return e;
    }
    ADD_FAILURE() << "no emitter named " << name;
    return file_.scene.emitters.front();
}

const render::RenderDesc& SceneRun::look(std::string_view name) const {
    for (std::size_t k = 0; k < file_.scene.emitters.size(); ++k) {
        if (file_.scene.emitters[k].name == name && k < file_.looks.size() && file_.looks[k] != nullptr)
            return *file_.looks[k];
    }
    ADD_FAILURE() << "no emitter named " << name << " with a look";
    std::abort();
}

EmitterId SceneRun::id(std::string_view name) const {
    for (std::size_t k = 0; k < file_.scene.emitters.size(); ++k) {
        if (file_.scene.emitters[k].name == name) return built_.ids[k];
    }
    ADD_FAILURE() << "no emitter named " << name;
    return built_.ids.front();
}

void SceneRun::step() {
    apply_motion(built_.world, file_.scene, built_.ids, time_);
    apply_collider_motion(built_.world, file_.scene, built_.colliders, time_ + dt());
    const StepResult result = built_.world.step(dt());
    EXPECT_EQ(result.updates, 1u) << "frame " << frame_;  // the tests reason about one update a frame
    time_ += dt();
    ++frame_;
}

std::size_t count_non_finite(const ParticleView& p) {
    std::size_t bad = 0;
    for (std::span<const float> column : {p.x, p.y, p.z, p.vx, p.vy, p.vz, p.birth_time}) {
        for (float v : column) bad += std::isfinite(v) ? 0 : 1;
    }
    return bad;
}

std::vector<std::size_t> spawned_since(const ParticleView& p, std::uint64_t first_id) {
    std::vector<std::size_t> indices;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.id[i] >= first_id) indices.push_back(i);
    }
    return indices;
}

vec3 mean_world_position(const ParticleView& p) {
    glm::dvec3 sum{0.0};
    for (std::size_t i = 0; i < p.size(); ++i) sum += glm::dvec3(p.world_position(i));
    return p.size() == 0 ? vec3{0.0f} : vec3(sum / static_cast<double>(p.size()));
}

vec3 mean_velocity(const ParticleView& p) {
    glm::dvec3 sum{0.0};
    for (std::size_t i = 0; i < p.size(); ++i) sum += glm::dvec3(p.velocity(i));
    return p.size() == 0 ? vec3{0.0f} : vec3(sum / static_cast<double>(p.size()));
}

}  // namespace mote::scenes_test
