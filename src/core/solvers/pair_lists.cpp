#include "solvers/pair_lists.hpp"

#include <algorithm>

#include "mote/tasks.hpp"
#include "solvers/pair_constraints.hpp"

namespace mote::detail {
namespace {

// A window of one neighbouring row: the sorted positions whose minor cell is
// within one of the current particle's. Particles of a row come in minor-cell
// order, so the window only ever moves forward.
struct Window {
    std::uint32_t lo, end;
};

template <bool RadiusColumn>
void list_layer(const CollisionParticles& p, const RowGrid& grid, std::uint32_t layer, float skin, std::vector<Pair>& out) {
    out.clear();
    const std::uint32_t per_layer = grid.rows_per_layer();
    const std::uint32_t* minor = grid.minor();
    const float* __restrict x = p.x;
    const float* __restrict y = p.y;
    const float* __restrict z = p.z;
    const float* __restrict radius = p.radius.data;
    const float fixed_reach = 2.0f * p.radius.constant + p.contact_margin + skin;
    const float fixed_reach2 = fixed_reach * fixed_reach;
    const float extra = p.contact_margin + skin;
    auto candidate = [&](std::uint32_t k, std::uint32_t j) {
        const float dx = x[k] - x[j], dy = y[k] - y[j], dz = z[k] - z[j];
        const float d2 = dx * dx + dy * dy + dz * dz;
        float reach2 = fixed_reach2;
        if constexpr (RadiusColumn) {
            const float reach = radius[k] + radius[j] + extra;
            reach2 = reach * reach;
        }
        if (d2 < reach2) out.push_back({k, j});
    };
    const bool next_layer = layer + 1 < grid.layers();
    for (std::uint32_t r = 0; r < per_layer; ++r) {
        const std::uint32_t row = layer * per_layer + r;
        const std::uint32_t begin = grid.row_begin(row), end = grid.row_begin(row + 1);
        if (begin == end) continue;
        Window windows[4];
        int count = 0;
        auto add = [&](std::uint32_t other) {
            const std::uint32_t b = grid.row_begin(other), e = grid.row_begin(other + 1);
            if (b != e) windows[count++] = {b, e};
        };
        if (r + 1 < per_layer) add(row + 1);
        if (next_layer) {
            const std::uint32_t above = row + per_layer;
            if (r > 0) add(above - 1);
            add(above);
            if (r + 1 < per_layer) add(above + 1);
        }
        for (std::uint32_t k = begin; k < end; ++k) {
            const std::uint32_t m = minor[k];
            for (std::uint32_t j = k + 1; j < end && minor[j] <= m + 1; ++j) candidate(k, j);
            for (int w = 0; w < count; ++w) {
                Window& win = windows[w];
                while (win.lo < win.end && minor[win.lo] + 1 < m) ++win.lo;
                for (std::uint32_t j = win.lo; j < win.end && minor[j] <= m + 1; ++j) candidate(k, j);
            }
        }
    }
}

}  // namespace

void PairLists::build(const CollisionParticles& p, const RowGrid& grid, float skin, TaskSystem& tasks) {
    layers_ = grid.layers();
    if (pairs_.size() < layers_) {
        pairs_.resize(layers_);
        incoming_.resize(layers_);
    }
    const bool radius_column = p.radius.data != nullptr;
    tasks.for_each_range(layers_, [&](std::uint32_t layer, std::uint32_t) {
        if (radius_column) {
            list_layer<true>(p, grid, layer, skin, pairs_[layer]);
        } else {
            list_layer<false>(p, grid, layer, skin, pairs_[layer]);
        }
        incoming_[layer].resize(pairs_[layer].size());
    });
}

std::uint64_t PairLists::total() const {
    std::uint64_t n = 0;
    for (std::uint32_t l = 0; l < layers_; ++l) n += pairs_[l].size();
    return n;
}

}  // namespace mote::detail
