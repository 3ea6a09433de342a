#include "solvers/row_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mote/tasks.hpp"

#include "refill.hpp"

namespace mote::detail {
namespace {

constexpr std::uint32_t kDead = ~0u;
constexpr std::uint32_t kRange = 16384;  // particles per parallel range: fixed, whatever the thread count
constexpr std::uint32_t kMaxMinorCells = 1u << 24;
constexpr std::uint32_t kMaxLayers = 4096;  // keeps the per-range histograms small
constexpr std::uint32_t kInsertionSortLimit = 48;
// A grid is dense (one counting sort by cell, cell starts for the lister)
// when it has at most this many cells per live particle, or this few cells.
constexpr double kDenseCellsPerParticle = 4.0;
constexpr double kDenseCellsAlways = 4096.0;

std::uint32_t cells_along(float extent, float size) {
    const float n = std::floor(extent / size) + 1.0f;
    return n < float(kMaxMinorCells) ? static_cast<std::uint32_t>(n) : kMaxMinorCells;
}

// The cell of coordinate q; NaN and far-away values land in the outermost
// cells, where they are still checked exactly, only less efficiently. The
// conversion truncates, which is the floor for the non-negative values left
// after the clamp (std::floor is a library call without SSE4.1).
std::uint32_t cell_index(float q, float origin, float inverse, std::uint32_t cells) {
    const float c = (q - origin) * inverse;
    const float top = float(cells - 1);
    const float clamped = c >= 0.0f ? (c < top ? c : top) : 0.0f;
    return static_cast<std::uint32_t>(clamped);
}

}  // namespace

void RowGrid::choose_cells(const Aabb& bounds, float cell, std::uint32_t live) {
    float extent[3];
    for (int a = 0; a < 3; ++a) {
        // Finite particles far apart can overflow the difference to inf, and
        // cells of inf / 4095 never coarsen: the row table would be sized in
        // terabytes. The largest float is as coarse and stays finite.
        const float e = std::min(bounds.max[a] - bounds.min[a], std::numeric_limits<float>::max());
        extent[a] = e > 0.0f ? e : 0.0f;  // also an empty box, or NaN
    }
    // Minor: the shortest axis, so rows are short where particles lie flat (a
    // floor, a pile) and the lister can test whole rows; layer: the longest
    // (many independent layers for threads); row: the other.
    int by_extent[3] = {0, 1, 2};
    // Ties keep the axis order (std::sort with the index as the tie-break:
    // std::stable_sort would take a temporary buffer from the heap).
    std::sort(by_extent, by_extent + 3,
              [&](int a, int b) { return extent[a] > extent[b] || (extent[a] == extent[b] && a < b); });
    axis_[2] = by_extent[0], axis_[1] = by_extent[1], axis_[0] = by_extent[2];

    float size[3] = {cell, cell, cell};
    // Very long rows: coarser minor cells (never finer than `cell`, so the
    // neighbour cells still hold every pair in reach).
    size[0] = std::max(cell, extent[axis_[0]] / float(kMaxMinorCells - 1));
    size[2] = std::max(cell, extent[axis_[2]] / float(kMaxLayers - 1));
    // Rows are a dense table: at most a few per particle, so particles spread
    // over a huge volume get coarser rows instead of a huge table.
    const double max_rows = std::max<double>(4.0 * live, 4096.0);
    for (int attempt = 0; attempt < 64; ++attempt) {
        const double rows = double(cells_along(extent[axis_[1]], size[1])) * cells_along(extent[axis_[2]], size[2]);
        if (rows <= max_rows) break;
        const float grow = static_cast<float>(std::sqrt(rows / max_rows) * 1.01);
        size[1] *= grow;
        size[2] *= grow;
    }
    for (int d = 0; d < 3; ++d) {
        const int a = axis_[d];
        cells_[d] = cells_along(extent[a], size[d]);
        origin_[d] = bounds.min[a] <= bounds.max[a] ? bounds.min[a] : 0.0f;
        inverse_[d] = 1.0f / size[d];
    }
    const double cells = double(cells_[1]) * cells_[2] * (cells_[0] + 1.0);
    dense_ = cells <= std::max<double>(kDenseCellsPerParticle * live, kDenseCellsAlways);
}

void RowGrid::build(const CollisionParticles& p, const Aabb& bounds, float cell, TaskSystem& tasks) {
    const std::uint32_t n = p.count;
    choose_cells(bounds, cell, n);
    layer_of_.resize(n);
    row_of_.resize(n);
    minor_of_.resize(n);
    const std::uint32_t ranges = (n + kRange - 1) / kRange;
    tasks.for_each_range(ranges, [&](std::uint32_t range, std::uint32_t) {
        const std::uint32_t begin = range * kRange, end = std::min(n, begin + kRange);
        compute_cells(p, begin, end);
    });
    if (ranges <= 1) {
        sort_small(n);
    } else {
        sort_large(n, ranges, tasks);
    }
}

// The cells of particles [begin, end): no branch, so the loop vectorises.
void RowGrid::compute_cells(const CollisionParticles& p, std::uint32_t begin, std::uint32_t end) {
    const float* coordinate[3] = {p.x, p.y, p.z};
    const float* __restrict q0 = coordinate[axis_[0]];
    const float* __restrict q1 = coordinate[axis_[1]];
    const float* __restrict q2 = coordinate[axis_[2]];
    const std::uint8_t* __restrict dead = p.dead;
    std::uint32_t* __restrict layer_of = layer_of_.data();
    std::uint32_t* __restrict row_of = row_of_.data();
    std::uint32_t* __restrict minor_of = minor_of_.data();
    const std::uint32_t per_layer = cells_[1];
    for (std::size_t i = begin; i < end; ++i) {
        const std::uint32_t c0 = cell_index(q0[i], origin_[0], inverse_[0], cells_[0]);
        const std::uint32_t c1 = cell_index(q1[i], origin_[1], inverse_[1], cells_[1]);
        const std::uint32_t c2 = cell_index(q2[i], origin_[2], inverse_[2], cells_[2]);
        const bool gone = dead[i] != 0;
        layer_of[i] = gone ? kDead : c2;
        row_of[i] = gone ? kDead : c2 * per_layer + c1;
        minor_of[i] = c0;
    }
}

// One counting sort by row, then each row by minor cell (dense grids: one
// counting sort by cell).
void RowGrid::sort_small(std::uint32_t n) {
    const std::size_t rows = std::size_t{cells_[1]} * cells_[2];
    if (dense_) {
        const std::size_t stride = cells_[0] + 1, cells = rows * stride;
        refill(cell_start_, cells + 1, 0);
        for (std::uint32_t i = 0; i < n; ++i) {
            if (row_of_[i] != kDead) ++cell_start_[row_of_[i] * stride + minor_of_[i] + 1];
        }
        for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
        const std::uint32_t live = cell_start_[cells];
        refill_from(cursor_, cell_start_.begin(), cell_start_.end() - 1);
        order_.resize(live);
        minor_.resize(live);
        for (std::uint32_t i = 0; i < n; ++i) {
            if (row_of_[i] == kDead) continue;
            const std::uint32_t at = cursor_[row_of_[i] * stride + minor_of_[i]]++;
            order_[at] = i;
            minor_[at] = minor_of_[i];
        }
        row_start_.resize(rows + 1);
        for (std::size_t r = 0; r <= rows; ++r) row_start_[r] = cell_start_[r * stride];
        return;
    }
    refill(row_start_, rows + 1, 0);
    for (std::uint32_t i = 0; i < n; ++i) {
        if (row_of_[i] != kDead) ++row_start_[row_of_[i] + 1];
    }
    for (std::size_t r = 0; r < rows; ++r) row_start_[r + 1] += row_start_[r];
    const std::uint32_t live = row_start_[rows];
    refill_from(cursor_, row_start_.begin(), row_start_.end() - 1);
    order_.resize(live);
    minor_.resize(live);
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t row = row_of_[i];
        if (row == kDead) continue;
        const std::uint32_t at = cursor_[row]++;
        order_[at] = i;
        minor_[at] = minor_of_[i];
    }
    if (row_scratch_.empty()) row_scratch_.resize(1);
    for (std::size_t r = 0; r < rows; ++r) sort_row(row_start_[r], row_start_[r + 1], row_scratch_[0]);
}

// Per-range histograms by layer combined in range order, then layer by layer
// in parallel a counting sort by row and a sort by minor cell within each row.
void RowGrid::sort_large(std::uint32_t n, std::uint32_t ranges, TaskSystem& tasks) {
    const std::uint32_t layers = cells_[2];
    refill(histogram_, std::size_t{ranges} * layers, 0);
    tasks.for_each_range(ranges, [&](std::uint32_t range, std::uint32_t) {
        const std::uint32_t begin = range * kRange, end = std::min(n, begin + kRange);
        std::uint32_t* count = &histogram_[std::size_t{range} * layers];
        for (std::uint32_t i = begin; i < end; ++i) {
            if (layer_of_[i] != kDead) ++count[layer_of_[i]];
        }
    });

    // Where each range's particles of each layer go: layer by layer, range by range.
    layer_start_.resize(layers + 1);
    std::uint32_t running = 0;
    for (std::uint32_t layer = 0; layer < layers; ++layer) {
        layer_start_[layer] = running;
        for (std::uint32_t range = 0; range < ranges; ++range) {
            std::uint32_t& slot = histogram_[std::size_t{range} * layers + layer];
            const std::uint32_t count = slot;
            slot = running;
            running += count;
        }
    }
    layer_start_[layers] = running;
    const std::uint32_t live = running;

    by_layer_.resize(live);
    tasks.for_each_range(ranges, [&](std::uint32_t range, std::uint32_t) {
        const std::uint32_t begin = range * kRange, end = std::min(n, begin + kRange);
        std::uint32_t* cursor = &histogram_[std::size_t{range} * layers];
        for (std::uint32_t i = begin; i < end; ++i) {
            if (layer_of_[i] != kDead) by_layer_[cursor[layer_of_[i]]++] = i;
        }
    });

    const std::size_t rows = std::size_t{cells_[1]} * layers;
    refill(row_start_, rows + 1, 0);
    order_.resize(live);
    minor_.resize(live);
    if (dense_) {
        const std::size_t stride = cells_[0] + 1;
        cell_start_.resize(rows * stride + 1);
        cursor_.resize(rows * stride);
        tasks.for_each_range(layers, [&](std::uint32_t layer, std::uint32_t) { sort_layer_by_cell(layer); });
        cell_start_[rows * stride] = live;
        for (std::size_t r = 0; r < rows; ++r) row_start_[r] = cell_start_[r * stride];
    } else {
        cursor_.resize(rows);
        if (row_scratch_.size() < tasks.worker_count()) row_scratch_.resize(tasks.worker_count());
        tasks.for_each_range(
            layers, [&](std::uint32_t layer, std::uint32_t worker) { sort_layer(layer, row_scratch_[worker]); });
    }
    row_start_[rows] = live;
}

// Sorts the sorted positions [begin, end) of one row by minor cell, moving
// order_ with minor_. Stable: equal cells keep the particles' index order.
void RowGrid::sort_row(std::uint32_t begin, std::uint32_t end, std::vector<std::uint64_t>& both) {
    if (end - begin < 2) return;
    std::uint32_t* key = minor_.data();
    std::uint32_t* index = order_.data();
    bool sorted = true;
    for (std::uint32_t k = begin + 1; k < end && sorted; ++k) sorted = key[k - 1] <= key[k];
    if (sorted) return;
    if (end - begin <= kInsertionSortLimit) {
        for (std::uint32_t k = begin + 1; k < end; ++k) {
            const std::uint32_t moving_key = key[k], moving = index[k];
            std::uint32_t j = k;
            for (; j > begin && key[j - 1] > moving_key; --j) key[j] = key[j - 1], index[j] = index[j - 1];
            key[j] = moving_key, index[j] = moving;
        }
        return;
    }
    // Ties by index: the same order a stable sort gives. Rows of layers are
    // sorted in parallel, so the scratch is the worker's own, grown to the
    // live count (no row is longer) and never shrunk: a warm step allocates nothing.
    if (both.size() < end - begin) both.resize(std::max<std::size_t>(end - begin, order_.size()));
    for (std::uint32_t k = begin; k < end; ++k) both[k - begin] = std::uint64_t{key[k]} << 32 | index[k];
    std::sort(both.begin(), both.begin() + (end - begin));
    for (std::uint32_t k = begin; k < end; ++k) {
        key[k] = static_cast<std::uint32_t>(both[k - begin] >> 32);
        index[k] = static_cast<std::uint32_t>(both[k - begin]);
    }
}

// Counting sort of one layer's particles by row, then each row by minor cell.
// The counting sort keeps the order of equal rows, which is the particles' index order.
void RowGrid::sort_layer(std::uint32_t layer, std::vector<std::uint64_t>& scratch) {
    const std::uint32_t begin = layer_start_[layer], end = layer_start_[layer + 1];
    const std::uint32_t per_layer = cells_[1];
    const std::uint32_t first_row = layer * per_layer;
    std::uint32_t* start = &row_start_[first_row];
    std::uint32_t* cursor = &cursor_[first_row];
    for (std::uint32_t k = begin; k < end; ++k) ++start[row_of_[by_layer_[k]] - first_row];
    std::uint32_t running = begin;
    for (std::uint32_t r = 0; r < per_layer; ++r) {
        const std::uint32_t count = start[r];
        start[r] = cursor[r] = running;
        running += count;
    }
    for (std::uint32_t k = begin; k < end; ++k) {
        const std::uint32_t i = by_layer_[k];
        const std::uint32_t at = cursor[row_of_[i] - first_row]++;
        order_[at] = i;
        minor_[at] = minor_of_[i];
    }
    for (std::uint32_t r = 0; r < per_layer; ++r) sort_row(start[r], r + 1 < per_layer ? start[r + 1] : end, scratch);
}

// Counting sort of one layer's particles by cell (row, then minor cell): the
// dense grid's cell starts, and the same order as sort_layer().
void RowGrid::sort_layer_by_cell(std::uint32_t layer) {
    const std::uint32_t begin = layer_start_[layer], end = layer_start_[layer + 1];
    const std::size_t stride = cells_[0] + 1;
    const std::size_t first_row = std::size_t{layer} * cells_[1];
    const std::size_t cells = cells_[1] * stride;
    std::uint32_t* start = &cell_start_[first_row * stride];
    std::uint32_t* cursor = &cursor_[first_row * stride];
    std::fill(start, start + cells, 0u);
    for (std::uint32_t k = begin; k < end; ++k) {
        const std::uint32_t i = by_layer_[k];
        ++start[(row_of_[i] - first_row) * stride + minor_of_[i]];
    }
    std::uint32_t running = begin;
    for (std::size_t c = 0; c < cells; ++c) {
        const std::uint32_t count = start[c];
        start[c] = cursor[c] = running;
        running += count;
    }
    for (std::uint32_t k = begin; k < end; ++k) {
        const std::uint32_t i = by_layer_[k];
        const std::uint32_t at = cursor[(row_of_[i] - first_row) * stride + minor_of_[i]]++;
        order_[at] = i;
        minor_[at] = minor_of_[i];
    }
}

}  // namespace mote::detail
