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

#include <cstdint>
#include <vector>

#include "solvers/row_grid.hpp"
#include "solvers/solver.hpp"

namespace mote::detail {

struct Pair {
    std::uint32_t a;
    std::uint32_t b;
};

class PairLists {
public:
    /// Lists the pairs of `p`, whose particle k is at the grid's sorted position k.
    void build(const CollisionParticles& p, const RowGrid& grid, float skin, TaskSystem& tasks);

    std::uint32_t layers() const { return layers_; }
    const std::vector<Pair>& pairs(std::uint32_t layer) const { return pairs_[layer]; }
    /// Per pair: its lowest normal velocity before the substep while touching,
    /// kNoContact if it has not touched (pair_constraints.hpp).
    std::vector<float>& incoming(std::uint32_t layer) { return incoming_[layer]; }
    std::uint64_t total() const;

private:
    std::uint32_t layers_ = 0;
    std::vector<std::vector<Pair>> pairs_;
    std::vector<std::vector<float>> incoming_;
};

}  // namespace mote::detail
