// Workers wait for a job by spinning briefly, then sleeping on a condition
// variable. A world update issues hundreds of short parallel jobs (27 colours
// per collision pass, per substep), and waking a sleeping thread costs tens of
// microseconds, so a worker that has just finished spins on the job counter
// for a while first. A job is a range count and a function; every thread (the
// caller included) claims the next range from an atomic counter, so uneven
// ranges balance themselves. Which thread runs a range never changes a result:
// callers write per-range outputs and combine them in range order.
// An exception a range throws (std::bad_alloc when memory runs out) is kept,
// the ranges not yet started are skipped, and run() rethrows it once every
// thread is done with the job: a worker never ends the process with it.

#include "mote/thread_pool.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define MOTE_PAUSE() _mm_pause()
#else
#define MOTE_PAUSE() std::this_thread::yield()
#endif

namespace mote {
namespace {

constexpr int kSpins = 20000;  // about 100 microseconds of pause instructions

// One spin of a wait. Every 64th gives the core away: with more threads than
// cores (a busy machine, or a pool larger than it), a spinning thread would
// otherwise hold the core that the thread it waits for needs to run.
inline void spin_once(int spin) {
    if ((spin & 63) == 63) {
        std::this_thread::yield();
    } else {
        MOTE_PAUSE();
    }
}

}  // namespace

struct ThreadPool::Shared {
    std::mutex mutex;
    std::condition_variable wake;
    std::condition_variable done;
    std::vector<std::thread> threads;
    std::atomic<bool> stopping{false};
    std::atomic<std::uint64_t> job{0};  // incremented per job; workers run each job once

    RangeTask task = nullptr;
    void* context = nullptr;
    std::uint32_t range_count = 0;
    std::atomic<std::uint32_t> next_range{0};
    std::atomic<std::uint32_t> workers_busy{0};
    std::mutex error_mutex;
    std::exception_ptr error;  // the job's first exception, rethrown by run()

    void work(std::uint32_t worker) {
        for (;;) {
            const std::uint32_t range = next_range.fetch_add(1, std::memory_order_relaxed);
            if (range >= range_count) return;
            try {
                task(context, range, worker);
            } catch (...) {
                std::lock_guard lock(error_mutex);
                if (!error) error = std::current_exception();
                next_range.store(range_count, std::memory_order_relaxed);  // no range starts after it
            }
        }
    }

    void worker_loop(std::uint32_t worker) {
        std::uint64_t seen = 0;
        for (;;) {
            std::uint64_t current = job.load(std::memory_order_acquire);
            for (int spin = 0; current == seen && spin < kSpins && !stopping.load(std::memory_order_relaxed); ++spin) {
                spin_once(spin);
                current = job.load(std::memory_order_acquire);
            }
            if (current == seen) {
                std::unique_lock lock(mutex);
                wake.wait(lock, [&] { return stopping.load() || job.load() != seen; });
                current = job.load(std::memory_order_acquire);
            }
            if (stopping.load()) return;
            seen = current;
            work(worker);
            if (workers_busy.fetch_sub(1, std::memory_order_acq_rel) == 1) {
                std::lock_guard lock(mutex);
                done.notify_one();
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
        shared_->stopping.store(true);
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
        std::lock_guard lock(s.mutex);  // orders the job's fields before the workers see the new job number
        s.task = task;
        s.context = context;
        s.range_count = range_count;
        s.next_range.store(0, std::memory_order_relaxed);
        s.workers_busy.store(static_cast<std::uint32_t>(s.threads.size()), std::memory_order_relaxed);
        s.job.fetch_add(1, std::memory_order_release);
    }
    s.wake.notify_all();
    s.work(0);
    for (int spin = 0; s.workers_busy.load(std::memory_order_acquire) != 0 && spin < kSpins; ++spin) spin_once(spin);
    if (s.workers_busy.load(std::memory_order_acquire) != 0) {
        std::unique_lock lock(s.mutex);
        s.done.wait(lock, [&] { return s.workers_busy.load() == 0; });
    }
    if (s.error) std::rethrow_exception(std::exchange(s.error, nullptr));
}

std::uint32_t ThreadPool::hardware_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

}  // namespace mote
