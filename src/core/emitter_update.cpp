// One physics update of one emitter instance, in the order the thesis's
// pipeline runs it: spawn, forces and integration, age and kill,
// inter-collisions, boundary, removal of the dead, measurements.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

#include "emission.hpp"
#include "emitter_instance.hpp"
#include "emitter_spawn.hpp"
#include "free_update.hpp"
#include "kernels.hpp"
#include "measure.hpp"
#include "mote/tasks.hpp"
#include "solvers/solver.hpp"

namespace mote::detail {
namespace {

using Clock = std::chrono::steady_clock;

class PhaseTimer {
public:
    void lap(double& into) {
        const Clock::time_point now = Clock::now();
        into += std::chrono::duration<double, std::milli>(now - last_).count();
        last_ = now;
    }

private:
    Clock::time_point last_ = Clock::now();
};

vec3 world_acceleration(const Forces& f) {
    vec3 a{0.0f};
    if (f.mode == ForceMode::gravity || f.mode == ForceMode::gravity_and_wind) a.y -= f.gravity;
    if (f.mode == ForceMode::wind || f.mode == ForceMode::gravity_and_wind) a += f.wind;
    return a;
}

CollisionParticles collision_view(EmitterInstance& instance, const UpdateSettings& settings, float dt) {
    const EmitterDesc& d = instance.active;
    ParticlePool& pool = instance.pool;
    CollisionParticles c;
    c.count = pool.size;
    c.x = pool.x.data(), c.y = pool.y.data(), c.z = pool.z.data();
    c.vx = pool.vx.data(), c.vy = pool.vy.data(), c.vz = pool.vz.data();
    c.inv_mass = column_ref(pool.inv_mass, constant_inv_mass(d));
    c.radius = column_ref(pool.radius, constant_radius(d));
    c.restitution = column_ref(pool.restitution, constant_restitution(d));
    c.dead = instance.dead.data();
    c.restitution_threshold = settings.restitution_threshold;
    c.inverse_dt = dt > 0.0f ? 1.0f / dt : 0.0f;
    c.max_depenetration_speed = settings.max_depenetration_speed;
    c.may_die = d.physics.boundary.type != BoundaryType::none && d.physics.boundary.effect == BoundaryEffect::kill;
    c.scheme = settings.collision_scheme;
    c.max_radius = d.physics.collider.type == ColliderType::sphere ? d.physics.collider.radius.highest() : 0.0f;
    c.contact_margin = d.physics.collider.type == ColliderType::point ? d.physics.collider.point_contact_distance : 0.0f;
    return c;
}

std::uint32_t spawn_due(EmitterInstance& instance, double t0, double t1) {
    const EmitterDesc& d = instance.active;
    const double delay = d.playback.start_delay;
    const std::uint64_t due = particles_due(d, t0 - delay, t1 - delay, instance.flow_carry);
    const std::uint64_t room = d.spawning.max_particles - std::min(d.spawning.max_particles, instance.pool.size);
    return static_cast<std::uint32_t>(std::min(due, room));
}

// Fills max distance, max speed and bounds from `e`, measured in the
// simulation space around `origin` (with e.box when the method is exact).
void set_extent_stats(EmitterInstance& instance, const Extent& e, BoundsMethod method) {
    const EmitterDesc& d = instance.active;
    EmitterStats& s = instance.stats;
    const bool local = d.space.space == SimulationSpace::local;
    const vec3 origin = local ? vec3{0.0f} : instance.transform.position;
    s.max_distance = std::sqrt(e.max_distance2);
    s.max_speed = std::sqrt(e.max_speed2);

    const float reach = d.physics.collider.type == ColliderType::sphere ? d.physics.collider.radius.highest() : 0.0f;
    Aabb box;
    if (instance.pool.size == 0) {
        box = {origin, origin};
    } else if (method == BoundsMethod::exact) {
        box = {e.box.min - reach, e.box.max + reach};
    } else {
        const float half = s.max_distance + reach;
        box = {origin - half, origin + half};
        // A containing sphere or box boundary bounds the particles too (thesis 5.4.2).
        const Boundary& b = d.physics.boundary;
        if (d.physics.collider.type != ColliderType::none) {
            if (b.type == BoundaryType::sphere) {
                box = intersect(box, {b.sphere_center - b.sphere_radius, b.sphere_center + b.sphere_radius});
            } else if (b.type == BoundaryType::box) {
                box = intersect(box, {b.box_min, b.box_max});
            }
        }
    }
    s.bounds = local ? transform_box(box, instance.transform) : box;
}

}  // namespace

void update_emitter(EmitterInstance& instance, float dt, const UpdateSettings& settings) {
    if (instance.state != PlaybackState::playing) return;
    sync_desc(instance);
    if (!instance.has_active) return;
    const EmitterDesc& d = instance.active;
    ParticlePool& pool = instance.pool;
    EmitterStats& stats = instance.stats;
    PhaseTimer timer;

    const double local_dt = double(dt) * double(d.playback.time_multiplier);
    const double t0 = instance.clock;
    const double t1 = t0 + local_dt;
    const float step = static_cast<float>(local_dt);

    // Spawn
    const std::uint32_t born = spawn_due(instance, t0, t1);
    spawn_particles(instance, born, static_cast<float>(t0));
    stats.spawned += born;
    stats.total_spawned += born;
    if (instance.dead.size() < pool.capacity()) instance.dead.resize(pool.capacity(), 0);
    if (pool.size > 0) std::memset(instance.dead.data(), 0, pool.size);
    timer.lap(stats.phases.spawn_ms);

    // Forces, integration and age in one pass over the particles. Without
    // inter-collisions the boundary and the measurements join the same pass.
    const bool collides = d.physics.collider.type != ColliderType::none;
    const bool inter = collides && d.physics.collider.inter_collisions;
    const bool local = d.space.space == SimulationSpace::local;
    TaskSystem& tasks = *settings.tasks;
    const std::uint32_t substeps = inter ? settings.collision_substeps : 1;
    const float sub_dt = step / float(substeps);
    FreeUpdate pass;
    pass.acceleration = world_acceleration(d.physics.forces);
    if (local) pass.acceleration = glm::inverse(instance.transform.orientation) * pass.acceleration;
    pass.dt = sub_dt;
    pass.ages = d.instantiation.lifetime.mode != Lifetime::Mode::infinite;
    pass.now = static_cast<float>(t1);
    pass.restitution_threshold = settings.restitution_threshold;
    if (!inter) {
        pass.boundary = collides && d.physics.boundary.type != BoundaryType::none ? &d.physics.boundary : nullptr;
        pass.measure = true;
        pass.exact_box = settings.bounds_method == BoundsMethod::exact;
        pass.origin = local ? vec3{0.0f} : instance.transform.position;
    }
    std::uint32_t expired = 0;
    FreeUpdateResult free;
    stats.inter_collisions = 0;
    stats.boundary_collisions = 0;
    for (std::uint32_t sub = 0; sub < substeps; ++sub) {
        // Columns move when a solver reorders the pool: refresh them every substep.
        pass.lifetime = column_ref(pool.lifetime, constant_lifetime(d));
        pass.radius = column_ref(pool.radius, constant_radius(d));
        free = run_free_update(pool, pass, instance.dead, tasks);
        expired += free.expired;
        pass.ages = false;  // ageing once per update: the first substep flags the expired
        if (!inter) stats.boundary_collisions = free.boundary_hits;
        timer.lap(stats.phases.integrate_ms);
        if (!inter) break;

        // Inter-collisions, each pass followed by the boundary so a pile pushed
        // into a wall is put back before the next pass.
        instance.solver->prepare(pool, instance.dead, collision_view(instance, settings, sub_dt), tasks);
        timer.lap(stats.phases.collide_ms);
        for (std::uint32_t pass_index = 0; pass_index < settings.collision_iterations; ++pass_index) {
            CollisionParticles view = collision_view(instance, settings, sub_dt);  // after prepare's reorder
            const std::uint32_t touching = instance.solver->sweep(view, tasks);
            timer.lap(stats.phases.collide_ms);
            const std::uint32_t hits = apply_boundary(pool, d.physics.boundary, column_ref(pool.radius, constant_radius(d)),
                                                      settings.restitution_threshold, instance.dead);
            timer.lap(stats.phases.boundary_ms);
            if (pass_index == 0) {  // the busiest substep's first pass: a resting contact counts once
                stats.inter_collisions = std::max(stats.inter_collisions, touching);
                stats.boundary_collisions = std::max(stats.boundary_collisions, hits);
            }
        }
    }
    instance.clock = t1;

    // Remove the dead
    const bool kill_boundary = collides && d.physics.boundary.effect == BoundaryEffect::kill &&
                               d.physics.boundary.type != BoundaryType::none;
    if (expired > 0 || (kill_boundary && stats.boundary_collisions > 0)) {
        stats.killed += pool.remove_flagged({instance.dead.data(), pool.size});
    }
    timer.lap(stats.phases.compact_ms);

    if (inter) {
        const vec3 origin = local ? vec3{0.0f} : instance.transform.position;
        set_extent_stats(instance, measure(pool, origin, settings.bounds_method == BoundsMethod::exact),
                         settings.bounds_method);
    } else {
        set_extent_stats(instance, free.extent, settings.bounds_method);
    }
    ++stats.updates;
    timer.lap(stats.phases.stats_ms);
    refresh_passive_stats(instance);
}

void refresh_passive_stats(EmitterInstance& instance) {
    EmitterStats& s = instance.stats;
    s.state = instance.state;
    s.alive = instance.pool.size;
    s.total_time = instance.clock;
    s.parent_position = instance.transform.position;
    s.parent_velocity = instance.velocity;
    s.emitting = false;
    if (instance.has_active && instance.state == PlaybackState::playing) {
        const EmitterDesc& d = instance.active;
        s.emitting = emission_active_at(d, instance.clock - d.playback.start_delay);
    }
}

void play(EmitterInstance& instance) {
    if (instance.state == PlaybackState::stopped) {
        instance.clock = 0.0;
        instance.flow_carry = 0.0;
        instance.next_spawn = 0;
        instance.stats.total_spawned = 0;
    }
    instance.state = PlaybackState::playing;
    refresh_passive_stats(instance);
}

void pause(EmitterInstance& instance) {
    if (instance.state == PlaybackState::playing) instance.state = PlaybackState::paused;
    refresh_passive_stats(instance);
}

void stop(EmitterInstance& instance) {
    instance.state = PlaybackState::stopped;
    instance.pool.size = 0;
    instance.clock = 0.0;
    instance.flow_carry = 0.0;
    instance.next_spawn = 0;
    instance.stats = EmitterStats{};
    refresh_passive_stats(instance);
}

}  // namespace mote::detail
