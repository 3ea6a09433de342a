// One physics update of one emitter instance, in the order the thesis's
// pipeline runs it, as a short sequence of phases:
//   begin   the desc's edits applied; nothing to do unless playing
//   frame   the update's times, forces and switches, worked out once
//   spawn   the particles due in the update                        (spawn.cpp)
//   motion  without inter-collisions: the fused pass               (free_update.cpp)
//           with them: substeps of position-based dynamics         (contact_update.cpp)
//   rotate  version 7's spin angles, for every path above           (rotation_pass.cpp)
//   remove  the dead out of the pool, keeping the order of the rest (solvers/pool_reorder.cpp)
//   stats   counts, max distance and speed, bounds, measured in the motion's last pass

#include <algorithm>
#include <cmath>

#include "emission.hpp"
#include "emitter_instance.hpp"
#include "emitter_spawn.hpp"
#include "free_update.hpp"
#include "initial_columns.hpp"
#include "material_rules.hpp"
#include "select.hpp"
#include "update_frame.hpp"

namespace mote::detail {
namespace {

// As the flow's slack: 7.5 per metre over 2 m cut into steps gives 15, not 14.
constexpr double kDistanceSlack = 1e-7;

// Gravity along -y at scale 1 is computed as before version 7 (a.y -= g),
// so that every older scene keeps its bits.
vec3 world_acceleration(const Forces& f) {
    vec3 a{0.0f};
    if (f.mode == ForceMode::gravity || f.mode == ForceMode::gravity_and_wind) {
        if (f.gravity_direction == vec3{0.0f, -1.0f, 0.0f} && f.gravity_scale == 1.0f) {
            a.y -= f.gravity;
        } else {
            a += glm::normalize(f.gravity_direction) * (f.gravity * f.gravity_scale);
        }
    }
    if (f.mode == ForceMode::wind || f.mode == ForceMode::gravity_and_wind) a += f.wind;
    return a;
}

// The world brought the desc up to date (sync_desc) before it grouped the
// instances by collision group.
bool begin_update(const EmitterInstance& instance) {
    return instance.state == PlaybackState::playing && instance.has_active;
}

UpdateFrame frame_of(const EmitterInstance& instance, float dt, const UpdateSettings& settings) {
    const EmitterDesc& d = instance.active;
    const bool local = d.space.space == SimulationSpace::local;
    UpdateFrame f;
    f.t0 = instance.clock;
    f.t1 = f.t0 + double(dt) * double(d.playback.time_multiplier);
    f.step = static_cast<float>(f.t1 - f.t0);
    f.acceleration = world_acceleration(d.physics.forces);
    if (local) f.acceleration = glm::inverse(instance.transform.orientation) * f.acceleration;
    f.collides = d.physics.collider.type != ColliderType::none;
    f.inter = f.collides && d.physics.collider.inter_collisions;
    f.ages = d.instantiation.lifetime.mode != Lifetime::Mode::infinite;
    f.kill_boundary = f.collides && d.physics.boundary.type != BoundaryType::none &&
                      d.physics.boundary.effect == BoundaryEffect::kill;
    f.origin = local ? vec3{0.0f} : instance.transform.position;
    f.substeps = f.inter ? settings.collision_substeps : 1;
    return f;
}

// Substeps for the fast pairs (WorldSettings::max_collision_substeps): two
// particles closing head-on at w meet in some substep of h if w h <= 2 reach,
// their contact distance; w is at most twice the fastest speed the update
// can reach. Point colliders of no contact distance cannot be helped.
void fit_substeps(const EmitterInstance& instance, const UpdateSettings& settings, UpdateFrame& f) {
    const float reach = collider_reach(instance.active.physics.collider);
    f.safe_closing_speed = f.step > 0.0f ? 2.0f * reach * float(f.substeps) / f.step : 0.0f;
    if (settings.max_collision_substeps <= f.substeps || !(reach > 0.0f) || !(f.step > 0.0f)) return;
    f.substeps = substeps_for(fastest_speed(instance, f), reach, f.step, f.substeps, settings.max_collision_substeps);
    f.safe_closing_speed = 2.0f * reach * float(f.substeps) / f.step;
}

// Rate over distance (Spawning::rate_over_distance): particles per metre
// the transform moved since the last update, fractions carried, spread
// along the path from where it was to where it is (spawn_along), while the
// emission is active. The first update after play only notes the position.
void distance_spawn(EmitterInstance& instance, const UpdateFrame& f) {
    const EmitterDesc& d = instance.active;
    const vec3 from = instance.last_position, now = instance.transform.position;
    const bool had = instance.has_last_position;
    instance.last_position = now;
    instance.has_last_position = true;
    const double rate = d.spawning.rate_over_distance;
    if (!had || !(rate > 0.0) || !emission_active_at(d, f.t1 - d.playback.start_delay)) return;
    const double distance = glm::length(glm::dvec3(now) - glm::dvec3(from));
    if (!(distance > 0.0)) return;
    const double owed = instance.distance_carry + rate * distance;
    const double whole = std::floor(owed + kDistanceSlack);
    const SpawnPath path{from, (1.0 - instance.distance_carry) / (rate * distance), 1.0 / (rate * distance), f.t0,
                         f.t1};
    instance.distance_carry = std::max(0.0, owed - whole);
    const std::uint32_t cap = d.spawning.max_particles;
    const std::uint32_t room = cap - std::min(cap, instance.pool.size);
    const auto born = static_cast<std::uint32_t>(std::min(whole, double(room)));  // past the cap: not owed
    spawn_along(instance, born, path);
    instance.stats.spawned += born;
    instance.stats.total_spawned += born;
}

void spawn_phase(EmitterInstance& instance, const UpdateFrame& f) {
    const EmitterDesc& d = instance.active;
    const double delay = d.playback.start_delay;
    Emission due = particles_due(d, f.t0 - delay, f.t1 - delay, instance.flow_carry);
    // Version 7's burst list adds to the mode's particles.
    const Emission bursts = burst_particles(d, instance.stream_key, f.t0 - delay, f.t1 - delay);
    due.particles += bursts.particles;
    due.dropped_time += bursts.dropped_time;
    instance.stats.dropped_time += due.dropped_time;
    const std::uint32_t cap = d.spawning.max_particles;
    const std::uint32_t room = cap - std::min(cap, instance.pool.size);
    const auto born = static_cast<std::uint32_t>(std::min<std::uint64_t>(due.particles, room));
    spawn_particles(instance, born, static_cast<float>(f.t0));
    instance.stats.spawned += born;
    instance.stats.total_spawned += born;
    distance_spawn(instance, f);
    if (instance.dead.size() < instance.pool.capacity()) instance.dead.resize(instance.pool.capacity(), 0);
}

// The world colliders this update's particles meet, in the simulation space.
void place_phase(EmitterInstance& instance, const UpdateFrame& f, const UpdateSettings& settings) {
    instance.placed.clear();
    if (settings.colliders == nullptr || !f.collides) return;
    const EmitterDesc& d = instance.active;
    place_colliders(*settings.colliders, d.physics.collider, d.space.space == SimulationSpace::local,
                    instance.transform, settings.span, instance.placed);
    if (!instance.placed.empty()) instance.collider_grid.build(instance.placed);
}

// Where the particles start the update, for the world colliders' sweeps.
void keep_start(EmitterInstance& instance) {
    ParticlePool& pool = instance.pool;
    ContactScratch& s = instance.contacts;
    s.fit(pool.capacity());
    std::copy_n(pool.x.data(), pool.size, s.sx.data());
    std::copy_n(pool.y.data(), pool.size, s.sy.data());
    std::copy_n(pool.z.data(), pool.size, s.sz.data());
}

// Integrate, age, boundary and measurements in one pass over the particles,
// then the world colliders.
MotionOutcome free_phase(EmitterInstance& instance, const UpdateFrame& f, const UpdateSettings& settings) {
    const EmitterDesc& d = instance.active;
    ParticlePool& pool = instance.pool;
    const bool world = !instance.placed.empty();
    if (world) keep_start(instance);
    FreeUpdate pass;
    pass.acceleration = f.acceleration;
    pass.dt = f.step;
    pass.ages = f.ages;
    pass.now = static_cast<float>(f.t1);
    pass.restitution_threshold = settings.restitution_threshold;
    pass.boundary = f.collides && d.physics.boundary.type != BoundaryType::none ? &d.physics.boundary : nullptr;
    pass.static_friction = combine_friction(d.physics.boundary.static_friction, d.physics.collider.static_friction);
    pass.dynamic_friction = combine_friction(d.physics.boundary.dynamic_friction, d.physics.collider.dynamic_friction);
    pass.exact_box = settings.bounds_method == BoundsMethod::exact;
    pass.origin = f.origin;
    pass.lifetime = column_ref(pool.lifetime, constant_lifetime(d));
    pass.radius = column_ref(pool.radius, constant_radius(d));
    pass.measure = true;
    if (f.forces) {  // version 7's forces go into the velocity first; the fused pass adds none
        apply_forces(force_target(pool), force_plan(instance, f), f.step, *settings.tasks);
        pass.acceleration = vec3{0.0f};
    }
    const FreeUpdateResult r = run_free_update(pool, pass, instance.dead, *settings.tasks);
    if (f.motion) apply_motion(force_target(pool), force_plan(instance, f), f.step, *settings.tasks);
    HitRecording recording;
    MotionOutcome out;
    out.expired = r.expired;
    out.boundary_hits = r.boundary_hits;
    out.dead_left = r.expired > 0 || (f.kill_boundary && r.boundary_hits > 0);
    out.extent = r.extent;
    if (world) {
        const ContactScratch& s = instance.contacts;
        const WorldContactPass contacts{instance.placed.data(), settings.restitution_threshold,
                                        &instance.collider_grid};
        const FreeContactResult c = collide_free(
            pool, pass.radius, s.sx.data(), s.sy.data(), s.sz.data(), out.dead_left ? instance.dead.data() : nullptr,
            f.step, pass.acceleration, contacts, f.origin, *settings.tasks, hit_recording(instance, recording));
        take_free_hits(instance);
        // The fused pass measured before the contacts moved some: the extent
        // keeps those measurements and takes in where the moved ones went
        // (a box that may be a little large, never too small).
        out.collider_hits = c.hits;
        out.extent.max_distance2 = std::max(out.extent.max_distance2, c.extent.max_distance2);
        out.extent.max_speed2 = std::max(out.extent.max_speed2, c.extent.max_speed2);
        out.extent.box = {glm::min(out.extent.box.min, c.extent.box.min),
                          glm::max(out.extent.box.max, c.extent.box.max)};
    }
    return out;
}

void remove_phase(EmitterInstance& instance, const MotionOutcome& motion, const UpdateSettings& settings) {
    instance.stats.killed += motion.removed;
    if (!motion.dead_left) return;
    before_removal(instance);
    PoolColumns columns{instance.pool, instance.dead, {}};
    instance.stats.killed += instance.reorder.remove_dead(columns, *settings.tasks);
}

// Fills max distance, max speed and bounds from the motion's measurements,
// made in the simulation space around the emitter (with the box when the
// method is exact).
void stats_phase(EmitterInstance& instance, const UpdateFrame& f, const MotionOutcome& motion, BoundsMethod method) {
    const EmitterDesc& d = instance.active;
    EmitterStats& s = instance.stats;
    s.substeps = f.inter ? f.substeps : 0;
    s.safe_closing_speed = f.inter ? f.safe_closing_speed : 0.0f;
    s.inter_collisions = motion.inter_collisions;
    s.boundary_collisions = motion.boundary_hits;
    s.collider_hits = motion.collider_hits;
    const Extent& e = motion.extent;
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
    ++s.updates;
}

PhaseTimes minus(const PhaseTimes& a, const PhaseTimes& b) {
    return {a.spawn_ms - b.spawn_ms,       a.integrate_ms - b.integrate_ms, a.collide_ms - b.collide_ms,
            a.boundary_ms - b.boundary_ms, a.compact_ms - b.compact_ms,     a.stats_ms - b.stats_ms};
}

// The times of this update alone: the stats sum the step's. (fl(b + x) - b
// is never below 0, so neither is a phase.)
void mark_trace(EmitterInstance& instance, const PreparedUpdate& update, std::uint32_t worker) {
    instance.trace = {update.started, minus(instance.stats.phases, update.before), worker, true};
}

}  // namespace

float collider_reach(const Collider& c) {
    return c.type == ColliderType::point ? c.point_contact_distance : 2.0f * c.radius.lowest();
}

float fastest_speed(const EmitterInstance& instance, const UpdateFrame& f) {
    const ParticlePool& pool = instance.pool;
    const float* __restrict vx = pool.vx.data();
    const float* __restrict vy = pool.vy.data();
    const float* __restrict vz = pool.vz.data();
    float speed2 = 0.0f;
#pragma omp simd reduction(max : speed2)
    for (std::size_t i = 0; i < pool.size; ++i) speed2 = greater(speed2, vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i]);
    return std::sqrt(speed2) + glm::length(f.acceleration) * f.step;
}

std::uint32_t substeps_for(float fastest, float reach, float step, std::uint32_t base, std::uint32_t cap) {
    if (cap <= base || !(reach > 0.0f) || !(step > 0.0f)) return base;
    const float needed = std::ceil(2.0f * fastest * step / (2.0f * reach));
    if (!(needed > float(base))) return base;
    return static_cast<std::uint32_t>(needed < float(cap) ? needed : float(cap));
}

bool prepare_update(EmitterInstance& instance, float dt, const UpdateSettings& settings, PreparedUpdate& update) {
    if (!begin_update(instance)) return false;
    update.timer = PhaseTimer{};
    update.started = update.timer.last();
    update.before = instance.stats.phases;
    UpdateFrame& frame = update.frame;
    frame = frame_of(instance, dt, settings);
    place_forces(instance, frame, settings);
    const std::uint32_t born_from = instance.pool.size;
    spawn_phase(instance, frame);
    if (frame.inter) fit_substeps(instance, settings, frame);
    place_phase(instance, frame, settings);
    begin_update_events(instance, frame, settings, born_from);
    update.timer.lap(instance.stats.phases.spawn_ms);
    return true;
}

void finish_update(EmitterInstance& instance, PreparedUpdate& update, MotionOutcome& motion,
                   const UpdateSettings& settings) {
    const UpdateFrame& frame = update.frame;
    PhaseTimer& timer = update.timer;
    EmitterStats& stats = instance.stats;
    if (frame.inter) take_pending_hits(instance);
    rotate_particles(instance, frame.t0, frame.t1);
    volume_phase(instance, motion, frame.inter || frame.ages || frame.kill_boundary);
    timer.lap(stats.phases.boundary_ms);
    instance.clock = frame.t1;
    remove_phase(instance, motion, settings);
    timer.lap(stats.phases.compact_ms);
    stats_phase(instance, frame, motion, settings.bounds_method);
    timer.lap(stats.phases.stats_ms);
    if (settings.trace) mark_trace(instance, update, settings.worker);  // the one branch tracing costs
    refresh_passive_stats(instance);
}

MotionOutcome move_alone(EmitterInstance& instance, PreparedUpdate& update, const UpdateSettings& settings) {
    const UpdateFrame& frame = update.frame;
    if (frame.inter) return contact_phase(instance, frame, settings, update.timer);
    MotionOutcome motion = free_phase(instance, frame, settings);
    update.timer.lap(instance.stats.phases.integrate_ms);
    return motion;
}

void update_emitter(EmitterInstance& instance, float dt, const UpdateSettings& settings) {
    PreparedUpdate update;
    if (!prepare_update(instance, dt, settings, update)) return;
    MotionOutcome motion = move_alone(instance, update, settings);
    finish_update(instance, update, motion, settings);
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
        instance.birth_mark = 0;
        instance.stats.total_spawned = 0;
        instance.distance_carry = 0.0;
        instance.has_last_position = false;
    }
    instance.state = PlaybackState::playing;
    refresh_passive_stats(instance);
}

std::uint64_t prewarm(EmitterInstance& instance, const UpdateSettings& settings) {
    if (!instance.has_active || instance.state != PlaybackState::playing) return 0;
    const Playback& p = instance.active.playback;
    if (!p.prewarm || !(p.time_multiplier > 0.0f)) return 0;
    // One whole cycle of emission: the start delay, then the duration.
    const double target = double(p.start_delay) + double(p.duration);
    std::uint64_t steps = 0;
    for (; steps < kMaxPrewarmSteps && instance.clock < target; ++steps)
        update_emitter(instance, kPrewarmStep, settings);
    instance.events.clear();  // no host saw these updates
    refresh_passive_stats(instance);
    return steps;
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
    instance.distance_carry = 0.0;
    instance.has_last_position = false;
    instance.birth_mark = 0;
    instance.stats = EmitterStats{};
    instance.events.clear();
    refresh_passive_stats(instance);
}

}  // namespace mote::detail
