#pragma once
// Moving particles within an emitter's pool: every column, stored or scratch,
// permuted by one list of source indices, in fixed parallel ranges. The grid
// solver sorts the pool by cell with it (dropping the dead on the way), and the
// update removes the dead with it, keeping the order of the living.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "particle_pool.hpp"

namespace mote {
class TaskSystem;
}

namespace mote::detail {

/// The columns of one emitter besides the pool's own that move with its particles.
struct ScratchColumns {
    // Fixed arrays, not vectors: a step names its columns without the heap.
    std::array<std::vector<float>*, 6> floats{};  ///< unused slots null
};

/// An emitter's particles, with every column that moves with them.
struct PoolColumns {
    ParticlePool& pool;
    std::vector<std::uint8_t>& dead;  ///< per particle, non-zero: dead
    ScratchColumns scratch;
};

class PoolReorder {
public:
    /// Makes particle k the one that was at source[k], for k < source.size(),
    /// in every column; the pool's size becomes source.size().
    void permute(PoolColumns& columns, std::span<const std::uint32_t> source, TaskSystem& tasks);

    /// Removes the particles flagged dead, keeping the order of the rest.
    /// Returns how many were removed.
    std::uint32_t remove_dead(PoolColumns& columns, TaskSystem& tasks);

private:
    std::vector<float> floats_;
    std::vector<std::uint32_t> ids_;
    std::vector<std::uint8_t> bytes_;
    std::vector<std::uint32_t> source_;
    std::vector<std::uint32_t> range_live_;
};

}  // namespace mote::detail
