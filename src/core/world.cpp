#include "mote/world.hpp"

#include <algorithm>
#include <cmath>

#include "mote/tasks.hpp"

#include "api_check.hpp"
#include "emitter_instance.hpp"
#include "state_hash.hpp"
#include "world_impl.hpp"

namespace mote {

using detail::EmitterInstance;

std::string_view to_string(UpdateMode mode) {
    switch (mode) {
        case UpdateMode::engine_par: return "engine_par";
        case UpdateMode::fixed_update: return "fixed_update";
        case UpdateMode::fixed_time_step: return "fixed_time_step";
    }
    return "?";
}

std::string_view to_string(BoundsMethod method) {
    switch (method) {
        case BoundsMethod::exact: return "exact";
        case BoundsMethod::max_distance: return "max_distance";
    }
    return "?";
}

std::string_view to_string(SolverKind kind) {
    switch (kind) {
        case SolverKind::reference: return "reference";
        case SolverKind::grid: return "grid";
    }
    return "?";
}

std::string_view to_string(CollisionScheme scheme) {
    switch (scheme) {
        case CollisionScheme::gauss_seidel: return "gauss_seidel";
        case CollisionScheme::jacobi: return "jacobi";
    }
    return "?";
}

std::string_view to_string(PlaybackState state) {
    switch (state) {
        case PlaybackState::stopped: return "stopped";
        case PlaybackState::playing: return "playing";
        case PlaybackState::paused: return "paused";
    }
    return "?";
}

World::World(const WorldDesc& desc) : impl_(std::make_unique<Impl>()) {
    const std::vector<Problem> problems = validate(desc);
    MOTE_CHECK(problems.empty(), "World: invalid WorldDesc (see validate(WorldDesc))");
    impl_->desc = desc;
    impl_->configure_threads();
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const WorldDesc& World::desc() const { return impl_->desc; }

std::vector<Problem> World::set_desc(const WorldDesc& desc) {
    std::vector<Problem> problems = validate(desc);
    if (!problems.empty()) return problems;
    const bool new_solver = desc.solver != impl_->desc.solver;
    impl_->desc = desc;
    impl_->configure_threads();
    if (new_solver) {
        impl_->for_each([&](EmitterInstance& instance) { instance.solver = detail::make_solver(desc.solver); });
    }
    return problems;
}

EmitterId World::create_emitter(std::shared_ptr<EmitterDesc> desc, const Transform& transform) {
    MOTE_CHECK(desc != nullptr, "World::create_emitter: null desc");
    Impl& w = *impl_;
    std::uint32_t index;
    if (!w.free_slots.empty()) {
        index = w.free_slots.back();
        w.free_slots.pop_back();
    } else {
        index = static_cast<std::uint32_t>(w.slots.size());
        w.slots.emplace_back();
    }
    Impl::Slot& slot = w.slots[index];
    slot.generation = slot.generation + 1 == 0 ? 1 : slot.generation + 1;
    slot.instance = std::make_unique<EmitterInstance>();
    EmitterInstance& instance = *slot.instance;
    instance.desc = std::move(desc);
    instance.ordinal = w.next_ordinal++;
    instance.transform = transform;
    instance.solver = detail::make_solver(w.desc.solver);
    detail::sync_desc(instance);
    detail::refresh_passive_stats(instance);
    w.order.push_back(index);
    return {index, slot.generation};
}

void World::destroy_emitter(EmitterId id) {
    Impl& w = *impl_;
    w.get(id, "World::destroy_emitter: invalid EmitterId");
    w.slots[id.index].instance.reset();
    w.free_slots.push_back(id.index);
    w.order.erase(std::find(w.order.begin(), w.order.end(), id.index));
    w.forget_child(id);
    // Bump now so a stale handle stays invalid even before the slot is reused.
    Impl::Slot& slot = w.slots[id.index];
    slot.generation = slot.generation + 1 == 0 ? 1 : slot.generation + 1;
}

bool World::is_valid(EmitterId id) const { return impl_->find(id) != nullptr; }

std::vector<EmitterId> World::emitters() const {
    std::vector<EmitterId> ids;
    ids.reserve(impl_->order.size());
    for (std::uint32_t index : impl_->order) ids.push_back({index, impl_->slots[index].generation});
    return ids;
}

std::shared_ptr<EmitterDesc> World::emitter_desc(EmitterId id) const {
    return impl_->get(id, "World::emitter_desc: invalid EmitterId").desc;
}

void World::set_emitter_desc(EmitterId id, std::shared_ptr<EmitterDesc> desc) {
    MOTE_CHECK(desc != nullptr, "World::set_emitter_desc: null desc");
    EmitterInstance& instance = impl_->get(id, "World::set_emitter_desc: invalid EmitterId");
    instance.desc = std::move(desc);
    detail::sync_desc(instance);
}

std::span<const Problem> World::emitter_problems(EmitterId id) const {
    return impl_->get(id, "World::emitter_problems: invalid EmitterId").problems;
}

void World::set_transform(EmitterId id, const Transform& transform) {
    MOTE_CHECK(std::isfinite(transform.position.x) && std::isfinite(transform.position.y) &&
                   std::isfinite(transform.position.z),
               "World::set_transform: position must be finite");
    EmitterInstance& instance = impl_->get(id, "World::set_transform: invalid EmitterId");
    instance.transform = {transform.position, glm::normalize(transform.orientation)};
    detail::refresh_passive_stats(instance);
}

void World::set_velocity(EmitterId id, vec3 velocity) {
    MOTE_CHECK(std::isfinite(velocity.x) && std::isfinite(velocity.y) && std::isfinite(velocity.z),
               "World::set_velocity: velocity must be finite");
    EmitterInstance& instance = impl_->get(id, "World::set_velocity: invalid EmitterId");
    instance.velocity = velocity;
    detail::refresh_passive_stats(instance);
}

Transform World::transform(EmitterId id) const {
    return impl_->get(id, "World::transform: invalid EmitterId").transform;
}
vec3 World::velocity(EmitterId id) const { return impl_->get(id, "World::velocity: invalid EmitterId").velocity; }

void World::play(EmitterId id) { impl_->play(impl_->get(id, "World::play: invalid EmitterId")); }
void World::pause(EmitterId id) { detail::pause(impl_->get(id, "World::pause: invalid EmitterId")); }
void World::stop(EmitterId id) { detail::stop(impl_->get(id, "World::stop: invalid EmitterId")); }
void World::restart(EmitterId id) {
    EmitterInstance& instance = impl_->get(id, "World::restart: invalid EmitterId");
    detail::stop(instance);
    impl_->play(instance);
}
PlaybackState World::state(EmitterId id) const { return impl_->get(id, "World::state: invalid EmitterId").state; }

void World::play() {
    impl_->for_each([this](EmitterInstance& instance) {
        if (instance.state == PlaybackState::paused ||
            (instance.state == PlaybackState::stopped && instance.desc->playback.start_on_play)) {
            impl_->play(instance);
        }
    });
}

void World::pause() {
    impl_->for_each([](EmitterInstance& instance) { detail::pause(instance); });
}

void World::stop() {
    impl_->for_each([](EmitterInstance& instance) { detail::stop(instance); });
    impl_->accumulator = 0.0;
}

StepResult World::step(float dt) {
    MOTE_CHECK(std::isfinite(dt) && dt >= 0.0f, "World::step: dt must be finite and >= 0");
    Impl& w = *impl_;
    const bool traced = w.trace != nullptr;
    Impl::Clock::time_point started;
    if (traced) started = Impl::Clock::now();
    w.for_each([](EmitterInstance& instance) {
        EmitterStats& s = instance.stats;
        s.spawned = s.killed = s.updates = 0;
        s.dropped_time = 0.0;
        s.phases = {};
    });
    for (std::uint32_t index : w.order) w.slots[index].instance->events.begin_step({index, w.slots[index].generation});

    StepResult result;
    if (w.desc.update_mode == UpdateMode::engine_par) {
        if (dt > 0.0f) {
            w.update_all(dt);
            result.updates = 1;
            result.simulated_time = dt;
        }
    } else {
        const double fixed = w.desc.fixed_dt;
        w.accumulator += dt;
        std::uint32_t steps = 0;
        while (w.accumulator >= fixed && steps < w.desc.max_substeps) {
            w.accumulator -= fixed;
            ++steps;
        }
        if (w.accumulator >= fixed) {  // over the cap: drop the whole steps left, keep the fraction
            const double dropped = std::floor(w.accumulator / fixed) * fixed;
            w.accumulator -= dropped;
            result.dropped_time = dropped;
        }
        result.simulated_time = steps * fixed;
        if (w.desc.update_mode == UpdateMode::fixed_update) {
            if (steps > 0) {
                w.update_all(static_cast<float>(steps * fixed));
                result.updates = 1;
            }
        } else {
            // Kinematic colliders move over the frame: each fixed step takes its share.
            for (std::uint32_t s = 0; s < steps; ++s) {
                w.update_all(w.desc.fixed_dt, {float(s) / float(steps), float(s + 1) / float(steps)});
            }
            result.updates = steps;
        }
    }
    // A frame too short for a fixed step leaves the colliders' motion to the next one.
    if (result.updates > 0) {
        Impl::Clock::time_point synced;
        if (traced) synced = Impl::Clock::now();
        w.colliders.end_step();
        w.volumes.end_step();
        w.force_fields.end_step();
        if (traced) w.record_slice(TraceKind::colliders, synced, Impl::Clock::now());
    }
    w.for_each([](EmitterInstance& instance) { detail::refresh_passive_stats(instance); });
    if (traced) {
        w.record_slice(TraceKind::step, started, Impl::Clock::now());
        w.trace->count_step();
    }
    return result;
}

const EmitterStats& World::stats(EmitterId id) const { return impl_->get(id, "World::stats: invalid EmitterId").stats; }

ParticleView World::particles(EmitterId id) const {
    const EmitterInstance& instance = impl_->get(id, "World::particles: invalid EmitterId");
    const detail::ParticlePool& pool = instance.pool;
    const std::size_t n = pool.size;
    const EmitterDesc& d = instance.has_active ? instance.active : *instance.desc;
    ParticleView view;
    view.x = {pool.x.data(), n}, view.y = {pool.y.data(), n}, view.z = {pool.z.data(), n};
    view.vx = {pool.vx.data(), n}, view.vy = {pool.vy.data(), n}, view.vz = {pool.vz.data(), n};
    view.birth_time = {pool.birth_time.data(), n};
    view.id = {pool.id.data(), n};
    view.lifetime = {
        pool.lifetime.stored ? std::span<const float>{pool.lifetime.data.data(), n} : std::span<const float>{},
        detail::constant_lifetime(d)};
    view.radius = {pool.radius.stored ? std::span<const float>{pool.radius.data.data(), n} : std::span<const float>{},
                   detail::constant_radius(d)};
    if (pool.rotation.stored) view.rotation = {{pool.rotation.data.data(), n}, 0.0f};
    if (pool.scale.stored) view.scale = {{pool.scale.data.data(), n}, 1.0f};
    if (pool.color.stored) view.color = {pool.color.data.data(), n};
    view.time = instance.clock;
    view.space = d.space.space;
    view.transform = instance.transform;
    return view;
}

std::uint64_t World::state_hash() const {
    const Impl& w = *impl_;
    detail::StateHasher h;
    h.add(w.accumulator);
    h.add(static_cast<std::uint64_t>(w.order.size()));
    for (std::uint32_t index : w.order) detail::hash_instance(h, *w.slots[index].instance);
    return h.value();
}

}  // namespace mote
