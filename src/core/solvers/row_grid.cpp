#include "solvers/row_grid.hpp"

#include <algorithm>
#include <cmath>

#include "mote/tasks.hpp"

namespace mote::detail {
namespace {

constexpr std::uint32_t kDead = ~0u;
constexpr std::uint32_t kRange = 16384;          // particles per parallel range: fixed, whatever the thread count
constexpr std::uint32_t kMaxMinorCells = 1u << 24;
constexpr std::uint32_t kMaxLayers = 4096;       // keeps the per-range histograms small
constexpr std::uint32_t kInsertionSortLimit = 48;

std::uint32_t cells_along(float extent, float size) {
    const float n = std::floor(extent / size) + 1.0f;
    return n < float(kMaxMinorCells) ? static_cast<std::uint32_t>(n) : kMaxMinorCells;
}

// The cell of coordinate q; NaN and far-away values land in the outermost
// cells, where they are still checked exactly, only less efficiently.
std::uint32_t cell_index(float q, float origin, float inverse, std::uint32_t cells) {
    const float c = std::floor((q - origin) * inverse);
    const float top = float(cells - 1);
    const float clamped = c >= 0.0f ? (c < top ? c : top) : 0.0f;
    return static_cast<std::uint32_t>(clamped);
}

}  // namespace

void RowGrid::choose_cells(const Aabb& bounds, float cell, std::uint32_t live) {
    float extent[3];
    for (int a = 0; a < 3; ++a) {
        const float e = bounds.max[a] - bounds.min[a];
        extent[a] = e > 0.0f ? e : 0.0f;  // also an empty box, or NaN
    }
    // Minor: the longest axis (long rows, few of them); layer: the second
    // longest (many independent layers for threads); row: the shortest.
    int by_extent[3] = {0, 1, 2};
    std::stable_sort(by_extent, by_extent + 3, [&](int a, int b) { return extent[a] > extent[b]; });
    axis_[0] = by_extent[0], axis_[2] = by_extent[1], axis_[1] = by_extent[2];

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
}

void RowGrid::build(const CollisionParticles& p, const Aabb& bounds, float cell, TaskSystem& tasks) {
    const std::uint32_t n = p.count;
    choose_cells(bounds, cell, n);
    const std::uint32_t layers = cells_[2];
    const float* coordinate[3] = {p.x, p.y, p.z};
    const float* q0 = coordinate[axis_[0]];
    const float* q1 = coordinate[axis_[1]];
    const float* q2 = coordinate[axis_[2]];
    layer_of_.resize(n);
    cell_of_.resize(n);
    const std::uint32_t ranges = (n + kRange - 1) / kRange;
    histogram_.assign(std::size_t{ranges} * layers, 0);

    // Cells, and how many particles of each range fall in each layer.
    tasks.for_each_range(ranges, [&](std::uint32_t range, std::uint32_t) {
        const std::uint32_t begin = range * kRange, end = std::min(n, begin + kRange);
        std::uint32_t* count = &histogram_[std::size_t{range} * layers];
        for (std::uint32_t i = begin; i < end; ++i) {
            if (p.dead[i]) {
                layer_of_[i] = kDead;
                continue;
            }
            const std::uint32_t c0 = cell_index(q0[i], origin_[0], inverse_[0], cells_[0]);
            const std::uint32_t c1 = cell_index(q1[i], origin_[1], inverse_[1], cells_[1]);
            const std::uint32_t c2 = cell_index(q2[i], origin_[2], inverse_[2], cells_[2]);
            layer_of_[i] = c2;
            cell_of_[i] = std::uint64_t{c1} << 32 | c0;
            ++count[c2];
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
    row_start_.assign(rows + 1, 0);
    cursor_.resize(rows);
    order_.resize(live);
    minor_.resize(live);
    tasks.for_each_range(layers, [&](std::uint32_t layer, std::uint32_t) { sort_layer(layer); });
    row_start_[rows] = live;
}

// Counting sort of one layer's particles by row, then each row by minor cell.
// Both keep the order of equal keys, which is the particles' index order.
void RowGrid::sort_layer(std::uint32_t layer) {
    const std::uint32_t begin = layer_start_[layer], end = layer_start_[layer + 1];
    const std::uint32_t per_layer = cells_[1];
    std::uint32_t* start = &row_start_[std::size_t{layer} * per_layer];
    std::uint32_t* cursor = &cursor_[std::size_t{layer} * per_layer];
    for (std::uint32_t k = begin; k < end; ++k) ++start[cell_of_[by_layer_[k]] >> 32];
    std::uint32_t running = begin;
    for (std::uint32_t r = 0; r < per_layer; ++r) {
        const std::uint32_t count = start[r];
        start[r] = cursor[r] = running;
        running += count;
    }
    for (std::uint32_t k = begin; k < end; ++k) {
        const std::uint32_t i = by_layer_[k];
        order_[cursor[cell_of_[i] >> 32]++] = i;
    }
    auto minor_of = [&](std::uint32_t i) { return static_cast<std::uint32_t>(cell_of_[i]); };
    for (std::uint32_t r = 0; r < per_layer; ++r) {
        std::uint32_t* first = order_.data() + start[r];
        std::uint32_t* last = order_.data() + (r + 1 < per_layer ? start[r + 1] : end);
        const bool sorted = std::is_sorted(first, last, [&](std::uint32_t a, std::uint32_t b) {
            return minor_of(a) < minor_of(b);
        });
        if (!sorted) {
            if (last - first <= std::ptrdiff_t{kInsertionSortLimit}) {
                for (std::uint32_t* k = first + 1; k < last; ++k) {
                    const std::uint32_t moving = *k;
                    const std::uint32_t key = minor_of(moving);
                    std::uint32_t* j = k;
                    for (; j > first && minor_of(*(j - 1)) > key; --j) *j = *(j - 1);
                    *j = moving;
                }
            } else {
                // Ties by index: the same order a stable sort gives.
                std::sort(first, last, [&](std::uint32_t a, std::uint32_t b) {
                    const std::uint32_t ka = minor_of(a), kb = minor_of(b);
                    return ka != kb ? ka < kb : a < b;
                });
            }
        }
        for (std::uint32_t* k = first; k < last; ++k) minor_[k - order_.data()] = minor_of(*k);
    }
}

}  // namespace mote::detail
