// One physics update of every instance, scheduled across the threads. An
// instance's update reads and writes only its own state, so instances may run
// in any order, on any thread, with the same bits:
//  - large emitters one after the other, each using every thread inside its
//    own passes (fixed ranges of particles, layers of the grid);
//  - then the small ones side by side, one instance per range, each on one
//    thread: a scene of many small effects keeps every thread busy without
//    paying for fork-joins inside effects of a few thousand particles. A
//    lone small effect of some thousands still shares its passes, since
//    nothing else would use the other threads.

#include "world_impl.hpp"

namespace mote {
namespace {

// Below this many particles an emitter's passes are too short to share...
constexpr std::uint32_t kShareFrom = 16384;
// ...unless it is the only small one, so that the other threads would idle.
constexpr std::uint32_t kShareAloneFrom = 4096;

}  // namespace

detail::CollisionGroup& World::Impl::group(std::uint32_t id) {
    for (const std::unique_ptr<detail::CollisionGroup>& g : groups) {
        if (g->id == id) return *g;
    }
    groups.push_back(std::make_unique<detail::CollisionGroup>());
    groups.back()->id = id;
    return *groups.back();
}

// The edits first: an instance's group is its valid desc's, as of this
// update. Then the jobs, sorted into the large (each across the threads) and
// the small (side by side).
void World::Impl::schedule() {
    const std::uint32_t workers = tasks().worker_count();
    large.clear();
    small.clear();
    for (const std::unique_ptr<detail::CollisionGroup>& g : groups) g->members.clear();
    // Every job goes to `small` first, then the large move out.
    std::vector<Job>& jobs = small;
    for_each([&](detail::EmitterInstance& instance) {
        if (instance.state != PlaybackState::playing) return;
        detail::sync_desc(instance);
        const std::uint32_t id = instance.has_active ? instance.active.physics.collider.collision_group : 0;
        if (id == 0) {
            jobs.push_back({&instance, nullptr, instance.pool.size});
            return;
        }
        detail::CollisionGroup& g = group(id);
        if (g.members.empty()) jobs.push_back({nullptr, &g, 0});
        g.members.push_back(&instance);
    });
    std::size_t kept = 0;
    for (Job job : jobs) {
        if (job.group != nullptr) job.particles = job.group->particles();
        if (job.particles >= kShareFrom || workers == 1) {
            large.push_back(job);
        } else {
            small[kept++] = job;
        }
    }
    small.resize(kept);
    if (small.size() == 1 && small.front().particles >= kShareAloneFrom) {
        large.push_back(small.front());
        small.clear();
    }
}

detail::UpdateSettings World::Impl::update_settings(detail::StepSpan span) {
    detail::UpdateSettings settings{desc.bounds_method,
                                    desc.restitution_threshold,
                                    desc.max_depenetration_speed,
                                    desc.collision_iterations,
                                    desc.collision_substeps,
                                    desc.max_collision_substeps,
                                    desc.collision_scheme,
                                    &tasks(),
                                    colliders.empty() ? nullptr : &colliders,
                                    span};
    settings.volumes = volumes.empty() ? nullptr : &volumes;
    settings.force_fields = force_fields.order.empty() ? nullptr : &force_fields;
    return settings;
}

// Prewarm runs the instance's own updates as the steps would (a member of a
// collision group alone, as its group is not playing yet), with the world's
// colliders and volumes where they stand.
void World::Impl::play(detail::EmitterInstance& instance) {
    const bool from_stop = instance.state == PlaybackState::stopped;
    detail::play(instance);
    if (!from_stop) return;
    detail::sync_desc(instance);
    if (instance.has_active && instance.active.playback.prewarm) detail::prewarm(instance, update_settings());
}

void World::Impl::update_all(float dt, detail::StepSpan span) {
    TaskSystem& all = tasks();
    const bool traced = trace != nullptr;
    UpdateTimes times;
    if (traced) times.start = Clock::now();
    detail::UpdateSettings settings = update_settings(span);
    settings.trace = traced;
    schedule();
    if (traced) times.scheduled = Clock::now();
    const SolverKind solver = desc.solver;
    const auto run = [dt, solver](const Job& job, const detail::UpdateSettings& s) {
        if (job.group == nullptr) {
            detail::update_emitter(*job.instance, dt, s);
            return;
        }
        detail::TraceSpan& mark = job.group->trace;
        if (s.trace) mark.start = Clock::now();
        detail::update_group(*job.group, dt, s, solver);
        if (s.trace) mark = {mark.start, Clock::now(), s.worker, true};
    };
    for (const Job& job : large) run(job, settings);
    if (!small.empty()) {
        if (traced) times.jobs_start = Clock::now();
        const Job* each = small.data();
        all.for_each_range(static_cast<std::uint32_t>(small.size()),
                           [&, each](std::uint32_t range, std::uint32_t worker) {
                               SerialTaskSystem alone;
                               detail::UpdateSettings own = settings;
                               own.tasks = &alone;
                               own.worker = worker;
                               run(each[range], own);
                           });
        if (traced) times.jobs_end = Clock::now(), times.jobs = true;
    }
    // Serial and in creation order, after every instance moved: the same children for any thread count.
    sub_emitter_phase();
    if (!traced) return;
    times.end = Clock::now();
    record_update(times);
}

}  // namespace mote
