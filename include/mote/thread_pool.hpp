#pragma once
/// The default TaskSystem: a fixed set of worker threads that, with the
/// calling thread, take ranges from a shared counter until all are done.
/// A host with its own job system implements TaskSystem instead.

#include <cstdint>
#include <memory>

#include "mote/tasks.hpp"

namespace mote {

class ThreadPool final : public TaskSystem {
public:
    /// `threads` counts the calling thread: 1 runs everything inline.
    explicit ThreadPool(std::uint32_t threads);
    ~ThreadPool() override;
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    std::uint32_t worker_count() const override;
    void run(std::uint32_t range_count, RangeTask task, void* context) override;

    /// Threads this machine runs at once (at least 1).
    static std::uint32_t hardware_threads();

private:
    struct Shared;
    std::unique_ptr<Shared> shared_;
};

}  // namespace mote
