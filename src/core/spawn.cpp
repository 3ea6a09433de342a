// Writes new particles at the end of the pool. Every value is drawn from the
// counter-based stream at the particle's spawn index, so a particle is the
// same whichever update, substep or thread spawned it.

#include <algorithm>
#include <cmath>

#include "emitter_spawn.hpp"
#include "initial_columns.hpp"
#include "random.hpp"
#include "spawn_shape.hpp"

namespace mote::detail {
namespace {

// Leans unit direction `d` towards unit `target` by `amount` (0 .. 1): the
// normalised blend, and the target itself where the two cancel out.
vec3 blend(vec3 d, vec3 target, float amount) {
    const vec3 mixed = d + (target - d) * amount;
    const float length = glm::length(mixed);
    return length > 1e-6f ? mixed / length : target;
}

// Unity's spherize, then randomize: the direction leans towards the one from
// the shape's centre, then towards a uniform random one. Both 0 (files before
// version 7) leave it untouched, bit for bit.
vec3 steer(const InitialVelocity& v, const SpawnShape& shape, const ShapeSample& at, vec3 d, std::uint64_t key,
           std::uint64_t index) {
    if (v.spherize > 0.0f) {
        const vec3 out = at.position - shape.position;
        const float length = glm::length(out);
        if (length > 0.0f) d = blend(d, out / length, v.spherize);
    }
    if (v.randomize > 0.0f) {
        const vec3 random = unit_sphere(random_extra(key, index, ExtraStream::direction_a),
                                        random_extra(key, index, ExtraStream::direction_b));
        d = blend(d, random, v.randomize);
    }
    return d;
}

vec3 sample_velocity(const InitialVelocity& v, const SpawnShape& shape, const ShapeSample& at, std::uint64_t key,
                     std::uint64_t index) {
    vec3 velocity{0.0f};
    switch (v.mode) {
        case InitialVelocity::Mode::none: return vec3{0.0f};
        case InitialVelocity::Mode::fixed: velocity = v.fixed; break;
        case InitialVelocity::Mode::per_axis:
            velocity = {v.per_axis.x.at(random_unit(key, index, RandomStream::velocity_x)),
                        v.per_axis.y.at(random_unit(key, index, RandomStream::velocity_y)),
                        v.per_axis.z.at(random_unit(key, index, RandomStream::velocity_z))};
            break;
        case InitialVelocity::Mode::along_shape: {
            const float speed = v.speed.at(random_extra(key, index, ExtraStream::speed));
            return speed * steer(v, shape, at, at.direction, key, index);
        }
    }
    // Fixed and per-axis velocities keep their speed and turn as the shape's direction would.
    if (v.randomize > 0.0f || v.spherize > 0.0f) {
        const float speed = glm::length(velocity);
        if (speed > 0.0f) velocity = speed * steer(v, shape, at, velocity / speed, key, index);
    }
    return velocity;
}

// Spawns `count` particles; place(k, offset, birth) gives the k-th its
// offset from the emitter (world space) and birth time.
template <typename Place>
void spawn_placed(EmitterInstance& instance, std::uint32_t count, Place&& place) {
    if (count == 0) return;
    const EmitterDesc& d = instance.active;
    ParticlePool& pool = instance.pool;
    pool.reserve(pool.size + count, d.spawning.max_particles);
    if (instance.dead.size() < pool.capacity()) instance.dead.resize(pool.capacity(), 0);

    const bool global = d.space.space == SimulationSpace::global;
    const Transform& t = instance.transform;
    const quat to_local = glm::inverse(t.orientation);
    // The parent's velocity in the simulation space.
    vec3 inherited{0.0f};
    if (d.space.inherit_velocity) {
        inherited = d.space.inherit_factor * (global ? instance.velocity : to_local * instance.velocity);
    }
    const Lifetime& lifetime = d.instantiation.lifetime;
    const Collider& collider = d.physics.collider;
    const SpawnShape& shape = d.instantiation.shape;
    const std::uint64_t key = instance.stream_key;

    for (std::uint32_t k = 0; k < count; ++k) {
        const std::uint32_t i = pool.size + k;
        const std::uint64_t index = instance.next_spawn + k;
        ShapeDraws draws;
        draws.a = random_unit(key, index, RandomStream::shape_a);
        draws.b = random_unit(key, index, RandomStream::shape_b);
        draws.c = random_unit(key, index, RandomStream::shape_c);
        draws.d = random_extra(key, index, ExtraStream::shape_d);
        draws.key = key, draws.index = index;
        const ShapeSample at = sample_shape(shape, instance.spawn_mesh, draws);
        vec3 p = at.position;
        vec3 v = sample_velocity(d.instantiation.velocity, shape, at, key, index);
        vec3 offset{0.0f};
        float birth_time = 0.0f;
        place(k, offset, birth_time);
        if (global) {
            p = t.position + offset + t.orientation * p;
            v = t.orientation * v;
        } else if (offset != vec3{0.0f}) {
            p += to_local * offset;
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
    spawn_initial_values(instance, pool.size, count);
    pool.size += count;
    instance.next_spawn += count;
}

}  // namespace

void spawn_particles(EmitterInstance& instance, std::uint32_t count, float birth_time) {
    spawn_placed(instance, count, [birth_time](std::uint32_t, vec3&, float& birth) { birth = birth_time; });
}

void spawn_along(EmitterInstance& instance, std::uint32_t count, const SpawnPath& path) {
    // Offsets from the transform's position now: the path's fraction s lies
    // (1 - s) of the way back towards `from`.
    const vec3 back = path.from - instance.transform.position;
    spawn_placed(instance, count, [&](std::uint32_t k, vec3& offset, float& birth) {
        const double s = std::min(1.0, path.first + double(k) * path.spacing);
        offset = back * static_cast<float>(1.0 - s);
        birth = static_cast<float>(path.t0 + (path.t1 - path.t0) * s);
    });
}

}  // namespace mote::detail
