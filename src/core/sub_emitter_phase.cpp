// The sub-emitter pass (mote/sub_emitter.hpp): after every emitter of an
// update has moved, one serial walk spawns the children of the update's
// events, parents in creation order, each parent's links in their order and
// each link's events in their recorded order. Every draw is keyed by the
// parent's stream, the link, the parent particle and the event, never by a
// counter carried between events, so the children are the same for any
// thread count and after a snapshot's restore.
//
// Children go through the child's own spawn_particles (its shape, velocity,
// lifetime, mass and radius apply) and are then moved so that the child's
// shape is centred on the parent particle. They are born at the end of the
// update, with the child's clock, and move from the next update on.

#include <algorithm>
#include <bit>
#include <cmath>

#include "emitter_spawn.hpp"
#include "initial_columns.hpp"
#include "random.hpp"
#include "world_impl.hpp"

namespace mote {
namespace {

using detail::EmitterInstance;

constexpr std::uint32_t kNoIndex = 0xffff'ffffu;

// Salts of the two draws of an event (random_keyed's `salt`): per link and trigger.
std::uint64_t salt_of(std::size_t link, SubEmitterTrigger trigger) {
    return 0x5EB0'0000ull + link * 8 + static_cast<std::uint64_t>(trigger);
}

// One parent particle's event, in world space.
struct ParentEvent {
    vec3 position{0.0f};
    vec3 velocity{0.0f};
    std::uint32_t particle = 0;      // its id
    std::uint64_t ordinal = 0;       // separates a particle's repeated events (collisions)
    std::uint32_t index = kNoIndex;  // where it is in the parent's pool, if it is still there
};

vec3 to_world(const EmitterInstance& e, vec3 p) {
    return e.active.space.space == SimulationSpace::local ? e.transform.position + e.transform.orientation * p : p;
}
vec3 direction_to_world(const EmitterInstance& e, vec3 v) {
    return e.active.space.space == SimulationSpace::local ? e.transform.orientation * v : v;
}

// How many children the event makes: the probability, the count in its
// range, the parent's cap and the child's room.
std::uint32_t children_of(const EmitterInstance& parent, const EmitterInstance& child, std::size_t k,
                          const SubEmitterDesc& s, const ParentEvent& e) {
    const std::uint64_t salt = salt_of(k, s.trigger);
    const std::uint64_t key = parent.stream_key;
    // u < 1 always: a probability of 1 always spawns, 0 never.
    if (!(detail::random_keyed(key, salt, e.particle, e.ordinal * 2) < s.probability)) return 0;
    std::uint32_t count = s.count_min;
    if (s.count_max > s.count_min) {
        const float u = detail::random_keyed(key, salt, e.particle, e.ordinal * 2 + 1);
        const std::uint32_t span = s.count_max - s.count_min + 1;
        count += std::min(span - 1, static_cast<std::uint32_t>(u * static_cast<float>(span)));
    }
    if (s.max_per_parent > 0) {
        const detail::OptionalColumn& made = parent.pool.sub_spawned;
        const auto before = made.stored && e.index != kNoIndex ? static_cast<std::uint32_t>(made.data[e.index]) : 0u;
        count = std::min(count, s.max_per_parent - std::min(s.max_per_parent, before));
    }
    const std::uint32_t cap = child.active.spawning.max_particles;
    return std::min(count, cap - std::min(cap, child.pool.size));
}

// The parent's colour, size and angle, where its desc stores them and the
// particle is still in its pool (births and collisions: a dead particle's
// columns left with it, so death events give position and velocity only).
void inherit_columns(const EmitterInstance& parent, EmitterInstance& child, const SubEmitterDesc& s,
                     const ParentEvent& e, std::uint32_t first) {
    if (e.index == kNoIndex || !(s.inherit_color || s.inherit_size || s.inherit_rotation)) return;
    const detail::ParticlePool& from = parent.pool;
    detail::InheritedValues values;
    values.has_rotation = s.inherit_rotation && from.rotation.stored;
    values.has_size = s.inherit_size && from.scale.stored;
    values.has_color = s.inherit_color && from.color.stored;
    if (values.has_rotation) values.rotation = from.rotation.data[e.index];
    if (values.has_size) values.size = from.scale.data[e.index];
    if (values.has_color) values.color = from.color.data[e.index];
    if (!(values.has_rotation || values.has_size || values.has_color)) return;
    for (std::uint32_t i = first; i < child.pool.size; ++i) detail::set_initial_columns(child, i, values);
}

void spawn_children(EmitterInstance& parent, EmitterInstance& child, std::size_t k, const SubEmitterDesc& s,
                    const ParentEvent& e) {
    const std::uint32_t count = children_of(parent, child, k, s, e);
    if (count == 0) return;
    detail::ParticlePool& pool = child.pool;
    const std::uint32_t first = pool.size;
    detail::spawn_particles(child, count, static_cast<float>(child.clock));
    // The child's shape sits around its emitter: move it onto the parent particle.
    const bool local = child.active.space.space == SimulationSpace::local;
    const quat to_local = glm::inverse(child.transform.orientation);
    vec3 shift = e.position - child.transform.position;
    vec3 push = s.inherit_velocity * e.velocity;
    if (local) shift = to_local * shift, push = to_local * push;
    for (std::uint32_t i = first; i < pool.size; ++i) {
        pool.x[i] += shift.x, pool.y[i] += shift.y, pool.z[i] += shift.z;
        pool.vx[i] += push.x, pool.vy[i] += push.y, pool.vz[i] += push.z;
    }
    inherit_columns(parent, child, s, e, first);
    child.stats.spawned += count;
    child.stats.total_spawned += count;
    detail::OptionalColumn& made = parent.pool.sub_spawned;
    if (made.stored && e.index != kNoIndex) made.data[e.index] += static_cast<float>(count);
}

// The particles born since the parent's last pass, in spawn order: their
// ids are the spawn indices [birth_mark, next_spawn), wherever a solver's
// sort put them. Those that died in the update they were born in are gone.
void birth_events(EmitterInstance& parent, std::size_t k, const SubEmitterDesc& s, EmitterInstance& child) {
    const std::uint64_t window = parent.next_spawn - parent.birth_mark;
    if (window == 0) return;
    const detail::ParticlePool& pool = parent.pool;
    std::vector<std::uint32_t>& at = parent.sub.births;
    at.assign(window, kNoIndex);  // at most one update's spawns: kept memory when warm
    const auto mark = static_cast<std::uint32_t>(parent.birth_mark);
    for (std::uint32_t i = 0; i < pool.size; ++i) {
        const std::uint32_t offset = pool.id[i] - mark;  // wraps with the ids
        if (offset < window) at[offset] = i;
    }
    for (std::uint32_t i : at) {
        if (i == kNoIndex) continue;
        ParentEvent e;
        e.position = to_world(parent, {pool.x[i], pool.y[i], pool.z[i]});
        e.velocity = direction_to_world(parent, {pool.vx[i], pool.vy[i], pool.vz[i]});
        e.particle = pool.id[i];
        e.index = i;
        spawn_children(parent, child, k, s, e);
    }
}

void death_events(EmitterInstance& parent, std::size_t k, const SubEmitterDesc& s, EmitterInstance& child) {
    const detail::EventLog& log = parent.events;
    for (std::size_t d = log.deaths_from; d < log.deaths.size(); ++d) {
        const DeathEvent& death = log.deaths[d];
        spawn_children(parent, child, k, s, {death.position, death.velocity, death.particle, 0, kNoIndex});
    }
}

// Where each parent particle is, by id, for the hits (which name the
// particle, not its place): sorted pairs, looked up by bisection.
void index_ids(EmitterInstance& parent) {
    auto& ids = parent.sub.ids;
    ids.clear();
    for (std::uint32_t i = 0; i < parent.pool.size; ++i) ids.emplace_back(parent.pool.id[i], i);
    std::sort(ids.begin(), ids.end());
}

std::uint32_t index_of(const EmitterInstance& parent, std::uint32_t id) {
    const auto& ids = parent.sub.ids;
    const auto it = std::lower_bound(ids.begin(), ids.end(), std::make_pair(id, 0u));
    return it != ids.end() && it->first == id ? it->second : kNoIndex;
}

// Collider hits and pair contacts. A particle may hit again and again: the
// event's ordinal (the update's time and the record's place in it) keeps
// each one's draws apart.
void hit_events(EmitterInstance& parent, std::size_t k, const SubEmitterDesc& s, EmitterInstance& child) {
    const detail::EventLog& log = parent.events;
    const detail::ParticlePool& pool = parent.pool;
    for (std::size_t h = log.hits_from; h < log.hits.size(); ++h) {
        const HitEvent& hit = log.hits[h];
        ParentEvent e;
        e.position = hit.position;
        e.particle = hit.particle;
        e.ordinal = detail::mix64(std::bit_cast<std::uint64_t>(hit.time)) ^ (h - log.hits_from);
        e.index = index_of(parent, hit.particle);
        if (e.index != kNoIndex) {
            const std::uint32_t i = e.index;
            e.velocity = direction_to_world(parent, {pool.vx[i], pool.vy[i], pool.vz[i]});
        }
        spawn_children(parent, child, k, s, e);
    }
}

void run_links(World::Impl& w, EmitterInstance& parent) {
    if (parent.birth_mark > parent.next_spawn) parent.birth_mark = parent.next_spawn;  // stopped since
    bool indexed = false;
    for (std::size_t k = 0; k < parent.links.size(); ++k) {
        const SubEmitterLink& link = parent.links[k];
        EmitterInstance* child = w.find(link.child);
        // A child feeds on its parents only while it plays: stopped or paused, it would not move them.
        if (child == nullptr || child->state != PlaybackState::playing || !child->has_active) continue;
        switch (link.settings.trigger) {
            case SubEmitterTrigger::birth: birth_events(parent, k, link.settings, *child); break;
            case SubEmitterTrigger::death: death_events(parent, k, link.settings, *child); break;
            case SubEmitterTrigger::collision:
                if (parent.events.hits.size() > parent.events.hits_from && !indexed) index_ids(parent), indexed = true;
                hit_events(parent, k, link.settings, *child);
                break;
        }
    }
    parent.birth_mark = parent.next_spawn;
}

}  // namespace

void World::Impl::sub_emitter_phase() {
    for (std::uint32_t index : order) {
        EmitterInstance& parent = *slots[index].instance;
        if (parent.links.empty()) continue;
        run_links(*this, parent);
        detail::trim_to_host(parent.events);
    }
}

void World::Impl::forget_child(EmitterId child) {
    for_each([&](EmitterInstance& parent) {
        const auto gone = std::erase_if(parent.links, [&](const SubEmitterLink& l) { return l.child == child; });
        if (gone != 0) detail::apply_links(parent);
    });
}

}  // namespace mote
