#pragma once
// The broad phase of the grid solver: a uniform grid of cells at least one
// contact distance (plus the skin) wide, over the box the live particles
// occupy, stored as *rows*. A row is the line of cells along the box's
// shortest axis (the minor axis); rows are indexed densely by their cell along
// the two other axes, the row axis and the layer axis (the longest), so
// a cell's neighbours are found by index arithmetic, with no hashing:
//   row = layer * rows_per_layer + row_cell
// and within a row the particles are sorted by their minor cell.
//
// Built by a counting sort by layer (per-range histograms combined in range
// order, so any number of threads gives the same order), then, layer by layer
// in parallel, a counting sort by row and a sort by minor cell within each row
// (a few thousand particles: one counting sort by row).
//
// When the box is compact (a dense pile: at most a few cells per particle),
// the grid is *dense*: the sort is by cell (row, then minor cell) in one
// counting sort, which also gives where every cell starts, so the lister
// finds a neighbour row's window by two lookups instead of sliding along it.
// The order is the same: by row, minor cell, then particle index.
// Both are stable and the pool is kept in the last build's order, so a build
// moves few particles.
//
// The pairs owned by a layer's cells reach only that layer and the next one
// (see pair_lists.hpp): layers two apart never share a particle, so the even
// layers, then the odd ones, are independent work for any number of threads.

#include <cstdint>
#include <span>
#include <vector>

#include "solvers/solver.hpp"

namespace mote::detail {

class RowGrid {
public:
    /// Sorts the live particles of `p` (those inside `bounds`, every live one
    /// if `bounds` covers them) into cells at least `cell` (> 0) wide.
    void build(const CollisionParticles& p, const Aabb& bounds, float cell, TaskSystem& tasks);

    /// Sorted position -> particle index; live particles only.
    std::span<const std::uint32_t> order() const { return order_; }
    std::uint32_t live() const { return static_cast<std::uint32_t>(order_.size()); }
    std::uint32_t layers() const { return cells_[2]; }
    std::uint32_t rows_per_layer() const { return cells_[1]; }
    /// Sorted positions [row_begin(row), row_begin(row + 1)) are the row's.
    std::uint32_t row_begin(std::uint32_t row) const { return row_start_[row]; }
    /// Per sorted position: the particle's cell along its row.
    const std::uint32_t* minor() const { return minor_.data(); }
    /// Cells along a row.
    std::uint32_t minor_cells() const { return cells_[0]; }
    /// Dense grids: sorted positions [cell_begin(row, m), cell_begin(row, m + 1))
    /// are those of minor cell m of the row, for m < minor_cells();
    /// cell_begin(row, minor_cells()) is the row's end.
    bool dense() const { return dense_; }
    std::uint32_t cell_begin(std::uint32_t row, std::uint32_t m) const {
        return cell_start_[std::size_t{row} * (cells_[0] + 1) + m];
    }

private:
    void choose_cells(const Aabb& bounds, float cell, std::uint32_t live);
    void compute_cells(const CollisionParticles& p, std::uint32_t begin, std::uint32_t end);
    void sort_small(std::uint32_t n);
    void sort_large(std::uint32_t n, std::uint32_t ranges, TaskSystem& tasks);
    void sort_layer(std::uint32_t layer, std::vector<std::uint64_t>& scratch);
    void sort_row(std::uint32_t begin, std::uint32_t end, std::vector<std::uint64_t>& scratch);
    void sort_layer_by_cell(std::uint32_t layer);

    int axis_[3] = {0, 1, 2};  // world axis of the minor, row and layer directions
    float origin_[3] = {0, 0, 0};
    float inverse_[3] = {1, 1, 1};  // 1 / cell size per direction
    std::uint32_t cells_[3] = {1, 1, 1};
    bool dense_ = false;
    std::vector<std::uint32_t> layer_of_;   // per particle; kDead for the dead
    std::vector<std::uint32_t> row_of_;     // per particle; kDead for the dead
    std::vector<std::uint32_t> minor_of_;   // per particle
    std::vector<std::uint32_t> histogram_;  // per (range, layer)
    std::vector<std::uint32_t> by_layer_;   // particle indices sorted by layer
    std::vector<std::uint32_t> layer_start_;
    std::vector<std::uint32_t> row_start_;
    std::vector<std::uint32_t> cell_start_;  // dense grids: per (row, minor cell), and the rows' ends
    std::vector<std::uint32_t> cursor_;
    std::vector<std::uint32_t> order_;
    std::vector<std::uint32_t> minor_;
    std::vector<std::vector<std::uint64_t>> row_scratch_;  // per worker: sort_row's
};

}  // namespace mote::detail
