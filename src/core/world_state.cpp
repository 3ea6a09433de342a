// Capture and restore of a world's whole state (see mote/world_state.hpp).

#include <algorithm>
#include <string>

#include "mote/validate_state.hpp"
#include "mote/world.hpp"

#include "emitter_instance.hpp"
#include "world_impl.hpp"

namespace mote {
namespace {

template <typename T>
std::vector<T> live(const std::vector<T>& column, std::uint32_t n) {
    return {column.begin(), column.begin() + n};
}

OptionalFloats live(const detail::OptionalColumn& column, std::uint32_t n) {
    return {column.stored, column.stored ? live(column.data, n) : std::vector<float>{}};
}

OptionalUints live(const detail::OptionalUintColumn& column, std::uint32_t n) {
    return {column.stored, column.stored ? live(column.data, n) : std::vector<std::uint32_t>{}};
}

// The sub-emitter counts: whole numbers in the file, exact floats in the pool.
OptionalUints live_counts(const detail::OptionalColumn& column, std::uint32_t n) {
    OptionalUints out{column.stored, {}};
    if (column.stored) {
        out.values.reserve(n);
        for (std::uint32_t i = 0; i < n; ++i) out.values.push_back(static_cast<std::uint32_t>(column.data[i]));
    }
    return out;
}

void load_counts(detail::OptionalColumn& column, const OptionalUints& from, std::uint32_t capacity) {
    column.stored = from.stored;
    column.data.clear();
    if (!from.stored) return;
    column.data.reserve(capacity);
    for (std::uint32_t v : from.values) column.data.push_back(static_cast<float>(v));
    column.data.resize(capacity);
}

// A world's links by position in creation order, to put back on the
// instances a restore makes in the same order (links are the host's wiring,
// like the colliders' descs, not part of the state).
struct PositionalLink {
    std::size_t parent = 0, child = 0;
    SubEmitterDesc settings;
};

std::vector<PositionalLink> positional_links(const World& world) {
    std::vector<PositionalLink> out;
    const std::vector<EmitterId> ids = world.emitters();
    for (std::size_t p = 0; p < ids.size(); ++p) {
        for (const SubEmitterLink& link : world.sub_emitters(ids[p])) {
            const auto c = std::find(ids.begin(), ids.end(), link.child);
            if (c != ids.end()) out.push_back({p, static_cast<std::size_t>(c - ids.begin()), link.settings});
        }
    }
    return out;
}

void relink(World& world, const std::vector<PositionalLink>& links) {
    const std::vector<EmitterId> ids = world.emitters();
    std::vector<std::vector<SubEmitterLink>> by_parent(ids.size());
    for (const PositionalLink& l : links) by_parent[l.parent].push_back({ids[l.child], l.settings});
    for (std::size_t p = 0; p < ids.size(); ++p) {
        if (!by_parent[p].empty()) world.set_sub_emitters(ids[p], std::move(by_parent[p]));
    }
}

template <typename Column, typename Values>
void load(Column& column, const Values& from, std::uint32_t capacity) {
    column.stored = from.stored;
    column.data = from.stored ? from.values : decltype(from.values){};
    if (from.stored) column.data.resize(capacity);
}

}  // namespace

WorldState World::capture_state() const {
    const Impl& w = *impl_;
    WorldState state;
    state.accumulator = w.accumulator;
    state.next_ordinal = w.next_ordinal;
    for (std::uint32_t index : w.order) {
        const detail::EmitterInstance& i = *w.slots[index].instance;
        const detail::ParticlePool& pool = i.pool;
        const std::uint32_t n = pool.size;
        EmitterState e;
        e.desc = i.desc;
        e.active = i.active;
        e.has_active = i.has_active;
        e.ordinal = i.ordinal;
        e.stream_key = i.stream_key;
        e.state = i.state;
        e.clock = i.clock;
        e.flow_carry = i.flow_carry;
        e.next_spawn = i.next_spawn;
        e.distance_carry = i.distance_carry;
        e.last_position = i.last_position;
        e.has_last_position = i.has_last_position;
        e.total_spawned = i.stats.total_spawned;
        e.transform = i.transform;
        e.velocity = i.velocity;
        e.particles = {live(pool.x, n),          live(pool.y, n),      live(pool.z, n),
                       live(pool.vx, n),         live(pool.vy, n),     live(pool.vz, n),
                       live(pool.birth_time, n), live(pool.id, n),     live(pool.lifetime, n),
                       live(pool.inv_mass, n),   live(pool.radius, n), live(pool.restitution, n)};
        e.particles.rotation = live(pool.rotation, n);
        e.particles.angular_velocity = live(pool.angular_velocity, n);
        e.particles.size = live(pool.scale, n);
        e.particles.color = live(pool.color, n);
        e.particles.sub_spawned = live_counts(pool.sub_spawned, n);
        state.emitters.push_back(std::move(e));
    }
    for (std::uint32_t index : w.colliders.order) {
        const detail::ColliderSlot& slot = w.colliders.slots[index];
        state.colliders.push_back({slot.from, slot.to});
    }
    return state;
}

std::vector<Problem> World::restore_state(const WorldState& state, std::vector<EmitterId>* ids) {
    // The same rules as `mote validate`: what passes them restores and runs.
    std::vector<Problem> problems = validate(state);
    Impl& w = *impl_;
    // The poses are the world's colliders', in order: another set of colliders
    // would take poses that are not theirs.
    if (const std::size_t live = w.colliders.order.size(); !state.colliders.empty() && state.colliders.size() != live) {
        problems.push_back({"colliders", "must hold one pose per world collider (" + std::to_string(live) + ")",
                            std::to_string(state.colliders.size()) + " poses"});
    }
    if (!problems.empty()) return problems;

    std::vector<PositionalLink> links = positional_links(*this);
    const bool same_instances = state.emitters.size() == w.order.size();
    for (EmitterId id : emitters()) destroy_emitter(id);
    if (ids != nullptr) ids->clear();
    for (const EmitterState& e : state.emitters) {
        const EmitterId id = create_emitter(e.desc, e.transform);
        detail::EmitterInstance& i = *w.slots[id.index].instance;
        i.active = e.active;
        i.has_active = e.has_active;
        i.problems.clear();
        i.ordinal = e.ordinal;
        i.stream_key = e.stream_key;
        i.state = e.state;
        i.clock = e.clock;
        i.flow_carry = e.flow_carry;
        i.next_spawn = e.next_spawn;
        i.distance_carry = e.distance_carry;
        i.last_position = e.last_position;
        i.has_last_position = e.has_last_position;
        i.spawn_mesh = detail::build_mesh_table(i.active.instantiation.shape);  // for the active desc, not `desc`
        i.stats.total_spawned = e.total_spawned;
        i.velocity = e.velocity;
        const ParticleState& p = e.particles;
        detail::ParticlePool& pool = i.pool;
        const auto n = static_cast<std::uint32_t>(p.x.size());
        const std::uint32_t capacity = std::max<std::uint32_t>(n, 1);
        pool.x = p.x, pool.y = p.y, pool.z = p.z, pool.vx = p.vx, pool.vy = p.vy, pool.vz = p.vz;
        pool.birth_time = p.birth_time;
        pool.id = p.id;
        for (auto* column : {&pool.x, &pool.y, &pool.z, &pool.vx, &pool.vy, &pool.vz, &pool.birth_time}) {
            column->resize(capacity);
        }
        pool.id.resize(capacity);
        load(pool.lifetime, p.lifetime, capacity);
        load(pool.inv_mass, p.inv_mass, capacity);
        load(pool.radius, p.radius, capacity);
        load(pool.restitution, p.restitution, capacity);
        load(pool.rotation, p.rotation, capacity);
        load(pool.angular_velocity, p.angular_velocity, capacity);
        load(pool.scale, p.size, capacity);
        load(pool.color, p.color, capacity);
        load_counts(pool.sub_spawned, p.sub_spawned, capacity);
        pool.size = n;
        i.dead.assign(capacity, 0);
        detail::refresh_passive_stats(i);
        if (ids != nullptr) ids->push_back(id);
    }
    for (std::size_t k = 0; k < state.colliders.size(); ++k) {
        detail::ColliderSlot& slot = w.colliders.slots[w.colliders.order[k]];
        slot.to = state.colliders[k].to;
        slot.from = slot.desc.kinematic ? state.colliders[k].from : slot.to;  // a static one never moves over a step
    }
    if (same_instances) relink(*this, links);
    w.accumulator = state.accumulator;
    w.next_ordinal = state.next_ordinal;
    return problems;
}

}  // namespace mote
