#pragma once
// The broad phase of the grid solver: a uniform grid of cells at least one
// contact distance wide, stored as a hash of occupied cells so memory follows
// the particle count, not the space the particles wander through.
//
// Built each update by a counting sort of the particles by bucket (their cell
// wrapped into a table about the particle count's size), then by cell within each bucket, so a cell's particles are
// contiguous in `order`. Each occupied cell is a "run" of that order; runs of
// one bucket are contiguous, so a cell is found by scanning its bucket's runs.
// Runs are also grouped by colour: (cx mod 3, cy mod 3, cz mod 3). Two cells of
// one colour are at least three cells apart on some axis, so the particles a
// cell touches (itself and its 26 neighbours) never overlap those of another
// cell of its colour: a colour's cells can be processed by any number of
// threads in any order with the same result.

#include <array>
#include <cstdint>
#include <vector>

#include "solvers/solver.hpp"

namespace mote::detail {

class CellGrid {
public:
    static constexpr std::uint32_t kColours = 27;
    static constexpr int kAxisBits = 21;  // cell coordinates are clamped to +-2^20

    struct Run {
        std::uint64_t key;
        std::uint32_t begin;  // into order()
        std::uint32_t end;
    };

    /// Sorts the live particles of `p` into cells of `cell_size` (> 0).
    void build(const CollisionParticles& p, float cell_size, TaskSystem& tasks);

    /// Sorted position -> particle index; live particles only.
    const std::vector<std::uint32_t>& order() const { return order_; }
    const std::vector<Run>& runs() const { return runs_; }
    /// Runs of colour c: colour_runs()[colour_begin(c) .. colour_begin(c + 1)).
    const std::vector<std::uint32_t>& colour_runs() const { return colour_runs_; }
    std::uint32_t colour_begin(std::uint32_t c) const { return colour_begin_[c]; }

    /// The run of the cell `key` offset by (dx, dy, dz), or null if empty.
    const Run* neighbour(std::uint64_t key, int dx, int dy, int dz) const;

    /// The 13 offsets (dx, dy, dz) that, with a cell itself, meet each
    /// neighbouring pair of cells exactly once.
    static const std::array<std::array<int, 3>, 13>& forward_offsets();

private:
    std::uint32_t bucket(std::uint64_t key) const;

    float inverse_cell_ = 0.0f;
    std::array<std::uint64_t, 3> wrap_mask_{};
    std::array<int, 2> wrap_shift_{};
    int wrap_bits_z_ = 0;
    std::uint32_t bucket_mask_ = 0;
    std::vector<std::uint64_t> keys_;         // per particle index
    std::vector<std::uint32_t> bucket_of_;    // per particle index; ~0 for the dead
    std::vector<std::uint32_t> bucket_start_; // per bucket + 1: into order_
    std::vector<std::uint32_t> order_;
    std::vector<Run> runs_;
    std::vector<std::uint32_t> bucket_runs_;  // per bucket + 1: into runs_
    std::vector<std::uint64_t> occupied_;     // a bit per bucket: has a run
    std::vector<std::uint32_t> colour_runs_;
    std::array<std::uint32_t, kColours + 1> colour_begin_{};
};

}  // namespace mote::detail
