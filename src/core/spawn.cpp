// Writes new particles at the end of the pool. Every value is drawn from the
// counter-based stream at the particle's spawn index, so a particle is the
// same whichever update, substep or thread spawned it.

#include <cmath>

#include "emitter_spawn.hpp"
#include "random.hpp"
#include "spawn_shape.hpp"

namespace mote::detail {
namespace {

vec3 sample_velocity(const InitialVelocity& v, std::uint64_t key, std::uint64_t index) {
    switch (v.mode) {
        case InitialVelocity::Mode::none:
        case InitialVelocity::Mode::along_shape: return vec3{0.0f};  // version 7: not yet
        case InitialVelocity::Mode::fixed: return v.fixed;
        case InitialVelocity::Mode::per_axis:
            return {v.per_axis.x.at(random_unit(key, index, RandomStream::velocity_x)),
                    v.per_axis.y.at(random_unit(key, index, RandomStream::velocity_y)),
                    v.per_axis.z.at(random_unit(key, index, RandomStream::velocity_z))};
    }
    return vec3{0.0f};
}

}  // namespace

void spawn_particles(EmitterInstance& instance, std::uint32_t count, float birth_time) {
    if (count == 0) return;
    const EmitterDesc& d = instance.active;
    ParticlePool& pool = instance.pool;
    pool.reserve(pool.size + count, d.spawning.max_particles);
    if (instance.dead.size() < pool.capacity()) instance.dead.resize(pool.capacity(), 0);

    const bool global = d.space.space == SimulationSpace::global;
    const Transform& t = instance.transform;
    // The parent's velocity in the simulation space.
    vec3 inherited{0.0f};
    if (d.space.inherit_velocity) {
        inherited =
            d.space.inherit_factor * (global ? instance.velocity : glm::inverse(t.orientation) * instance.velocity);
    }
    const Lifetime& lifetime = d.instantiation.lifetime;
    const Collider& collider = d.physics.collider;
    const std::uint64_t key = instance.stream_key;

    for (std::uint32_t k = 0; k < count; ++k) {
        const std::uint32_t i = pool.size + k;
        const std::uint64_t index = instance.next_spawn + k;
        vec3 p = sample_spawn_shape(d.instantiation.shape, random_unit(key, index, RandomStream::shape_a),
                                    random_unit(key, index, RandomStream::shape_b),
                                    random_unit(key, index, RandomStream::shape_c));
        vec3 v = sample_velocity(d.instantiation.velocity, key, index);
        if (global) {
            p = t.position + t.orientation * p;
            v = t.orientation * v;
        }
        v += inherited;
        pool.x[i] = p.x, pool.y[i] = p.y, pool.z[i] = p.z;
        pool.vx[i] = v.x, pool.vy[i] = v.y, pool.vz[i] = v.z;
        pool.birth_time[i] = birth_time;
        pool.id[i] = static_cast<std::uint32_t>(index);
        if (pool.lifetime.stored) {
            const float u = random_unit(key, index, RandomStream::lifetime);
            pool.lifetime.data[i] = lifetime.min + (lifetime.max - lifetime.min) * u;
        }
        if (pool.inv_mass.stored)
            pool.inv_mass.data[i] = 1.0f / collider.mass.at(random_unit(key, index, RandomStream::mass));
        if (pool.radius.stored) pool.radius.data[i] = collider.radius.at(random_unit(key, index, RandomStream::radius));
        if (pool.sub_spawned.stored) pool.sub_spawned.data[i] = 0.0f;  // no children yet
        if (pool.restitution.stored) {
            pool.restitution.data[i] = collider.restitution.at(random_unit(key, index, RandomStream::restitution));
        }
    }
    pool.size += count;
    instance.next_spawn += count;
}

}  // namespace mote::detail
