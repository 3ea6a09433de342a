// Edits to a running instance's desc take effect at its next update, as the
// thesis's editor applied values in real time:
//  - spawning, forces, boundary and collider constants apply at once;
//  - a value that turns from fixed to random gets a column, filled with the
//    old fixed value for the live particles, and new spawns sample it;
//  - a value that turns from random to fixed drops its column: every live
//    particle takes the fixed value;
//  - lowering max particles below the live count kills the oldest.
// An invalid desc is not simulated; the instance keeps the last valid one and
// reports the problems.

#include <algorithm>
#include <limits>
#include <numeric>

#include "emitter_instance.hpp"
#include "initial_columns.hpp"
#include "random.hpp"

namespace mote::detail {
namespace {

bool stores_lifetime(const EmitterDesc& d) { return d.instantiation.lifetime.mode == Lifetime::Mode::random; }
bool has_collider(const EmitterDesc& d) { return d.physics.collider.type != ColliderType::none; }
bool stores_inv_mass(const EmitterDesc& d) { return has_collider(d) && d.physics.collider.mass.is_random(); }
bool stores_radius(const EmitterDesc& d) {
    return d.physics.collider.type == ColliderType::sphere && d.physics.collider.radius.is_random();
}
bool stores_restitution(const EmitterDesc& d) { return has_collider(d) && d.physics.collider.restitution.is_random(); }

// Kills the `count` oldest particles: the smallest birth times, ties broken by
// spawn index (the pool's order is not assumed to be spawn order).
void kill_oldest(EmitterInstance& instance, std::uint32_t count) {
    ParticlePool& pool = instance.pool;
    std::vector<std::uint32_t> order(pool.size);
    std::iota(order.begin(), order.end(), 0u);
    auto older = [&](std::uint32_t a, std::uint32_t b) {
        if (pool.birth_time[a] != pool.birth_time[b]) return pool.birth_time[a] < pool.birth_time[b];
        return pool.id[a] < pool.id[b];
    };
    std::nth_element(order.begin(), order.begin() + count, order.end(), older);
    std::vector<std::uint8_t> flags(pool.size, 0);
    for (std::uint32_t i = 0; i < count; ++i) flags[order[i]] = 1;
    instance.stats.killed += pool.remove_flagged(flags);
}

void apply(EmitterInstance& instance, const EmitterDesc& next) {
    ParticlePool& pool = instance.pool;
    const EmitterDesc& old = instance.has_active ? instance.active : next;
    pool.set_stored(pool.lifetime, stores_lifetime(next), constant_lifetime(old));
    pool.set_stored(pool.inv_mass, stores_inv_mass(next), constant_inv_mass(old));
    pool.set_stored(pool.radius, stores_radius(next), constant_radius(old));
    pool.set_stored(pool.restitution, stores_restitution(next), constant_restitution(old));
    // Live particles keep their look when rotation, size or colour turns on:
    // no angle, a size of 1, white.
    pool.set_stored(pool.rotation, stores_rotation(next), 0.0f);
    pool.set_stored(pool.angular_velocity, stores_angular_velocity(next), constant_angular_velocity(old));
    pool.set_stored(pool.scale, stores_size(next), 1.0f);
    pool.set_stored(pool.color, stores_color(next), ~0u);
    if (pool.size > next.spawning.max_particles) kill_oldest(instance, pool.size - next.spawning.max_particles);
    if (!instance.has_active || old.seed != next.seed) {
        instance.stream_key = next.seed ^ mix_ordinal(instance.ordinal);
    }
    // A mesh shape's tables once per accepted desc, never per step.
    const MeshShape& mesh = next.instantiation.shape.mesh;
    const MeshTable& table = instance.spawn_mesh;
    if (next.instantiation.shape.type != ShapeType::mesh) {
        instance.spawn_mesh = {};
    } else if (table.mesh != mesh.geometry || table.scale != mesh.scale) {
        instance.spawn_mesh = build_mesh_table(next.instantiation.shape);
    }
    instance.active = next;
    instance.has_active = true;
}

}  // namespace

float constant_lifetime(const EmitterDesc& d) {
    const Lifetime& l = d.instantiation.lifetime;
    return l.mode == Lifetime::Mode::infinite ? std::numeric_limits<float>::infinity() : l.value;
}
float constant_inv_mass(const EmitterDesc& d) { return 1.0f / d.physics.collider.mass.value; }
float constant_radius(const EmitterDesc& d) {
    return d.physics.collider.type == ColliderType::sphere ? d.physics.collider.radius.value : 0.0f;
}
float constant_restitution(const EmitterDesc& d) { return d.physics.collider.restitution.value; }

void sync_desc(EmitterInstance& instance) {
    const EmitterDesc& wanted = *instance.desc;
    if (instance.has_active && wanted == instance.active) {
        instance.problems.clear();
        return;
    }
    if (!instance.problems.empty() && wanted == instance.rejected) return;
    std::vector<Problem> problems = validate(wanted);
    if (problems.empty()) {
        apply(instance, wanted);
        instance.problems.clear();
        instance.rejected = {};
    } else {
        instance.problems = std::move(problems);
        instance.rejected = wanted;
    }
}

}  // namespace mote::detail
