#include "lattice.hpp"

#include <memory>
#include <random>

namespace mote::bench {

Placement lattice(std::uint32_t n, std::uint32_t columns, float spacing, vec3 origin, float jitter,
                  std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<float> wobble(-jitter, jitter);
    Placement p;
    p.positions.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t ix = i % columns, iz = (i / columns) % columns, iy = i / (columns * columns);
        p.positions.push_back(origin + spacing * (vec3{float(ix), float(iy), float(iz)} + 0.5f) +
                              vec3{wobble(rng), wobble(rng), wobble(rng)});
    }
    return p;
}

Placement cloud(std::uint32_t n, vec3 lo, vec3 hi, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<float> x(lo.x, hi.x), y(lo.y, hi.y), z(lo.z, hi.z);
    Placement p;
    p.positions.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) p.positions.push_back({x(rng), y(rng), z(rng)});
    return p;
}

EmitterDesc sphere_pile_desc(std::uint32_t n, float r, float restitution, vec3 box_min, vec3 box_max) {
    EmitterDesc d;
    d.spawning.mode = SpawnMode::single;
    d.spawning.count = 0;
    d.spawning.max_particles = n;
    d.instantiation.lifetime.mode = Lifetime::Mode::infinite;
    d.physics.collider.type = ColliderType::sphere;
    d.physics.collider.radius = FloatValue::fixed(r);
    d.physics.collider.restitution = FloatValue::fixed(restitution);
    d.physics.collider.inter_collisions = true;
    d.physics.boundary.type = BoundaryType::box;
    d.physics.boundary.restitution = restitution;
    d.physics.boundary.box_min = box_min;
    d.physics.boundary.box_max = box_max;
    return d;
}

EmitterId place(World& world, const EmitterDesc& desc, const Placement& placement) {
    world.create_emitter(std::make_shared<EmitterDesc>(desc));
    WorldState state = world.capture_state();
    EmitterState& e = state.emitters.back();
    e.state = PlaybackState::playing;
    const auto n = static_cast<std::uint32_t>(placement.positions.size());
    ParticleState& s = e.particles;
    s = {};
    for (auto* column : {&s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz, &s.birth_time}) column->reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        const vec3 q = placement.positions[i];
        const vec3 v = placement.velocities.empty() ? vec3{0.0f} : placement.velocities[i];
        s.x.push_back(q.x), s.y.push_back(q.y), s.z.push_back(q.z);
        s.vx.push_back(v.x), s.vy.push_back(v.y), s.vz.push_back(v.z);
        s.birth_time.push_back(0.0f);
        s.id.push_back(i);
    }
    e.next_spawn = n;
    std::vector<EmitterId> ids;
    world.restore_state(state, &ids);
    return ids.back();
}

}  // namespace mote::bench
