#include "job_system.hpp"

namespace host {

JobSystem::JobSystem(std::uint32_t threads) {
    for (std::uint32_t w = 1; w < threads; ++w) workers_.emplace_back([this, w] { worker_loop(w); });
}

JobSystem::~JobSystem() {
    {
        std::lock_guard lock(mutex_);
        quit_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
}

void JobSystem::run(std::uint32_t range_count, RangeTask task, void* context) {
    if (range_count == 0) return;
    Batch batch{task, context, range_count};
    std::unique_lock lock(mutex_);
    batch_ = &batch;
    ++generation_;
    wake_.notify_all();
    work_on(batch, 0, lock);
    // The batch lives on this stack: wait until no worker is still inside it.
    finished_.wait(lock, [&] { return batch.running == 0; });
    batch_ = nullptr;
    lock.unlock();
    if (batch.error) std::rethrow_exception(batch.error);
}

// Ranges are handed out one at a time under the lock: Mote's ranges are
// coarse (a few per thread), so the lock is taken a handful of times a step.
void JobSystem::work_on(Batch& batch, std::uint32_t worker, std::unique_lock<std::mutex>& lock) {
    ++batch.running;
    while (batch.next < batch.count) {
        const std::uint32_t range = batch.next++;
        lock.unlock();
        std::exception_ptr error;
        try {
            batch.task(batch.context, range, worker);
        } catch (...) {
            error = std::current_exception();
        }
        lock.lock();
        if (error && !batch.error) batch.error = error;
    }
    --batch.running;
    finished_.notify_all();
}

void JobSystem::worker_loop(std::uint32_t worker) {
    std::uint64_t seen = 0;
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return quit_ || (batch_ != nullptr && generation_ != seen); });
        if (quit_) return;
        seen = generation_;
        work_on(*batch_, worker, lock);
    }
}

}  // namespace host
