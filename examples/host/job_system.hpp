#pragma once
// The host's own job system, standing in for a game engine's: worker threads
// that sleep until a batch of jobs arrives, the main thread helping. Mote
// asks for its parallel work through mote::TaskSystem, so the engine never
// starts a thread of its own (docs/embedding.md, "Threads").

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mote/tasks.hpp>
#include <mutex>
#include <thread>
#include <vector>

namespace host {

class JobSystem final : public mote::TaskSystem {
public:
    /// `threads` counts the calling thread: 1 runs every job inline.
    explicit JobSystem(std::uint32_t threads);
    ~JobSystem() override;
    JobSystem(const JobSystem&) = delete;
    JobSystem& operator=(const JobSystem&) = delete;

    std::uint32_t worker_count() const override { return static_cast<std::uint32_t>(workers_.size()) + 1; }
    /// Every range runs once; the calling thread takes ranges too and returns
    /// when all are done, rethrowing the first exception a range threw.
    void run(std::uint32_t range_count, RangeTask task, void* context) override;

private:
    struct Batch {
        RangeTask task = nullptr;
        void* context = nullptr;
        std::uint32_t count = 0;
        std::uint32_t next = 0;     // the next range to hand out (under mutex_)
        std::uint32_t running = 0;  // threads inside the batch (under mutex_)
        std::exception_ptr error;
    };

    void worker_loop(std::uint32_t worker);
    void work_on(Batch& batch, std::uint32_t worker, std::unique_lock<std::mutex>& lock);

    std::mutex mutex_;
    std::condition_variable wake_;      // a batch arrived, or quit
    std::condition_variable finished_;  // a thread left the batch
    Batch* batch_ = nullptr;
    std::uint64_t generation_ = 0;
    bool quit_ = false;
    std::vector<std::thread> workers_;
};

}  // namespace host
