// Gameplay events: the rules of the `events` block, the step's records and
// the passes of an update that make them (event_log.hpp). Every pass here
// walks the particles in pool order on the update's own thread, and the
// contacts' per-range hits are taken in range order, so the records are the
// same whatever the thread count.

#include "event_log.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mote/world.hpp"

#include "emitter_instance.hpp"
#include "solvers/pool_reorder.hpp"
#include "update_frame.hpp"
#include "world_impl.hpp"

namespace mote {

std::string_view to_string(DeathCause cause) {
    switch (cause) {
        case DeathCause::age: return "age";
        case DeathCause::boundary: return "boundary";
        case DeathCause::kill_volume: return "kill_volume";
    }
    return "?";
}

std::string_view to_string(TriggerChange change) {
    switch (change) {
        case TriggerChange::enter: return "enter";
        case TriggerChange::leave: return "leave";
    }
    return "?";
}

EmitterEvents World::events(EmitterId id) const {
    const detail::EventLog& log = impl_->get(id, "World::events: invalid EmitterId").events;
    return {log.hits, log.deaths, log.triggers, log.hits_dropped, log.deaths_dropped, log.triggers_dropped};
}

}  // namespace mote

namespace mote::detail {

void check_events(Checker& c, const EventSettings& e) {
    if (c.finite("events.hit_impulse_threshold", e.hit_impulse_threshold)) {
        c.non_negative("events.hit_impulse_threshold", e.hit_impulse_threshold);
    }
    if (e.capacity < 1 || e.capacity > kMaxEventCapacity) {
        c.fail("events.capacity", "must be in [1, " + std::to_string(kMaxEventCapacity) + "]",
               std::to_string(e.capacity));
    }
}

void EventLog::begin_step(EmitterId id) {
    self = id;
    hits.clear(), deaths.clear(), triggers.clear();
    hits_dropped = deaths_dropped = triggers_dropped = 0;
    hits_from = deaths_from = 0;
}

void EventLog::clear() { begin_step(self); }

namespace {

vec3 world_point(const EventLog& log, vec3 p) { return log.local ? log.frame.position + log.frame.orientation * p : p; }
vec3 world_direction(const EventLog& log, vec3 v) { return log.local ? log.frame.orientation * v : v; }

// A list grows once to its whole capacity, when it first needs room: a
// count creeping up step by step would otherwise allocate at each new peak.
template <class Event>
void keep(std::vector<Event>& list, std::uint32_t& dropped, std::uint32_t capacity, const Event& e) {
    if (list.size() < capacity) {
        if (list.size() == list.capacity()) list.reserve(capacity);
        list.push_back(e);
    } else {
        ++dropped;
    }
}

}  // namespace

void EventLog::add(HitEvent e) {
    e.position = world_point(*this, e.position), e.normal = world_direction(*this, e.normal);
    e.time = time, e.emitter = self;
    keep(hits, hits_dropped, settings.capacity, e);
}

void EventLog::add(DeathEvent e) {
    e.position = world_point(*this, e.position), e.velocity = world_direction(*this, e.velocity);
    e.time = time, e.emitter = self;
    keep(deaths, deaths_dropped, settings.capacity, e);
}

void EventLog::add(TriggerEvent e) {
    e.position = world_point(*this, e.position);
    e.time = time, e.emitter = self;
    keep(triggers, triggers_dropped, settings.capacity, e);
}

namespace {

// The block the update records by: the desc's, with the kinds the links
// read switched on and room for one update's worth of them past the host's
// capacity (the records of earlier updates past it left in trim_to_host).
EventSettings with_needs(const EmitterDesc& d, const SubEmitterNeeds& needs) {
    EventSettings s = d.events;
    if (!needs.any()) return s;
    s.deaths |= needs.deaths;
    s.hits |= needs.hits;
    s.contacts |= needs.hits;
    const std::uint32_t update = std::min(d.spawning.max_particles, kMaxEventCapacity);
    s.capacity = d.events.capacity + update;
    return s;
}

// Keeps the first `capacity` records; the rest count as dropped.
template <class Event>
void cut(std::vector<Event>& list, std::uint32_t& dropped, std::uint32_t capacity) {
    if (list.size() <= capacity) return;
    dropped += static_cast<std::uint32_t>(list.size() - capacity);
    list.resize(capacity);
}

template <class T>
void fit(std::vector<T>& v, std::uint32_t capacity) {
    if (v.size() < capacity) v.resize(capacity);
}

// Where the particles begin the update, for the volumes: NaN for those born
// in it, which come from nowhere (born inside a trigger, they enter it).
void keep_starts(EventLog& log, const ParticlePool& pool, std::uint32_t born_from) {
    constexpr float nan = std::numeric_limits<float>::quiet_NaN();
    for (std::vector<float>* column : {&log.sx, &log.sy, &log.sz}) fit(*column, pool.capacity());
    const std::vector<float>* from[3] = {&pool.x, &pool.y, &pool.z};
    std::vector<float>* to[3] = {&log.sx, &log.sy, &log.sz};
    for (int a = 0; a < 3; ++a) {
        std::copy_n(from[a]->data(), born_from, to[a]->data());
        std::fill(to[a]->data() + born_from, to[a]->data() + pool.size, nan);
    }
}

}  // namespace

void begin_update_events(EmitterInstance& instance, const UpdateFrame& frame, const UpdateSettings& settings,
                         std::uint32_t born_from) {
    EventLog& log = instance.events;
    const EmitterDesc& d = instance.active;
    const ParticlePool& pool = instance.pool;
    log.host = d.events;
    log.settings = with_needs(d, log.needs);
    log.local = d.space.space == SimulationSpace::local;
    log.frame = instance.transform;
    log.time = frame.t1;
    log.now = static_cast<float>(frame.t1);
    log.ages = frame.ages;
    log.lifetime = column_ref(instance.pool.lifetime, constant_lifetime(d));

    log.volumes.clear();
    log.watches_triggers = false;
    if (settings.volumes != nullptr && !settings.volumes->empty()) {
        place_volumes(*settings.volumes, d.events.volume_mask, log.local, instance.transform, settings.span,
                      log.volumes);
        // Unreported triggers need no pass.
        std::erase_if(log.volumes,
                      [&](const PlacedVolume& v) { return v.kind == VolumeKind::trigger && !d.events.triggers; });
        for (const PlacedVolume& v : log.volumes) log.watches_triggers |= v.kind == VolumeKind::trigger;
        if (!log.volumes.empty()) keep_starts(log, pool, std::min(born_from, pool.size));
    }

    const EventSettings& s = log.settings;
    log.contact_threshold = s.contacts && frame.inter ? s.hit_impulse_threshold : -1.0f;
    log.pair_impulses.threshold = {&log.contact_threshold, 1};
    log.pair_impulses.member = nullptr;
    log.pair_impulses.room = s.capacity;

    log.pending_on = s.hits && frame.inter && !instance.placed.empty();
    instance.world_contacts.pending = nullptr;
    if (log.pending_on) {
        fit(log.pending, pool.capacity());
        std::fill_n(log.pending.data(), pool.size, PendingHit{});
        instance.world_contacts.pending = log.pending.data();
        instance.world_contacts.hit_threshold = d.events.hit_impulse_threshold;
    }
}

void trim_to_host(EventLog& log) {
    const EventSettings& host = log.host;
    if (!log.needs.any()) return;
    // The update's hits of a kind the host did not ask for leave, the rest keep their order.
    const auto unasked = [&](const HitEvent& e) { return e.collider.generation != 0 ? !host.hits : !host.contacts; };
    const auto first = log.hits.begin() + std::min<std::ptrdiff_t>(log.hits_from, std::ssize(log.hits));
    log.hits.erase(std::remove_if(first, log.hits.end(), unasked), log.hits.end());
    if (!host.hits && !host.contacts) log.hits_dropped = 0;
    if (!host.deaths) log.deaths.clear(), log.deaths_dropped = 0;
    cut(log.hits, log.hits_dropped, host.capacity);
    cut(log.deaths, log.deaths_dropped, host.capacity);
    cut(log.triggers, log.triggers_dropped, host.capacity);
    log.hits_from = static_cast<std::uint32_t>(log.hits.size());
    log.deaths_from = static_cast<std::uint32_t>(log.deaths.size());
}

const HitRecording* hit_recording(EmitterInstance& instance, HitRecording& storage) {
    const EventLog& log = instance.events;
    if (!log.settings.hits) return nullptr;
    storage.threshold = log.settings.hit_impulse_threshold;
    storage.inv_mass = column_ref(instance.pool.inv_mass, constant_inv_mass(instance.active));
    const auto kept = static_cast<std::uint32_t>(log.hits.size());
    storage.room = log.settings.capacity > kept ? log.settings.capacity - kept : 0;
    storage.reserve = std::min(log.settings.capacity, kWorldContactRange);
    storage.ranges = &instance.events.range_hits;
    return &storage;
}

void take_free_hits(EmitterInstance& instance) {
    EventLog& log = instance.events;
    if (!log.settings.hits) return;
    for (const RangeHits& range : log.range_hits) {
        for (const HitEvent& e : range.kept) log.add(e);
        log.hits_dropped += range.count - static_cast<std::uint32_t>(range.kept.size());
    }
}

void take_pending_hits(EmitterInstance& instance) {
    EventLog& log = instance.events;
    if (!log.pending_on) return;
    const ParticlePool& pool = instance.pool;
    for (std::uint32_t i = 0; i < pool.size; ++i) {
        const PendingHit& p = log.pending[i];
        if (!(p.impulse > 0.0f)) continue;
        HitEvent e;
        e.position = p.position;
        e.normal = p.normal;
        e.normal_speed = p.normal_speed;
        e.impulse = p.impulse;
        e.particle = pool.id[i];
        e.collider = p.collider;
        log.add(e);
    }
    instance.world_contacts.pending = nullptr;
}

PairImpulseLog* contact_recording(EmitterInstance& instance) {
    EventLog& log = instance.events;
    return log.contact_threshold >= 0.0f ? &log.pair_impulses : nullptr;
}

void take_pair_contacts(const PairImpulseLog& impulses, std::span<const ContactMember> members, const float* x,
                        const float* y, const float* z) {
    const auto side = [&](std::uint32_t i) { return impulses.member != nullptr ? impulses.member[i] : 0u; };
    for (std::uint32_t layer = 0; layer < impulses.used; ++layer) {
        const PairImpulseLog::Layer& l = impulses.layers[layer];
        for (const PairImpulse& r : l.kept) {
            const ContactMember& ma = members[side(r.a)];
            const ContactMember& mb = members[side(r.b)];
            const std::uint32_t id_a = ma.instance->pool.id[r.a - ma.offset];
            const std::uint32_t id_b = mb.instance->pool.id[r.b - mb.offset];
            HitEvent e;
            e.normal_speed = r.normal_speed;
            e.impulse = r.impulse;
            if (r.sides & kForA) {
                e.position = {x[r.a], y[r.a], z[r.a]};
                e.normal = {r.nx, r.ny, r.nz};
                e.particle = id_a;
                e.other_emitter = mb.instance->events.self;
                e.other_particle = id_b;
                ma.instance->events.add(e);
            }
            if (r.sides & kForB) {
                e.position = {x[r.b], y[r.b], z[r.b]};
                e.normal = {-r.nx, -r.ny, -r.nz};
                e.particle = id_b;
                e.other_emitter = ma.instance->events.self;
                e.other_particle = id_a;
                mb.instance->events.add(e);
            }
        }
        for (std::size_t m = 0; m < members.size() && m < l.dropped.size(); ++m) {
            members[m].instance->events.hits_dropped += l.dropped[m];
        }
    }
}

void move_with_particles(EventLog& log, ScratchColumns& scratch) {
    if (log.volumes.empty()) return;
    std::size_t free = 0;
    for (std::vector<float>* column : {&log.sx, &log.sy, &log.sz}) {
        while (scratch.floats[free] != nullptr) ++free;  // three slots are left for these
        scratch.floats[free] = column;
    }
}

namespace {

vec3 start_of(const EventLog& log, std::uint32_t i) { return {log.sx[i], log.sy[i], log.sz[i]}; }

// The triggers a particle that dies now leaves: those it was in at the start.
void leave_on_death(EventLog& log, std::uint32_t i, vec3 position, std::uint32_t id) {
    if (!log.watches_triggers) return;
    const vec3 a = start_of(log, i);
    if (std::isnan(a.x)) return;
    for (const PlacedVolume& v : log.volumes) {
        if (v.kind != VolumeKind::trigger || !v.contains(a, false)) continue;
        log.add(TriggerEvent{position, 0.0, {}, id, v.id, TriggerChange::leave});
    }
}

DeathEvent death_of(const ParticlePool& pool, std::uint32_t i, vec3 position, DeathCause cause) {
    DeathEvent e;
    e.position = position;
    e.velocity = {pool.vx[i], pool.vy[i], pool.vz[i]};
    e.particle = pool.id[i];
    e.cause = cause;
    return e;
}

bool meets(const Aabb& box, vec3 a, vec3 b) {
    const vec3 lo = glm::min(a, b), hi = glm::max(a, b);
    return glm::all(glm::lessThanEqual(lo, box.max)) && glm::all(glm::greaterThanEqual(hi, box.min));
}

// A kill volume the particle's centre ends in or went through: where its
// path entered it (where it ends, if it began inside).
bool killed_by(const PlacedVolume& v, vec3 a, vec3 b, vec3& where) {
    const bool came = !std::isnan(a.x) && !v.contains(a, false);
    if (came && v.crossed(a, b, where)) return true;
    where = b;
    return v.contains(b, true);
}

// The crossings of one live particle with the triggers, in their order.
void cross_triggers(EventLog& log, vec3 a, vec3 b, std::uint32_t id) {
    const bool born = std::isnan(a.x);
    for (const PlacedVolume& v : log.volumes) {
        if (v.kind != VolumeKind::trigger || !meets(v.bounds, born ? b : a, b)) continue;
        const bool was = !born && v.contains(a, false), now = v.contains(b, true);
        vec3 entry;
        if (!was && (now || (!born && v.crossed(a, b, entry)))) {
            log.add(TriggerEvent{now ? b : entry, 0.0, {}, id, v.id, TriggerChange::enter});
        }
        if (!now && (was || (!born && v.crossed(a, b, entry)))) {
            log.add(TriggerEvent{b, 0.0, {}, id, v.id, TriggerChange::leave});
        }
    }
}

}  // namespace

void volume_phase(EmitterInstance& instance, MotionOutcome& motion, bool flags_valid) {
    EventLog& log = instance.events;
    if (log.volumes.empty()) return;
    ParticlePool& pool = instance.pool;
    std::uint8_t* dead = instance.dead.data();
    if (!flags_valid) std::fill_n(dead, pool.size, std::uint8_t{0});
    for (std::uint32_t i = 0; i < pool.size; ++i) {
        if (dead[i] != 0) continue;
        const vec3 a = start_of(log, i), b{pool.x[i], pool.y[i], pool.z[i]};
        const vec3 from = std::isnan(a.x) ? b : a;
        bool killed = false;
        for (const PlacedVolume& v : log.volumes) {
            vec3 where;
            if (v.kind != VolumeKind::kill || !meets(v.bounds, from, b) || !killed_by(v, a, b, where)) continue;
            dead[i] = kDeathRecorded;
            motion.dead_left = true;
            if (log.settings.deaths) {
                DeathEvent e = death_of(pool, i, where, DeathCause::kill_volume);
                e.volume = v.id;
                log.add(e);
            }
            leave_on_death(log, i, where, pool.id[i]);
            killed = true;
            break;
        }
        if (!killed && log.watches_triggers) cross_triggers(log, a, b, pool.id[i]);
    }
}

void before_removal(EmitterInstance& instance) {
    EventLog& log = instance.events;
    const bool deaths = log.settings.deaths;
    if (!deaths && !log.watches_triggers && !log.pending_on) return;
    const ParticlePool& pool = instance.pool;
    const std::uint8_t* dead = instance.dead.data();
    std::uint32_t write = 0;
    for (std::uint32_t i = 0; i < pool.size; ++i) {
        const std::uint8_t flag = dead[i];
        if (log.pending_on) {
            log.pending[write] = log.pending[i];
            write += flag == 0 ? 1u : 0u;
        }
        if (flag == 0 || flag == kDeathRecorded) continue;
        // The fused pass and predict flag the expired first; the rest of the
        // dead left a kill boundary.
        const bool expired = log.ages && !(log.now - pool.birth_time[i] < log.lifetime[i]);
        const vec3 position{pool.x[i], pool.y[i], pool.z[i]};
        if (deaths) log.add(death_of(pool, i, position, expired ? DeathCause::age : DeathCause::boundary));
        leave_on_death(log, i, position, pool.id[i]);
    }
}

}  // namespace mote::detail
