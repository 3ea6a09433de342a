#include "solvers/pool_reorder.hpp"

#include <algorithm>

#include "mote/tasks.hpp"

#include "refill.hpp"

namespace mote::detail {
namespace {

constexpr std::uint32_t kRange = 16384;  // particles per parallel range: fixed, whatever the thread count

template <typename T>
void gather(std::vector<T>& column, std::vector<T>& scratch, std::span<const std::uint32_t> source, TaskSystem& tasks) {
    const auto n = static_cast<std::uint32_t>(source.size());
    if (scratch.size() < column.size()) scratch.resize(column.size());
    const std::uint32_t ranges = (n + kRange - 1) / kRange;
    tasks.for_each_range(ranges, [&](std::uint32_t range, std::uint32_t) {
        const std::uint32_t begin = range * kRange, end = std::min(n, begin + kRange);
        const T* __restrict from = column.data();
        T* __restrict to = scratch.data();
        for (std::uint32_t k = begin; k < end; ++k) to[k] = from[source[k]];
    });
    column.swap(scratch);
}

}  // namespace

void PoolReorder::permute(PoolColumns& c, std::span<const std::uint32_t> source, TaskSystem& tasks) {
    ParticlePool& pool = c.pool;
    for (auto* column : {&pool.x, &pool.y, &pool.z, &pool.vx, &pool.vy, &pool.vz, &pool.birth_time}) {
        gather(*column, floats_, source, tasks);
    }
    gather(pool.id, ids_, source, tasks);
    for (auto* column : {&pool.lifetime, &pool.inv_mass, &pool.radius, &pool.restitution, &pool.sub_spawned}) {
        if (column->stored) gather(column->data, floats_, source, tasks);
    }
    for (std::vector<float>* column : c.scratch.floats) {
        if (column != nullptr) gather(*column, floats_, source, tasks);
    }
    gather(c.dead, bytes_, source, tasks);
    pool.size = static_cast<std::uint32_t>(source.size());
}

std::uint32_t PoolReorder::remove_dead(PoolColumns& c, TaskSystem& tasks) {
    const std::uint32_t n = c.pool.size;
    const std::uint32_t ranges = (n + kRange - 1) / kRange;
    refill(range_live_, ranges + 1, 0);
    const std::uint8_t* dead = c.dead.data();
    tasks.for_each_range(ranges, [&](std::uint32_t range, std::uint32_t) {
        const std::uint32_t begin = range * kRange, end = std::min(n, begin + kRange);
        std::uint32_t live = 0;
        for (std::uint32_t i = begin; i < end; ++i) live += dead[i] == 0 ? 1u : 0u;
        range_live_[range + 1] = live;
    });
    for (std::uint32_t r = 0; r < ranges; ++r) range_live_[r + 1] += range_live_[r];
    const std::uint32_t live = range_live_[ranges];
    if (live == n) return 0;
    source_.resize(live);
    tasks.for_each_range(ranges, [&](std::uint32_t range, std::uint32_t) {
        const std::uint32_t begin = range * kRange, end = std::min(n, begin + kRange);
        std::uint32_t out = range_live_[range];
        for (std::uint32_t i = begin; i < end; ++i) {
            if (dead[i] == 0) source_[out++] = i;
        }
    });
    permute(c, source_, tasks);
    return n - live;
}

}  // namespace mote::detail
