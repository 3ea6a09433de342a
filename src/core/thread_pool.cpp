// Workers sleep on a condition variable between jobs. A job is a range count
// and a function; every thread (the caller included) claims the next range
// from an atomic counter, so uneven ranges balance themselves. Which thread
// runs a range never changes a result: callers write per-range outputs and
// combine them in range order.

#include "mote/thread_pool.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace mote {

struct ThreadPool::Shared {
    std::mutex mutex;
    std::condition_variable wake;
    std::condition_variable done;
    std::vector<std::thread> threads;
    bool stopping = false;
    std::uint64_t job = 0;  // incremented per job; workers run each job once

    RangeTask task = nullptr;
    void* context = nullptr;
    std::uint32_t range_count = 0;
    std::atomic<std::uint32_t> next_range{0};
    std::uint32_t workers_busy = 0;

    void work(std::uint32_t worker) {
        for (;;) {
            const std::uint32_t range = next_range.fetch_add(1, std::memory_order_relaxed);
            if (range >= range_count) return;
            task(context, range, worker);
        }
    }

    void worker_loop(std::uint32_t worker) {
        std::uint64_t seen = 0;
        for (;;) {
            {
                std::unique_lock lock(mutex);
                wake.wait(lock, [&] { return stopping || job != seen; });
                if (stopping) return;
                seen = job;
            }
            work(worker);
            {
                std::lock_guard lock(mutex);
                if (--workers_busy == 0) done.notify_one();
            }
        }
    }
};

ThreadPool::ThreadPool(std::uint32_t threads) : shared_(std::make_unique<Shared>()) {
    const std::uint32_t helpers = std::max<std::uint32_t>(threads, 1) - 1;
    for (std::uint32_t w = 0; w < helpers; ++w) {
        shared_->threads.emplace_back([s = shared_.get(), w] { s->worker_loop(w + 1); });
    }
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard lock(shared_->mutex);
        shared_->stopping = true;
    }
    shared_->wake.notify_all();
    for (std::thread& t : shared_->threads) t.join();
}

std::uint32_t ThreadPool::worker_count() const { return static_cast<std::uint32_t>(shared_->threads.size()) + 1; }

void ThreadPool::run(std::uint32_t range_count, RangeTask task, void* context) {
    Shared& s = *shared_;
    if (range_count == 0) return;
    if (s.threads.empty() || range_count == 1) {
        for (std::uint32_t r = 0; r < range_count; ++r) task(context, r, 0);
        return;
    }
    {
        std::lock_guard lock(s.mutex);
        s.task = task;
        s.context = context;
        s.range_count = range_count;
        s.next_range.store(0, std::memory_order_relaxed);
        s.workers_busy = static_cast<std::uint32_t>(s.threads.size());
        ++s.job;
    }
    s.wake.notify_all();
    s.work(0);
    std::unique_lock lock(s.mutex);
    s.done.wait(lock, [&] { return s.workers_busy == 0; });
}

std::uint32_t ThreadPool::hardware_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

}  // namespace mote
