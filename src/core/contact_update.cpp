// An update of an emitter whose particles collide with each other, as
// `collision_substeps` substeps of position-based dynamics (the order is in
// solvers/solver.hpp). The broad phase is built on the first substep and
// reused by the later ones while no particle has moved half its skin since.

#include <algorithm>
#include <cmath>

#include "contact_passes.hpp"
#include "material_rules.hpp"
#include "update_frame.hpp"

namespace mote::detail {
namespace {

// Extra reach of the broad phase, as a fraction of the contact distance. The
// lists are kept while no particle has moved half of it, so a wide skin lets
// later substeps reuse them; it also holds the pairs that a pass pushes into
// contact. When the fastest particle would use up the wide skin within two
// substeps, the lists are rebuilt every substep anyway: then they hold only
// the pairs touching after the prediction, the cheapest lists to build and to
// solve (a fountain's spray: 30% less time than with a skin of a tenth, and
// an elastic gas at 5 m/s keeps its energy better, -0.7% over 10 s instead
// of +3.5%).
constexpr float kWideSkin = 0.25f;

}  // namespace

float skin_for(std::uint32_t substeps, float reach, float h, float max_speed2) {
    if (substeps <= 1) return 0.0f;
    const float wide = kWideSkin * reach;
    const float travel = std::sqrt(max_speed2) * h;  // per substep
    return 4.0f * travel <= wide ? wide : 0.0f;
}

CollisionParticles collision_view(EmitterInstance& instance, const UpdateSettings& settings, float h) {
    const EmitterDesc& d = instance.active;
    ParticlePool& pool = instance.pool;
    ContactScratch& s = instance.contacts;
    CollisionParticles c;
    c.count = pool.size;
    c.x = pool.x.data(), c.y = pool.y.data(), c.z = pool.z.data();
    c.vx = pool.vx.data(), c.vy = pool.vy.data(), c.vz = pool.vz.data();
    c.sx = s.sx.data(), c.sy = s.sy.data(), c.sz = s.sz.data();
    c.tx = s.tx.data(), c.ty = s.ty.data(), c.tz = s.tz.data();
    c.flags = s.hits.data();
    c.inv_mass = column_ref(pool.inv_mass, constant_inv_mass(d));
    c.radius = column_ref(pool.radius, constant_radius(d));
    c.restitution = column_ref(pool.restitution, constant_restitution(d));
    c.dead = instance.dead.data();
    c.restitution_threshold = settings.restitution_threshold;
    c.dt = h;
    c.max_depenetration_speed = settings.max_depenetration_speed;
    c.may_die = d.physics.boundary.type != BoundaryType::none && d.physics.boundary.effect == BoundaryEffect::kill;
    c.scheme = settings.collision_scheme;
    c.max_radius = constant_radius(d);
    c.contact_margin =
        d.physics.collider.type == ColliderType::point ? d.physics.collider.point_contact_distance : 0.0f;
    if (d.physics.collider.friction_between_particles) {  // one material: the pair's is the particles'
        c.static_friction = d.physics.collider.static_friction;
        c.dynamic_friction = d.physics.collider.dynamic_friction;
    }
    return c;
}

BoundaryPass boundary_pass(const EmitterInstance& instance, const UpdateFrame& frame, const UpdateSettings& settings) {
    const EmitterDesc& d = instance.active;
    const Boundary& walls = d.physics.boundary;
    return {frame.collides && walls.type != BoundaryType::none ? &walls : nullptr, settings.restitution_threshold,
            combine_friction(walls.static_friction, d.physics.collider.static_friction),
            combine_friction(walls.dynamic_friction, d.physics.collider.dynamic_friction)};
}

PredictPass predict_pass(const EmitterInstance& instance, const UpdateFrame& frame, std::uint32_t sub) {
    PredictPass pass;
    pass.acceleration = frame.forces ? vec3{0.0f} : frame.acceleration;  // else the force pass gave it
    pass.first = sub == 0;
    pass.ages = frame.ages;
    pass.now = static_cast<float>(frame.t1);
    pass.lifetime = column_ref(instance.pool.lifetime, constant_lifetime(instance.active));
    pass.birth_time = instance.pool.birth_time.data();
    return pass;
}

void move_over_lifetime(const CollisionParticles& view, const ForcePlan& plan, float h, TaskSystem& tasks) {
    // The same push to the predicted positions and to x: derive sees no
    // motion the contacts made, and the stored velocity keeps out of it.
    apply_motion({view.count, view.x, view.y, view.z, view.vx, view.vy, view.vz}, plan, h, tasks);
    apply_motion({view.count, view.sx, view.sy, view.sz, view.vx, view.vy, view.vz}, plan, h, tasks);
}

void place_substep(EmitterInstance& instance, const UpdateFrame& frame, std::uint32_t sub) {
    std::vector<PlacedCollider>& parts = instance.contacts.placed;
    parts.clear();
    if (instance.placed.empty()) return;
    const float t0 = float(sub) / float(frame.substeps), t1 = float(sub + 1) / float(frame.substeps);
    for (const PlacedCollider& c : instance.placed) parts.push_back(c.part(t0, t1));
}

void ContactScratch::fit(std::uint32_t capacity) {
    if (sx.size() >= capacity) return;
    for (std::vector<float>* column : {&sx, &sy, &sz, &tx, &ty, &tz}) column->resize(capacity);
    hits.resize(capacity);
}

MotionOutcome contact_phase(EmitterInstance& instance, const UpdateFrame& frame, const UpdateSettings& settings,
                            PhaseTimer& timer) {
    ParticlePool& pool = instance.pool;
    EmitterStats& stats = instance.stats;
    TaskSystem& tasks = *settings.tasks;
    Solver& solver = *instance.solver;
    ContactScratch& scratch = instance.contacts;
    scratch.fit(pool.capacity());
    PoolColumns columns{pool, instance.dead, {{&scratch.sx, &scratch.sy, &scratch.sz}}};
    move_with_particles(instance.events, columns.scratch);  // event_log.hpp: the volumes' start positions
    const float h = frame.step / float(frame.substeps);
    const BoundaryPass boundary = boundary_pass(instance, frame, settings);
    MotionOutcome out;
    const bool world = !instance.placed.empty();
    if (world) instance.world_contacts.fit(pool.capacity());
    const std::vector<PlacedCollider>& parts = instance.contacts.placed;  // the colliders over one substep
    float skin = 0.0f;                                                    // of the lists built last
    for (std::uint32_t sub = 0; sub < frame.substeps; ++sub) {
        place_substep(instance, frame, sub);
        const WorldContactPass contacts{parts.data(), settings.restitution_threshold, &instance.collider_grid};
        CollisionParticles view = collision_view(instance, settings, h);
        PredictPass prediction = predict_pass(instance, frame, sub);
        for (int a = 0; a < 3 && sub > 0; ++a) prediction.anchor[a] = solver.anchor(a);
        if (frame.forces) apply_forces(force_target(pool), force_plan(instance, frame), h, tasks);
        const PredictResult moved = predict(view, instance.dead.data(), scratch.hits.data(), prediction, tasks);
        if (frame.motion) move_over_lifetime(view, force_plan(instance, frame), h, tasks);
        if (sub == 0) out.expired = moved.expired;
        timer.lap(stats.phases.integrate_ms);

        // The broad phase: on the first substep, then only when some particle
        // could have come within reach of one the lists do not pair it with.
        view.max_radius = moved.max_radius;
        const float reach = 2.0f * view.max_radius + view.contact_margin;
        if (sub == 0 || moved.max_displacement2 >= 0.25f * skin * skin) {
            skin = skin_for(frame.substeps, reach, h, moved.max_speed2);
            before_removal(instance);  // event_log.hpp: the deaths' events, as the build removes the dead
            out.removed += solver.build(columns, instance.reorder, view, {moved.bounds, skin, sub == 0}, tasks);
            view = collision_view(instance, settings, h);
            view.max_radius = moved.max_radius;
        }
        solver.begin_substep();
        for (std::uint32_t pass = 0; pass < settings.collision_iterations; ++pass) {
            const std::uint32_t touching = solver.solve_positions(view, tasks);
            if (pass == 0) out.inter_collisions = std::max(out.inter_collisions, touching);
            timer.lap(stats.phases.collide_ms);
            if (world) {
                project_world(view, contacts, instance.world_contacts, pass == 0, tasks);
                timer.lap(stats.phases.boundary_ms);
            }
            if (pass + 1 < settings.collision_iterations) {
                project_boundary(view, instance.dead.data(), scratch.hits.data(), boundary, tasks);
                timer.lap(stats.phases.boundary_ms);
            }
        }
        DerivePass derive_pass;
        derive_pass.boundary = boundary;
        derive_pass.measure = sub + 1 == frame.substeps;
        derive_pass.origin = frame.origin;
        const DeriveResult derived = derive(view, instance.dead.data(), scratch.hits.data(), derive_pass, tasks);
        out.boundary_hits = std::max(out.boundary_hits, derived.boundary_hits);
        if (derive_pass.measure) out.extent = derived.extent;
        if (world) {
            out.collider_hits =
                std::max(out.collider_hits, bounce_world(view, contacts, instance.world_contacts, tasks));
        }
        timer.lap(stats.phases.boundary_ms);
        PairImpulseLog* impulses = contact_recording(instance);
        solver.solve_velocities(view, tasks, impulses);
        if (impulses != nullptr) {
            const ContactMember alone{&instance, 0};
            take_pair_contacts(*impulses, {&alone, 1}, view.x, view.y, view.z);
        }
        timer.lap(stats.phases.collide_ms);
    }
    out.dead_left = frame.kill_boundary;
    return out;
}

}  // namespace mote::detail
