// Scenes as plain data (mote/scene.hpp): validation, building a world, and
// the scripted parent motions. Motion is evaluated in double from the scene
// clock rather than integrated step by step, so a resumed run (snapshot) or a
// jump in time lands on exactly the same positions.

#include "mote/scene.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>

#include "mote/checker.hpp"
#include "mote/format_value.hpp"

namespace mote {
namespace {

template <typename T>
std::string format(const T& v) {
    return format_value(v);
}

bool is_finite(vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The circle's start direction: perpendicular to the axis, chosen so that
// the common vertical axis starts on +x.
void circle_basis(vec3 axis, glm::dvec3& u, glm::dvec3& v) {
    const glm::dvec3 a = glm::normalize(glm::dvec3(axis));
    const glm::dvec3 reference = std::abs(a.z) < 0.9 ? glm::dvec3{0.0, 0.0, 1.0} : glm::dvec3{1.0, 0.0, 0.0};
    u = glm::normalize(glm::cross(a, reference));
    v = glm::cross(a, u);
}

}  // namespace

bool SceneEmitter::operator==(const SceneEmitter& other) const {
    const bool same_emitter =
        emitter == other.emitter || (emitter != nullptr && other.emitter != nullptr && *emitter == *other.emitter);
    return same_emitter && name == other.name && transform == other.transform && velocity == other.velocity &&
           motion == other.motion && emitter_path == other.emitter_path && sub_emitters == other.sub_emitters;
}

WorldDesc to_world_desc(const SceneWorld& world, TaskSystem* tasks) {
    WorldDesc desc;
    static_cast<WorldSettings&>(desc) = world;
    desc.tasks = tasks;
    if (world.threads) desc.threads = *world.threads;
    return desc;
}

SceneWorld to_scene_world(const WorldDesc& desc) {
    SceneWorld world;
    static_cast<WorldSettings&>(world) = desc;
    world.threads = desc.threads;
    return world;
}

std::vector<Problem> validate(const SceneWorld& world, const std::string& prefix) {
    return validate(to_world_desc(world), prefix);
}

std::vector<Problem> validate(const ParentMotion& m, const std::string& prefix) {
    Checker r(prefix);
    r.finite("center", m.center);
    r.finite("radius", m.radius);
    r.finite("angular_speed", m.angular_speed);
    r.finite("axis", m.axis);
    r.finite("phase", m.phase);
    r.finite("from", m.from);
    r.finite("to", m.to);
    r.finite("period", m.period);
    if (m.type == ParentMotion::Type::circle) {
        r.positive("radius", m.radius);
        r.non_zero("axis", m.axis);
    }
    if (m.type == ParentMotion::Type::line) r.positive("period", m.period);
    return r.take();
}

std::vector<Problem> validate_placement(const SceneEmitter& e, const std::string& prefix) {
    Checker r(prefix);
    if (e.emitter == nullptr) r.fail("emitter", "must be set", "null");
    r.transform("transform", e.transform);
    r.finite("velocity", e.velocity);
    r.append(validate(e.motion, r.path("motion")));
    return r.take();
}

std::vector<Problem> validate_totals(const SceneDesc& scene) {
    Checker c;
    // Each instance has a pool of its own, so a desc shared by n instances counts n times.
    std::uint64_t total = 0;
    for (const SceneEmitter& e : scene.emitters) {
        if (e.emitter != nullptr) total += e.emitter->spawning.max_particles;
    }
    if (total > kMaxWorldParticles) {
        c.fail("emitters",
               "spawning.max_particles summed over every emitter must be <= " + std::to_string(kMaxWorldParticles),
               std::to_string(total) + " (" + std::to_string(scene.emitters.size()) + " emitters)");
    }
    c.append(validate_sub_emitters(scene));  // scene_sub_emitters.cpp
    return c.take();
}

std::vector<Problem> validate(const SceneDesc& scene) {
    std::vector<Problem> problems = validate(scene.world, "world");
    for (std::size_t k = 0; k < scene.emitters.size(); ++k) {
        const SceneEmitter& e = scene.emitters[k];
        const std::string prefix = "emitters[" + std::to_string(k) + "]";
        for (Problem& p : validate_placement(e, prefix)) problems.push_back(std::move(p));
        if (e.emitter != nullptr) {
            for (Problem& p : validate(*e.emitter, prefix + ".emitter")) problems.push_back(std::move(p));
        }
    }
    for (Problem& p : validate_totals(scene)) problems.push_back(std::move(p));
    for (std::size_t k = 0; k < scene.colliders.size(); ++k) {
        for (Problem& p : validate(scene.colliders[k], "colliders[" + std::to_string(k) + "]")) {
            problems.push_back(std::move(p));
        }
    }
    for (std::size_t k = 0; k < scene.volumes.size(); ++k) {
        for (Problem& p : validate(scene.volumes[k], "volumes[" + std::to_string(k) + "]")) {
            problems.push_back(std::move(p));
        }
    }
    for (std::size_t k = 0; k < scene.force_fields.size(); ++k) {
        for (Problem& p : validate(scene.force_fields[k], "force_fields[" + std::to_string(k) + "]")) {
            problems.push_back(std::move(p));
        }
    }
    return problems;
}

std::vector<Problem> validate(const SceneCollider& c, const std::string& prefix) {
    Checker r(prefix);
    r.append(validate(c.collider, prefix));
    r.transform("transform", c.transform);
    r.append(validate(c.motion, r.path("motion")));
    if (c.motion.type != ParentMotion::Type::none && !c.collider.kinematic) {
        r.fail("motion.type", "needs kinematic: true (a static collider would jump, not push or carry particles)",
               c.motion.type == ParentMotion::Type::circle ? "circle" : "line");
    }
    return r.take();
}

MotionSample evaluate_motion(const ParentMotion& m, vec3 rest_position, vec3 rest_velocity, double time) {
    switch (m.type) {
        case ParentMotion::Type::none: return {rest_position, rest_velocity};
        case ParentMotion::Type::circle: {
            glm::dvec3 u, v;
            circle_basis(m.axis, u, v);
            const double r = m.radius;
            const double omega = m.angular_speed;
            const double angle = static_cast<double>(m.phase) + omega * time;
            const double c = std::cos(angle), s = std::sin(angle);
            const glm::dvec3 position = glm::dvec3(m.center) + r * (c * u + s * v);
            const glm::dvec3 velocity = r * omega * (-s * u + c * v);
            return {vec3(position), vec3(velocity)};
        }
        case ParentMotion::Type::line: {
            const glm::dvec3 from(m.from), span = glm::dvec3(m.to) - from;
            const double period = m.period;
            const double cycles = time / period;
            if (m.ping_pong) {
                const double phase = cycles - 2.0 * std::floor(cycles / 2.0);  // in [0, 2)
                const bool going = phase < 1.0;
                const double f = going ? phase : 2.0 - phase;
                return {vec3(from + f * span), vec3((going ? 1.0 : -1.0) / period * span)};
            }
            const double f = cycles - std::floor(cycles);
            return {vec3(from + f * span), vec3(span / period)};
        }
    }
    return {rest_position, rest_velocity};
}

BuiltWorld build_world(const SceneDesc& scene, TaskSystem* tasks) {
    std::vector<Problem> problems = validate(scene);
    if (!problems.empty()) return {World{}, {}, {}, std::move(problems), {}};
    BuiltWorld built{World{to_world_desc(scene.world, tasks)}, {}, {}, {}, {}};
    for (const SceneEmitter& e : scene.emitters) {
        const EmitterId id = built.world.create_emitter(e.emitter, e.transform);
        built.world.set_velocity(id, e.velocity);
        built.ids.push_back(id);
    }
    built.colliders = create_colliders(built.world, scene);
    built.volumes = create_volumes(built.world, scene);
    // World force fields: World::force_fields() lists them in scene order.
    for (const SceneForceField& f : scene.force_fields) built.world.create_force_field(f.field, f.transform);
    for (Problem& p : link_sub_emitters(built.world, scene, built.ids)) built.problems.push_back(std::move(p));
    apply_motion(built.world, scene, built.ids, 0.0);
    return built;
}

std::vector<ColliderId> create_colliders(World& world, const SceneDesc& scene, double time) {
    std::vector<ColliderId> ids;
    for (const SceneCollider& c : scene.colliders)
        ids.push_back(world.create_collider(c.collider, collider_pose(c, time)));
    return ids;
}

Transform collider_pose(const SceneCollider& c, double time) {
    if (c.motion.type == ParentMotion::Type::none) return c.transform;
    const MotionSample sample = evaluate_motion(c.motion, c.transform.position, vec3{0.0f}, time);
    if (!is_finite(sample.position)) return c.transform;  // an unvalidated motion
    return {sample.position, c.transform.orientation};
}

std::vector<VolumeId> create_volumes(World& world, const SceneDesc& scene) {
    std::vector<VolumeId> ids;
    for (const SceneVolume& v : scene.volumes) ids.push_back(world.create_volume(v.volume, v.transform));
    return ids;
}

void apply_motion(World& world, const SceneDesc& scene, std::span<const EmitterId> ids, double time) {
    const std::size_t n = std::min(ids.size(), scene.emitters.size());
    for (std::size_t k = 0; k < n; ++k) {
        const SceneEmitter& e = scene.emitters[k];
        if (e.motion.type == ParentMotion::Type::none) continue;
        const MotionSample sample = evaluate_motion(e.motion, e.transform.position, e.velocity, time);
        if (!is_finite(sample.position) || !is_finite(sample.velocity)) continue;  // an unvalidated motion
        world.set_transform(ids[k], {sample.position, e.transform.orientation});
        world.set_velocity(ids[k], sample.velocity);
    }
}

void apply_collider_motion(World& world, const SceneDesc& scene, std::span<const ColliderId> ids, double step_end) {
    // The velocity a kinematic collider gives comes from its displacement
    // over the step, so only the pose at the step's end is needed.
    const std::size_t n = std::min(ids.size(), scene.colliders.size());
    for (std::size_t k = 0; k < n; ++k) {
        const SceneCollider& c = scene.colliders[k];
        if (c.motion.type == ParentMotion::Type::none || !world.is_valid(ids[k])) continue;
        world.set_collider_transform(ids[k], collider_pose(c, step_end));
    }
}

}  // namespace mote
