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

void World::Impl::update_all(float dt, detail::StepSpan span) {
    TaskSystem& all = tasks();
    detail::UpdateSettings settings{desc.bounds_method,
                                    desc.restitution_threshold,
                                    desc.max_depenetration_speed,
                                    desc.collision_iterations,
                                    desc.collision_substeps,
                                    desc.max_collision_substeps,
                                    desc.collision_scheme,
                                    &all,
                                    colliders.empty() ? nullptr : &colliders,
                                    span};
    settings.volumes = volumes.empty() ? nullptr : &volumes;
    large.clear();
    small.clear();
    for_each([&](detail::EmitterInstance& instance) {
        if (instance.state != PlaybackState::playing) return;
        (instance.pool.size >= kShareFrom || all.worker_count() == 1 ? large : small).push_back(&instance);
    });
    if (small.size() == 1 && small.front()->pool.size >= kShareAloneFrom) {
        large.push_back(small.front());
        small.clear();
    }
    for (detail::EmitterInstance* instance : large) detail::update_emitter(*instance, dt, settings);
    if (small.empty()) return;
    detail::EmitterInstance* const* each = small.data();
    all.for_each_range(static_cast<std::uint32_t>(small.size()), [&, each](std::uint32_t range, std::uint32_t) {
        SerialTaskSystem alone;
        detail::UpdateSettings own = settings;
        own.tasks = &alone;
        detail::update_emitter(*each[range], dt, own);
    });
}

}  // namespace mote
