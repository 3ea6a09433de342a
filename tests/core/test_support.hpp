#pragma once
// Small builders and measurements shared by the core tests.

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mote/mote.hpp"

namespace mote::test {

/// A desc that spawns nothing by itself: no gravity, infinite lifetime, point shape.
inline EmitterDesc quiet_desc() {
    EmitterDesc d;
    d.spawning.mode = SpawnMode::single;
    d.spawning.count = 0;
    d.instantiation.lifetime.mode = Lifetime::Mode::infinite;
    d.instantiation.velocity.mode = InitialVelocity::Mode::none;
    d.physics.forces.mode = ForceMode::none;
    d.playback.loop = false;
    d.playback.duration = 1000.0f;
    return d;
}

/// Spheres of random radius and mass from a ball, colliding with each other
/// in a 2 m box: `rate` per second up to `most`, in collision group `group`.
inline EmitterDesc boxed_spheres(std::uint64_t seed, float rate, std::uint32_t most, std::uint32_t group = 0) {
    EmitterDesc d;
    d.seed = seed;
    d.spawning.rate = rate;
    d.spawning.max_particles = most;
    d.instantiation.lifetime = {Lifetime::Mode::random, 1.0f, 0.5f, 2.0f};
    d.instantiation.shape.type = ShapeType::sphere;
    d.instantiation.shape.radius = 0.5f;
    d.instantiation.velocity.mode = InitialVelocity::Mode::per_axis;
    d.physics.collider.type = ColliderType::sphere;
    d.physics.collider.inter_collisions = true;
    d.physics.collider.radius = FloatValue::random(0.02f, 0.04f);
    d.physics.collider.mass = FloatValue::random(0.5f, 2.0f);
    d.physics.collider.collision_group = group;
    d.physics.boundary.type = BoundaryType::box;
    d.physics.boundary.box_min = vec3{-1.0f};
    d.physics.boundary.box_max = vec3{1.0f};
    return d;
}

inline WorldDesc engine_par_world() {
    WorldDesc w;
    w.update_mode = UpdateMode::engine_par;
    return w;
}

struct Energy {
    double kinetic = 0.0;
    double potential = 0.0;  // m g y
    double total() const { return kinetic + potential; }
};

/// Kinetic and gravitational potential energy of an emitter's particles,
/// taking masses from `masses` (one per particle) or `mass` when empty.
inline Energy energy(const ParticleView& p, float mass, float g) {
    Energy e;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double v2 = double(p.vx[i]) * p.vx[i] + double(p.vy[i]) * p.vy[i] + double(p.vz[i]) * p.vz[i];
        e.kinetic += 0.5 * mass * v2;
        e.potential += double(mass) * g * p.y[i];
    }
    return e;
}

inline bool all_finite(const ParticleView& p) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i]) || !std::isfinite(p.z[i]) || !std::isfinite(p.vx[i]) ||
            !std::isfinite(p.vy[i]) || !std::isfinite(p.vz[i])) {
            return false;
        }
    }
    return true;
}

/// Pairs of particles of radius r closer than 2 r (all pairs: small sets only).
inline std::size_t touching_pairs(const ParticleView& p, float r) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        for (std::size_t j = i + 1; j < p.size(); ++j) n += glm::distance(p.position(i), p.position(j)) < 2.0f * r;
    }
    return n;
}

inline void run(World& world, int steps, float dt) {
    for (int i = 0; i < steps; ++i) world.step(dt);
}

}  // namespace mote::test

namespace mote::test {

struct Body {
    vec3 position{0.0f};
    vec3 velocity{0.0f};
    float inv_mass = 1.0f;     // used when the desc's mass is random
    float radius = 0.5f;       // used when the desc's radius is random
    float restitution = 1.0f;  // used when the desc's restitution is random
};

/// The particles of `bodies`, as an instance of `e` would hold them.
inline void fill_particles(EmitterState& e, const std::vector<Body>& bodies) {
    ParticleState p;
    const Collider& c = e.active.physics.collider;
    p.lifetime = {e.active.instantiation.lifetime.mode == Lifetime::Mode::random, {}};
    p.inv_mass = {c.type != ColliderType::none && c.mass.is_random(), {}};
    p.radius = {c.type == ColliderType::sphere && c.radius.is_random(), {}};
    p.restitution = {c.type != ColliderType::none && c.restitution.is_random(), {}};
    std::uint32_t next = 0;
    for (const Body& b : bodies) {
        p.x.push_back(b.position.x), p.y.push_back(b.position.y), p.z.push_back(b.position.z);
        p.vx.push_back(b.velocity.x), p.vy.push_back(b.velocity.y), p.vz.push_back(b.velocity.z);
        p.birth_time.push_back(static_cast<float>(e.clock));
        p.id.push_back(next++);
        if (p.lifetime.stored) p.lifetime.values.push_back(1e9f);
        if (p.inv_mass.stored) p.inv_mass.values.push_back(b.inv_mass);
        if (p.radius.stored) p.radius.values.push_back(b.radius);
        if (p.restitution.stored) p.restitution.values.push_back(b.restitution);
    }
    e.particles = std::move(p);
    e.next_spawn = next;
}

/// Replaces every instance's particles (in creation order, one list each),
/// through the public state API. Returns the new ids.
inline std::vector<EmitterId> inject_all(World& world, const std::vector<std::vector<Body>>& bodies) {
    WorldState state = world.capture_state();
    for (std::size_t k = 0; k < bodies.size(); ++k) fill_particles(state.emitters[k], bodies[k]);
    std::vector<EmitterId> restored;
    world.restore_state(state, &restored);
    return restored;
}

/// Replaces an instance's particles with `bodies`, through the public state
/// API, so a test can set up exact initial conditions. Returns the new id.
inline EmitterId inject(World& world, EmitterId id, const std::vector<Body>& bodies) {
    WorldState state = world.capture_state();
    std::vector<EmitterId> ids = world.emitters();
    std::size_t k = 0;
    while (!(ids[k] == id)) ++k;
    fill_particles(state.emitters[k], bodies);
    std::vector<EmitterId> restored;
    world.restore_state(state, &restored);
    return restored[k];
}

/// Spheres of radius `r` falling under `g`, colliding with each other or
/// not: the start of the contact tests' descs (no particle spawns by itself).
inline EmitterDesc falling_balls(bool inter, float r, float g) {
    EmitterDesc d = quiet_desc();
    d.spawning.max_particles = 1000;
    d.physics.forces.mode = ForceMode::gravity;
    d.physics.forces.gravity = g;
    d.physics.collider.type = ColliderType::sphere;
    d.physics.collider.radius = FloatValue::fixed(r);
    d.physics.collider.inter_collisions = inter;
    return d;
}

/// A world with one playing instance of `desc` that holds exactly `bodies`.
struct InjectedScene {
    InjectedScene(const EmitterDesc& desc, const std::vector<Body>& bodies, const WorldDesc& w = {}) : world(w) {
        id = world.create_emitter(std::make_shared<EmitterDesc>(desc));
        world.play(id);
        id = inject(world, id, bodies);
    }
    vec3 position(std::size_t i = 0) const { return world.particles(id).position(i); }
    vec3 velocity(std::size_t i = 0) const { return world.particles(id).velocity(i); }
    World world;
    EmitterId id;
};

/// Names the two update paths of a test parameterised on inter-collisions.
inline std::string path_name(const ::testing::TestParamInfo<bool>& param) {
    return param.param ? "InterCollisions" : "Free";
}

}  // namespace mote::test
