#pragma once
// The World's private state, shared by world.cpp and world_state.cpp.

#include <cstdint>
#include <memory>
#include <vector>

#include "mote/tasks.hpp"
#include "mote/thread_pool.hpp"
#include "mote/trace.hpp"
#include "mote/world.hpp"

#include "api_check.hpp"
#include "collision_group.hpp"
#include "emitter_instance.hpp"
#include "forces.hpp"
#include "volume_set.hpp"
#include "world_colliders.hpp"

namespace mote {

struct World::Impl {
    struct Slot {
        std::unique_ptr<detail::EmitterInstance> instance;
        std::uint32_t generation = 0;
    };

    WorldDesc desc;
    std::vector<Slot> slots;
    std::vector<std::uint32_t> free_slots;
    std::vector<std::uint32_t> order;  // live slots in creation order
    std::uint64_t next_ordinal = 0;
    double accumulator = 0.0;  // world time not yet consumed by fixed steps
    detail::ColliderSet colliders;
    detail::VolumeSet volumes;           // volume_set.cpp
    detail::ForceFieldSet force_fields;  // world_force_fields.cpp

    detail::EmitterInstance* find(EmitterId id) {
        if (id.generation == 0 || id.index >= slots.size()) return nullptr;
        Slot& slot = slots[id.index];
        return slot.generation == id.generation ? slot.instance.get() : nullptr;
    }
    const detail::EmitterInstance* find(EmitterId id) const { return const_cast<Impl*>(this)->find(id); }

    detail::EmitterInstance& get(EmitterId id, const char* what) {
        detail::EmitterInstance* instance = find(id);
        MOTE_CHECK(instance != nullptr, what);
        return *instance;
    }
    const detail::EmitterInstance& get(EmitterId id, const char* what) const {
        return const_cast<Impl*>(this)->get(id, what);
    }

    template <typename F>
    void for_each(F&& f) {
        for (std::uint32_t index : order) f(*slots[index].instance);
    }

    SerialTaskSystem serial;
    std::unique_ptr<ThreadPool> pool;  // the world's own, when the host gives no TaskSystem

    TaskSystem& tasks() {
        if (desc.tasks != nullptr) return *desc.tasks;
        return pool != nullptr ? static_cast<TaskSystem&>(*pool) : serial;
    }

    void configure_threads() {
        const std::uint32_t wanted = desc.threads == 0 ? ThreadPool::hardware_threads() : desc.threads;
        if (desc.tasks != nullptr || wanted <= 1) {
            pool.reset();
        } else if (pool == nullptr || pool->worker_count() != wanted) {
            pool = std::make_unique<ThreadPool>(wanted);
        }
    }

    /// One physics update of every instance (world_update.cpp), the part
    /// `span` of the step.
    void update_all(float dt, detail::StepSpan span = {});
    /// The settings update_all gives the instances (tracing aside).
    detail::UpdateSettings update_settings(detail::StepSpan span = {});
    /// detail::play, then prewarm when it started from stopped (Playback::prewarm).
    void play(detail::EmitterInstance& instance);
    /// What update_all schedules: one instance, or a collision group.
    struct Job {
        detail::EmitterInstance* instance = nullptr;
        detail::CollisionGroup* group = nullptr;
        std::uint64_t particles = 0;
    };
    /// After the jobs of an update: the sub-emitters' children (sub_emitter_phase.cpp).
    void sub_emitter_phase();
    /// A destroyed instance leaves every parent's links.
    void forget_child(EmitterId child);
    std::vector<Job> large, small;                                // scratch of update_all
    void schedule();                                              ///< fills large and small
    std::vector<std::unique_ptr<detail::CollisionGroup>> groups;  // by first use; scratch, kept for its memory
    detail::CollisionGroup& group(std::uint32_t id);

    // The trace (world_trace.cpp): the host's recorder while tracing, else null.
    TraceRecorder* trace = nullptr;
    using Clock = TraceRecorder::Clock;
    /// The clock reads of one traced update_all.
    struct UpdateTimes {
        Clock::time_point start, scheduled, jobs_start, jobs_end, end;
        bool jobs = false;  // the small jobs ran
    };
    /// The update's slices, its jobs' and their emitters', from the marks.
    void record_update(const UpdateTimes& times);
    void record_slice(TraceKind kind, Clock::time_point start, Clock::time_point end);
};

}  // namespace mote
