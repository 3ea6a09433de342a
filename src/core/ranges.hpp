#pragma once
// Fixed ranges of particles over the task system: the same ranges for any
// number of threads, each writing its own result, combined by the caller in
// range order, so that passes give the same bits on 1 thread and on N.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "mote/tasks.hpp"

#include "refill.hpp"

namespace mote::detail {

/// Calls fn(begin, end, outs[r]) for ranges r of `size` particles out of n;
/// `outs` is refilled with one default Out per range (its memory kept).
template <std::uint32_t Size, class Out, class Fn>
void run_ranges(std::uint32_t n, TaskSystem& tasks, std::vector<Out>& outs, Fn&& fn) {
    const std::uint32_t ranges = (n + Size - 1) / Size;
    refill(outs, ranges, Out{});
    Out* results = outs.data();
    tasks.for_each_range(ranges, [&, results](std::uint32_t r, std::uint32_t) {
        fn(r * Size, std::min(n, (r + 1) * Size), results[r]);
    });
}

}  // namespace mote::detail
