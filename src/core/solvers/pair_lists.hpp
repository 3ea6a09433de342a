#pragma once
// The candidate pairs of the grid solver, found once per build and reused by
// every position and velocity pass until the next: every pair of live
// particles closer than their contact distance plus the skin. While no
// particle has moved half the skin since, every touching pair is in the lists.
//
// Pairs are listed per layer of the grid, owned by the cell of their first
// particle. A cell meets its own particles and its 13 forward neighbours: the
// next cell of its row, the 3 nearest cells of the next row of its layer, and
// the 9 nearest cells of rows r - 1, r and r + 1 of the next layer. With the
// other 13 neighbours meeting it, each pair is listed once. A layer's pairs reach only
// that layer and the next: the even layers' lists can be solved in parallel,
// then the odd layers', with the same result whatever the number of threads.
//
// Each layer's list is then dealt into batches of kBatch pairs for the SIMD
// passes (pair_batches.hpp), greedily, so that almost every batch's pairs
// share no particle: those are "whole" and are solved in lanes; the others
// pair by pair.

#include <cstdint>
#include <memory>
#include <vector>

#include "solvers/row_grid.hpp"
#include "solvers/solver.hpp"

namespace mote::detail {

struct Pair {
    std::uint32_t a;
    std::uint32_t b;
};

/// A growable array of pairs that hands out room before it is filled, so the
/// lister can write every candidate and keep only those in reach, without a
/// branch per candidate (which the distance test would mispredict).
// Aligned to a cache line: the lists of neighbouring layers are filled by
// different threads, and their sizes sharing a line would bounce it between
// cores on every kept pair (it doubled the lister's time on 2 threads).
class alignas(64) PairList {
public:
    void clear() { size_ = 0; }
    /// A growth takes at least this many pairs.
    void set_growth_hint(std::uint32_t pairs) { growth_hint_ = pairs; }
    /// At least `count` writable pairs after the last kept one.
    Pair* room(std::uint32_t count) {
        if (size_ + count > capacity_) grow(size_ + count);
        return data_.get() + size_;
    }
    /// Keeps `count` pairs written into room().
    void keep(std::uint32_t count) { size_ += count; }
    std::uint32_t size() const { return size_; }
    const Pair* data() const { return data_.get(); }
    const Pair& operator[](std::uint32_t k) const { return data_[k]; }
    const Pair* begin() const { return data_.get(); }
    const Pair* end() const { return data_.get() + size_; }

private:
    void grow(std::uint32_t needed);
    std::unique_ptr<Pair[]> data_;
    std::uint32_t size_ = 0;
    std::uint32_t capacity_ = 0;
    std::uint32_t growth_hint_ = 0;
};

inline constexpr std::uint32_t kBatch = 8;
/// A hole in the last batches of a layer.
inline constexpr std::uint32_t kNoParticle = ~0u;

/// One layer's pairs in batches of kBatch, in the order the passes solve them.
struct LayerPairs {
    const Pair* pairs = nullptr;          ///< batches * kBatch; holes are {kNoParticle, kNoParticle}
    const std::uint8_t* whole = nullptr;  ///< per batch: no particle in two of its pairs (holes aside)
    std::uint32_t batches = 0;
    std::uint32_t size() const { return batches * kBatch; }
};

/// The particles in the grid's order, as the lister reads them: positions and
/// radii by sorted position, readable 4 floats past the last one (padding, so
/// short windows are tested 4 at a time without a branch per candidate).
struct SortedParticles {
    const float* x = nullptr;
    const float* y = nullptr;
    const float* z = nullptr;
    const float* radius = nullptr;  ///< null: every particle has `radius_constant`
    float radius_constant = 0.0f;
    float contact_margin = 0.0f;
    /// Sorted position -> particle index, the index pairs are listed by
    /// (null: the same, the pool being in grid order).
    const std::uint32_t* index = nullptr;
    std::uint32_t particles = 0;  ///< particle indices are below this
};

/// Floats a SortedParticles array must have readable past its last particle.
inline constexpr std::uint32_t kSortedPadding = 4;

class PairLists {
public:
    void build(const SortedParticles& p, const RowGrid& grid, float skin, TaskSystem& tasks);

    std::uint32_t layers() const { return layers_; }
    LayerPairs pairs(std::uint32_t layer) const {
        const Layer& l = layers_data_[layer];
        const Arena& a = arenas_[l.worker];
        return {a.batched.data() + std::size_t{l.first_batch} * kBatch, a.whole.data() + l.first_batch, l.batches};
    }
    /// Per pair slot (as pairs()): its lowest normal velocity before the
    /// substep while touching, kNoContact if it has not touched (pair_constraints.hpp).
    float* incoming(std::uint32_t layer) {
        const Layer& l = layers_data_[layer];
        return arenas_[l.worker].incoming.data() + std::size_t{l.first_batch} * kBatch;
    }
    /// Pairs listed, holes not counted.
    std::uint64_t total() const { return total_; }

private:
    // Where a layer's batches are: in the arena of the worker that listed it.
    struct Layer {
        std::uint32_t worker = 0;
        std::uint32_t first_batch = 0;
        std::uint32_t batches = 0;
        std::uint32_t listed = 0;  // pairs, holes not counted
    };
    // Per worker, the layers it listed one after another. Storage by worker,
    // not by layer: a layer's pair count swings as a pile moves through it,
    // a worker's share much less, so a warm world grows none of them (no
    // allocation in a steady step). Aligned to a cache line: the workers
    // fill theirs side by side.
    struct alignas(64) Arena {
        PairList listed;
        std::uint32_t batches = 0;  // this build's, from the start of batched
        std::vector<Pair> batched;  // grown, never shrunk
        std::vector<std::uint8_t> whole;
        std::vector<Pair> left;  // scratch of the dealing
        std::vector<float> incoming;
        std::vector<std::uint32_t> slots_of;  // per particle (the dealing's)
    };
    std::uint32_t layers_ = 0;
    std::uint64_t total_ = 0;
    std::uint64_t peak_ = 0;  // the most pairs a build has listed
    std::vector<Layer> layers_data_;
    std::vector<Arena> arenas_;
};

}  // namespace mote::detail
