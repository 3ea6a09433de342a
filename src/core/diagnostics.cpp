#include "mote/diagnostics.hpp"

#include <algorithm>
#include <vector>

#include "mote/tasks.hpp"

#include "emitter_instance.hpp"
#include "solvers/solver.hpp"
#include "world_impl.hpp"

namespace mote {
namespace {

// The instance's particles as the solvers see them, read only.
struct ReadOnlyView {
    std::vector<std::uint8_t> alive_flags;
    detail::CollisionParticles view;
};

ReadOnlyView collision_view(const detail::EmitterInstance& i) {
    const detail::ParticlePool& pool = i.pool;
    const EmitterDesc& d = i.active;
    ReadOnlyView r;
    r.alive_flags.assign(pool.size, 0);
    detail::CollisionParticles& c = r.view;
    c.count = pool.size;
    // The solvers take mutable pointers; find_contacts only reads them.
    c.x = const_cast<float*>(pool.x.data()), c.y = const_cast<float*>(pool.y.data()),
    c.z = const_cast<float*>(pool.z.data());
    c.vx = const_cast<float*>(pool.vx.data()), c.vy = const_cast<float*>(pool.vy.data()),
    c.vz = const_cast<float*>(pool.vz.data());
    c.radius = detail::column_ref(pool.radius, detail::constant_radius(d));
    c.inv_mass = detail::column_ref(pool.inv_mass, detail::constant_inv_mass(d));
    c.restitution = detail::column_ref(pool.restitution, detail::constant_restitution(d));
    c.dead = r.alive_flags.data();
    // Cells from the radii the particles have (a restored state or a live edit
    // may hold radii outside the desc's range).
    c.max_radius = c.radius.constant;
    if (c.radius.data != nullptr) {
        c.max_radius = 0.0f;
        for (std::uint32_t k = 0; k < pool.size; ++k) c.max_radius = std::max(c.max_radius, c.radius.data[k]);
    }
    c.contact_margin = 0.0f;
    return r;
}

}  // namespace

ContactStats contact_stats(const World& world, EmitterId id) {
    const detail::EmitterInstance& instance = world.impl_for_diagnostics().get(id, "contact_stats: invalid EmitterId");
    ContactStats stats;
    if (instance.active.physics.collider.type != ColliderType::sphere) return stats;
    ReadOnlyView r = collision_view(instance);
    std::vector<detail::Contact> contacts;
    SerialTaskSystem serial;
    detail::make_solver(SolverKind::grid)->find_contacts(r.view, contacts, serial);
    double sum = 0.0, worst = 0.0;
    const detail::CollisionParticles& p = r.view;
    for (const detail::Contact& c : contacts) {
        const double ra = p.radius[c.a], rb = p.radius[c.b];
        const double dx = double(p.x[c.a]) - p.x[c.b], dy = double(p.y[c.a]) - p.y[c.b],
                     dz = double(p.z[c.a]) - p.z[c.b];
        const double overlap = (ra + rb - std::sqrt(dx * dx + dy * dy + dz * dz)) / (0.5 * (ra + rb));
        sum += overlap;
        worst = std::max(worst, overlap);
    }
    stats.touching_pairs = contacts.size();
    stats.mean_overlap = contacts.empty() ? 0.0 : sum / double(contacts.size());
    stats.max_overlap = worst;
    return stats;
}

EnergyStats energy_stats(const World& world, EmitterId id) {
    const detail::EmitterInstance& instance = world.impl_for_diagnostics().get(id, "energy_stats: invalid EmitterId");
    const EmitterDesc& d = instance.active;
    const detail::ParticlePool& pool = instance.pool;
    const detail::ColumnRef inv_mass = detail::column_ref(pool.inv_mass, detail::constant_inv_mass(d));
    const bool gravity =
        d.physics.forces.mode == ForceMode::gravity || d.physics.forces.mode == ForceMode::gravity_and_wind;
    const double g = gravity ? d.physics.forces.gravity : 0.0;
    const ParticleView view = world.particles(id);
    EnergyStats e;
    for (std::uint32_t i = 0; i < pool.size; ++i) {
        const double m = d.physics.collider.type == ColliderType::none ? 1.0 : 1.0 / inv_mass[i];
        const double v2 =
            double(pool.vx[i]) * pool.vx[i] + double(pool.vy[i]) * pool.vy[i] + double(pool.vz[i]) * pool.vz[i];
        e.kinetic += 0.5 * m * v2;
        e.potential += m * g * view.world_position(i).y;
    }
    return e;
}

}  // namespace mote
