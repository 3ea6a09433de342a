#pragma once
/// The host owns the threads. Mote asks for its parallel work through this
/// small interface (as Box2D v3's world takes enqueue/finish callbacks), so a
/// game engine can run it on its own job system.
///
/// Work is always cut into the same fixed ranges whatever the number of
/// workers, and results are combined in range order, so the bits of a
/// simulation never depend on how many threads ran it.

#include <cstdint>

namespace mote {

class TaskSystem {
public:
    /// Runs task(context, range, worker) once for every range in [0, range_count)
    /// and returns when all have finished. `worker` is in [0, worker_count()),
    /// and no two ranges running at once share it. Ranges may run on any
    /// thread in any order. Called only from the thread that called
    /// World::step, never from inside a task. A task may throw (an allocation
    /// failure, std::bad_alloc): run() should wait for the other ranges and
    /// rethrow it on the calling thread, as ThreadPool does.
    using RangeTask = void (*)(void* context, std::uint32_t range, std::uint32_t worker);

    virtual ~TaskSystem() = default;
    virtual std::uint32_t worker_count() const = 0;
    virtual void run(std::uint32_t range_count, RangeTask task, void* context) = 0;

    /// Convenience: calls f(range, worker) for every range.
    template <typename F>
    void for_each_range(std::uint32_t range_count, F&& f) {
        run(
            range_count, [](void* c, std::uint32_t r, std::uint32_t w) { (*static_cast<F*>(c))(r, w); },
            static_cast<void*>(&f));
    }
};

/// Runs every range on the calling thread, in order.
class SerialTaskSystem final : public TaskSystem {
public:
    std::uint32_t worker_count() const override { return 1; }
    void run(std::uint32_t range_count, RangeTask task, void* context) override {
        for (std::uint32_t r = 0; r < range_count; ++r) task(context, r, 0);
    }
};

}  // namespace mote
