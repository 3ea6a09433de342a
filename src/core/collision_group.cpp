// One update of a collision group, as contact_update.cpp runs one emitter's,
// with the pair passes over every member's particles at once:
//   prepare    each member: begin, frame, spawn, placement, events
//   expire     each member: the lifetimes that ended leave its pool
//   gather     positions, velocities and the pair passes' materials into the
//              group's columns, member after member (a point collider's
//              contact distance as a radius of half of it, so a pair's reach
//              is the sum of its radii whatever the mix)
//   substeps   predict each member; one broad phase; the position passes over
//              every pair, each member's world colliders and boundary after
//              each; derive each member; one velocity pass
//   scatter    positions, velocities and the kill boundary's dead back
//   finish     each member: hits, volumes, removal, stats
// The group's columns are never reordered and keep the dead where they are,
// so a member's part of them stays its pool, index for index.

#include "collision_group.hpp"

#include <algorithm>
#include <cmath>

#include "emitter_instance.hpp"
#include "select.hpp"
#include "update_frame.hpp"

namespace mote::detail {

struct CollisionGroup::Member {
    EmitterInstance* instance = nullptr;
    PreparedUpdate update;
    MotionOutcome out;
    std::uint32_t offset = 0;
    CollisionParticles view;  // its part of the group's columns, with its own settings
    std::uint8_t* dead = nullptr;
    BoundaryPass boundary;
};

CollisionGroup::CollisionGroup() = default;
CollisionGroup::~CollisionGroup() = default;
CollisionGroup::CollisionGroup(CollisionGroup&&) noexcept = default;
CollisionGroup& CollisionGroup::operator=(CollisionGroup&&) noexcept = default;

std::uint64_t CollisionGroup::particles() const {
    std::uint64_t n = 0;
    for (const EmitterInstance* m : members) n += m->pool.size;
    return n;
}

namespace {

using Member = CollisionGroup::Member;

// The lifetimes that end in the update, out of the pool before the gather
// (an emitter alone flags them in the first predict and drops them at the
// first build, before any pair sees them: the same particles).
std::uint32_t expire(EmitterInstance& instance, const UpdateFrame& frame, TaskSystem& tasks) {
    if (!frame.ages) return 0;
    ParticlePool& pool = instance.pool;
    const ColumnRef life = column_ref(pool.lifetime, constant_lifetime(instance.active));
    const float now = static_cast<float>(frame.t1);
    std::uint8_t* dead = instance.dead.data();
    std::uint32_t expired = 0;
    for (std::uint32_t i = 0; i < pool.size; ++i) {
        const bool live = now - pool.birth_time[i] < life[i];
        dead[i] = live ? 0 : 1;
        expired += live ? 0u : 1u;
    }
    if (expired == 0) return 0;
    before_removal(instance);
    PoolColumns columns{pool, instance.dead, {}};
    move_with_particles(instance.events, columns.scratch);
    instance.reorder.remove_dead(columns, tasks);
    return expired;
}

void fit(CollisionGroup& g, std::size_t n) {
    for (std::vector<float>* c : {&g.x, &g.y, &g.z, &g.vx, &g.vy, &g.vz, &g.sx, &g.sy, &g.sz, &g.tx, &g.ty, &g.tz,
                                  &g.radius, &g.inv_mass, &g.restitution, &g.static_friction, &g.dynamic_friction}) {
        if (c->size() < n) c->resize(n);
    }
    if (g.flags.size() < n) g.flags.resize(n);
    if (g.dead.size() < n) g.dead.resize(n);
}

// The group's view: every member's particles, each pair's materials from
// its two particles.
CollisionParticles gather(CollisionGroup& g, const UpdateSettings& settings, float h) {
    std::uint32_t n = 0;
    for (const Member& m : g.joined) n += m.instance->pool.size;
    fit(g, n);
    CollisionParticles c;
    c.count = n;
    c.may_die = false;
    bool same_friction = true;  // then the pairs' coefficients are the members' one pair
    const Collider& first = g.joined.front().instance->active.physics.collider;
    const float first_s = first.friction_between_particles ? first.static_friction : 0.0f;
    const float first_d = first.friction_between_particles ? first.dynamic_friction : 0.0f;
    float max_radius = 0.0f;
    for (std::size_t k = 0; k < g.joined.size(); ++k) {
        Member& m = g.joined[k];
        const EmitterInstance& e = *m.instance;
        const ParticlePool& pool = e.pool;
        const Collider& col = e.active.physics.collider;
        const std::uint32_t o = m.offset, count = pool.size;
        std::copy_n(pool.x.data(), count, g.x.data() + o), std::copy_n(pool.y.data(), count, g.y.data() + o);
        std::copy_n(pool.z.data(), count, g.z.data() + o), std::copy_n(pool.vx.data(), count, g.vx.data() + o);
        std::copy_n(pool.vy.data(), count, g.vy.data() + o), std::copy_n(pool.vz.data(), count, g.vz.data() + o);
        const ColumnRef radius = column_ref(pool.radius, constant_radius(e.active));
        const ColumnRef inv_mass = column_ref(pool.inv_mass, constant_inv_mass(e.active));
        const ColumnRef restitution = column_ref(pool.restitution, constant_restitution(e.active));
        const bool point = col.type == ColliderType::point;
        const float half_contact = 0.5f * col.point_contact_distance;
        const float mu_s = col.friction_between_particles ? col.static_friction : 0.0f;
        const float mu_d = col.friction_between_particles ? col.dynamic_friction : 0.0f;
        for (std::uint32_t i = 0; i < count; ++i) {
            g.radius[o + i] = point ? half_contact : radius[i];
            g.inv_mass[o + i] = inv_mass[i];
            g.restitution[o + i] = restitution[i];
            max_radius = greater(max_radius, g.radius[o + i]);
        }
        std::fill_n(g.static_friction.data() + o, count, mu_s);
        std::fill_n(g.dynamic_friction.data() + o, count, mu_d);
        std::fill_n(g.dead.data() + o, count, std::uint8_t{0});
        same_friction = same_friction && mu_s == first_s && mu_d == first_d;
        c.static_friction = greater(c.static_friction, mu_s);
        c.dynamic_friction = greater(c.dynamic_friction, mu_d);
        c.may_die = c.may_die || m.view.may_die;
    }
    c.x = g.x.data(), c.y = g.y.data(), c.z = g.z.data();
    c.vx = g.vx.data(), c.vy = g.vy.data(), c.vz = g.vz.data();
    c.sx = g.sx.data(), c.sy = g.sy.data(), c.sz = g.sz.data();
    c.tx = g.tx.data(), c.ty = g.ty.data(), c.tz = g.tz.data();
    c.flags = g.flags.data();
    c.dead = g.dead.data();
    c.radius = {g.radius.data(), 0.0f};
    c.inv_mass = {g.inv_mass.data(), 0.0f};
    c.restitution = {g.restitution.data(), 0.0f};
    if (!same_friction) {
        c.particle_static_friction = g.static_friction.data();
        c.particle_dynamic_friction = g.dynamic_friction.data();
    }
    c.max_radius = max_radius;
    c.contact_margin = 0.0f;
    c.restitution_threshold = settings.restitution_threshold;
    c.max_depenetration_speed = settings.max_depenetration_speed;
    c.scheme = settings.collision_scheme;
    c.dt = h;
    return c;
}

// A member's part of the group's columns, with its own radii, masses and
// boundary (a point collider's radius stays 0 against its walls).
void point_into_group(CollisionGroup& g, Member& m) {
    CollisionParticles& v = m.view;
    const std::uint32_t o = m.offset;
    v.x = g.x.data() + o, v.y = g.y.data() + o, v.z = g.z.data() + o;
    v.vx = g.vx.data() + o, v.vy = g.vy.data() + o, v.vz = g.vz.data() + o;
    v.sx = g.sx.data() + o, v.sy = g.sy.data() + o, v.sz = g.sz.data() + o;
    v.tx = g.tx.data() + o, v.ty = g.ty.data() + o, v.tz = g.tz.data() + o;
    v.flags = g.flags.data() + o;
    v.dead = m.dead = g.dead.data() + o;
}

void scatter(CollisionGroup& g) {
    for (Member& m : g.joined) {
        EmitterInstance& e = *m.instance;
        ParticlePool& pool = e.pool;
        const std::uint32_t o = m.offset, count = pool.size;
        std::copy_n(g.x.data() + o, count, pool.x.data()), std::copy_n(g.y.data() + o, count, pool.y.data());
        std::copy_n(g.z.data() + o, count, pool.z.data()), std::copy_n(g.vx.data() + o, count, pool.vx.data());
        std::copy_n(g.vy.data() + o, count, pool.vy.data()), std::copy_n(g.vz.data() + o, count, pool.vz.data());
        std::copy_n(g.dead.data() + o, count, e.dead.data());
    }
}

// The substeps for the fastest pair of the group: the fastest particle
// against the shortest reach.
std::uint32_t group_substeps(const CollisionGroup& g, const UpdateSettings& settings, float& safe_speed) {
    const UpdateFrame& lead = g.joined.front().update.frame;
    float reach = collider_reach(g.joined.front().instance->active.physics.collider);
    for (const Member& m : g.joined) reach = lesser(reach, collider_reach(m.instance->active.physics.collider));
    std::uint32_t substeps = lead.substeps;
    for (const Member& m : g.joined) substeps = std::min(substeps, m.update.frame.substeps);  // the base
    if (settings.max_collision_substeps > substeps && reach > 0.0f && lead.step > 0.0f) {
        float fastest = 0.0f;
        for (const Member& m : g.joined) fastest = greater(fastest, fastest_speed(*m.instance, m.update.frame));
        substeps = substeps_for(fastest, reach, lead.step, substeps, settings.max_collision_substeps);
    }
    safe_speed = lead.step > 0.0f ? 2.0f * reach * float(substeps) / lead.step : 0.0f;
    return substeps;
}

struct Moved {
    Aabb bounds{vec3{0.0f}, vec3{-1.0f}};
    bool any = false;
    float displacement2 = 0.0f, speed2 = 0.0f;
    void add(const PredictResult& r) {
        displacement2 = greater(displacement2, r.max_displacement2);
        speed2 = greater(speed2, r.max_speed2);
        if (!(r.bounds.min.x <= r.bounds.max.x)) return;
        bounds = any ? Aabb{glm::min(bounds.min, r.bounds.min), glm::max(bounds.max, r.bounds.max)} : r.bounds;
        any = true;
    }
};

// Groups of at least this many particles are kept in cell order, as the grid
// solver keeps an emitter alone (solvers/grid_solver.cpp), unless at most one
// in kDisplacedShare is out of it.
constexpr std::uint32_t kReorderFrom = 4096;
constexpr std::uint32_t kDisplacedShare = 16;

template <class T>
void permute_column(std::vector<T>& column, std::vector<T>& copy, std::span<const std::uint32_t> from) {
    if (copy.size() < from.size()) copy.resize(from.size());
    for (std::size_t k = 0; k < from.size(); ++k) copy[k] = column[from[k]];
    std::copy_n(copy.data(), from.size(), column.data());
}

// After the first build: each member's particles in the grid's cell order,
// within the member's own part, so the pair passes read neighbours from
// nearby memory and each part stays its pool. Returns whether anything moved
// (the lists must be built again).
bool keep_in_cell_order(CollisionGroup& g, const CollisionParticles& all, TaskSystem& tasks) {
    const std::span<const std::uint32_t> order = g.solver->cell_order();
    if (all.count < kReorderFrom || order.size() != all.count) return false;
    std::uint32_t displaced = 0;
    for (std::uint32_t k = 0; k < all.count; ++k) displaced += order[k] != k ? 1u : 0u;
    if (displaced <= all.count / kDisplacedShare) return false;
    g.permutation.resize(all.count);
    for (const Member& m : g.joined) {  // a group has a few members: one pass over the order each
        const std::uint32_t begin = m.offset, end = m.offset + m.instance->pool.size;
        std::uint32_t next = begin;
        for (const std::uint32_t i : order) {
            if (i >= begin && i < end) g.permutation[next++] = i;
        }
    }
    const std::span<const std::uint32_t> from(g.permutation.data(), all.count);
    for (std::vector<float>* c : {&g.x, &g.y, &g.z, &g.vx, &g.vy, &g.vz, &g.sx, &g.sy, &g.sz, &g.tx, &g.ty, &g.tz,
                                  &g.radius, &g.inv_mass, &g.restitution, &g.static_friction, &g.dynamic_friction}) {
        permute_column(*c, g.moved_floats, from);
    }
    permute_column(g.flags, g.moved_words, from);
    permute_column(g.dead, g.moved_bytes, from);
    for (const Member& m : g.joined) {  // the pools' other columns, and the volumes' start positions
        EmitterInstance& e = *m.instance;
        const std::uint32_t n = e.pool.size;
        g.source.resize(n);
        for (std::uint32_t j = 0; j < n; ++j) g.source[j] = g.permutation[m.offset + j] - m.offset;
        PoolColumns columns{e.pool, e.dead, {}};
        move_with_particles(e.events, columns.scratch);
        e.reorder.permute(columns, g.source, tasks);
    }
    return true;
}

void substeps(CollisionGroup& g, CollisionParticles& all, const UpdateSettings& settings, PhaseTimes& times) {
    TaskSystem& tasks = *settings.tasks;
    Solver& solver = *g.solver;
    const UpdateFrame& lead = g.joined.front().update.frame;
    const std::uint32_t count = lead.substeps;
    PhaseTimer timer;
    float skin = 0.0f;
    for (std::uint32_t sub = 0; sub < count; ++sub) {
        Moved moved;
        for (Member& m : g.joined) {
            EmitterInstance& e = *m.instance;
            place_substep(e, m.update.frame, sub);
            PredictPass prediction = predict_pass(e, m.update.frame, sub);
            prediction.ages = false;  // expired before the gather
            for (int a = 0; a < 3 && sub > 0; ++a) {
                const float* anchor = solver.anchor(a);
                prediction.anchor[a] = anchor != nullptr ? anchor + m.offset : nullptr;
            }
            const UpdateFrame& frame = m.update.frame;
            ForcePlan plan;
            if (frame.forces || frame.motion) {  // the member's part of the group's columns
                plan = force_plan(e, frame);
                plan.inv_mass = m.view.inv_mass, plan.radius = m.view.radius;
                plan.ages = false;  // the gather left the expired out; the curves read t = 0
            }
            if (frame.forces) {
                const CollisionParticles& v = m.view;
                apply_forces({v.count, v.x, v.y, v.z, v.vx, v.vy, v.vz}, plan, v.dt, tasks);
            }
            moved.add(predict(m.view, m.dead, m.view.flags, prediction, tasks));
            if (frame.motion) move_over_lifetime(m.view, plan, m.view.dt, tasks);
        }
        timer.lap(times.integrate_ms);
        const float reach = 2.0f * all.max_radius;
        if (sub == 0 || moved.displacement2 >= 0.25f * skin * skin) {
            skin = skin_for(count, reach, all.dt, moved.speed2);
            solver.build_in_place(all, {moved.bounds, skin, false}, tasks);
            if (sub == 0 && keep_in_cell_order(g, all, tasks))
                solver.build_in_place(all, {moved.bounds, skin, false}, tasks);
        }
        solver.begin_substep();
        for (std::uint32_t pass = 0; pass < settings.collision_iterations; ++pass) {
            const std::uint32_t touching = solver.solve_positions(all, tasks);
            timer.lap(times.collide_ms);
            for (Member& m : g.joined) {
                EmitterInstance& e = *m.instance;
                if (pass == 0) m.out.inter_collisions = std::max(m.out.inter_collisions, touching);
                if (!e.placed.empty()) {
                    const WorldContactPass contacts{e.contacts.placed.data(), settings.restitution_threshold,
                                                    &e.collider_grid};
                    project_world(m.view, contacts, e.world_contacts, pass == 0, tasks);
                }
                if (pass + 1 < settings.collision_iterations) {
                    project_boundary(m.view, m.dead, m.view.flags, m.boundary, tasks);
                }
            }
            timer.lap(times.boundary_ms);
        }
        for (Member& m : g.joined) {
            EmitterInstance& e = *m.instance;
            DerivePass derive_pass;
            derive_pass.boundary = m.boundary;
            derive_pass.measure = sub + 1 == count;
            derive_pass.origin = m.update.frame.origin;
            const DeriveResult derived = derive(m.view, m.dead, m.view.flags, derive_pass, tasks);
            m.out.boundary_hits = std::max(m.out.boundary_hits, derived.boundary_hits);
            if (derive_pass.measure) m.out.extent = derived.extent;
            if (!e.placed.empty()) {
                const WorldContactPass contacts{e.contacts.placed.data(), settings.restitution_threshold,
                                                &e.collider_grid};
                m.out.collider_hits =
                    std::max(m.out.collider_hits, bounce_world(m.view, contacts, e.world_contacts, tasks));
            }
        }
        timer.lap(times.boundary_ms);
        solver.solve_velocities(all, tasks, g.contacts ? &g.impulses : nullptr);
        if (g.contacts) take_pair_contacts(g.impulses, g.contact_members, all.x, all.y, all.z);
        timer.lap(times.collide_ms);
    }
}

// Can move with the group's first member: the same step, and still colliding
// with the others after this update's edits.
bool joins(const EmitterInstance& instance, const UpdateFrame& frame, const UpdateFrame* lead) {
    const Collider& c = instance.active.physics.collider;
    if (!frame.inter || c.collision_group == 0 || instance.active.space.space != SimulationSpace::global) return false;
    return lead == nullptr || frame.step == lead->step;
}

// The group's time for the motion goes to its members by their share of the particles.
void share_times(CollisionGroup& g, const PhaseTimes& times, std::uint32_t total) {
    for (Member& m : g.joined) {
        const double share = total > 0 ? double(m.instance->pool.size) / double(total) : 1.0 / double(g.joined.size());
        PhaseTimes& p = m.instance->stats.phases;
        p.integrate_ms += times.integrate_ms * share;
        p.collide_ms += times.collide_ms * share;
        p.boundary_ms += times.boundary_ms * share;
        m.update.timer = PhaseTimer{};
    }
}

// The members' contact events: one recording over the group, each pair's
// events for the emitters of its two particles.
void record_contacts(CollisionGroup& g, std::uint32_t n) {
    g.contacts = false;
    g.contact_thresholds.clear();
    g.contact_members.clear();
    std::uint32_t room = 0;
    for (const Member& m : g.joined) {
        const EventLog& log = m.instance->events;
        g.contact_thresholds.push_back(log.contact_threshold);
        g.contact_members.push_back({m.instance, m.offset});
        g.contacts = g.contacts || log.contact_threshold >= 0.0f;
        room = std::max(room, log.settings.capacity);
    }
    if (!g.contacts) return;
    if (g.member_of.size() < n) g.member_of.resize(n);
    for (std::uint32_t k = 0; k < g.joined.size(); ++k) {
        const Member& m = g.joined[k];
        std::fill_n(g.member_of.data() + m.offset, m.instance->pool.size, k);
    }
    g.impulses.member = g.member_of.data();
    g.impulses.threshold = g.contact_thresholds;
    g.impulses.room = room;
}

}  // namespace

void update_group(CollisionGroup& g, float dt, const UpdateSettings& settings, SolverKind kind) {
    if (g.solver == nullptr || g.solver->kind() != kind) g.solver = make_solver(kind);
    g.joined.clear();
    for (EmitterInstance* instance : g.members) {
        Member m;
        m.instance = instance;
        if (!prepare_update(*instance, dt, settings, m.update)) continue;
        const UpdateFrame* lead = g.joined.empty() ? nullptr : &g.joined.front().update.frame;
        if (joins(*instance, m.update.frame, lead)) {
            g.joined.push_back(m);
            continue;
        }
        MotionOutcome motion = move_alone(*instance, m.update, settings);
        finish_update(*instance, m.update, motion, settings);
    }
    if (g.joined.empty()) return;
    float safe_speed = 0.0f;
    const std::uint32_t count = group_substeps(g, settings, safe_speed);
    std::uint32_t offset = 0;
    for (Member& m : g.joined) {
        EmitterInstance& e = *m.instance;
        m.update.frame.substeps = count;
        m.update.frame.safe_closing_speed = safe_speed;
        m.out.expired = m.out.removed = expire(e, m.update.frame, *settings.tasks);
        m.out.dead_left = m.update.frame.kill_boundary;
        if (!e.placed.empty()) e.world_contacts.fit(e.pool.capacity());
        m.offset = offset;
        offset += e.pool.size;
        m.view = collision_view(e, settings, m.update.frame.step / float(count));
        m.boundary = boundary_pass(e, m.update.frame, settings);
        m.update.timer.lap(e.stats.phases.integrate_ms);
    }
    PhaseTimes times;
    CollisionParticles all = gather(g, settings, g.joined.front().update.frame.step / float(count));
    record_contacts(g, all.count);
    for (Member& m : g.joined) point_into_group(g, m);
    substeps(g, all, settings, times);
    scatter(g);
    share_times(g, times, all.count);
    for (Member& m : g.joined) finish_update(*m.instance, m.update, m.out, settings);
}

}  // namespace mote::detail
