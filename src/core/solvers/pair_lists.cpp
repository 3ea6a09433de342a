#include "solvers/pair_lists.hpp"

#include <algorithm>
#include <bit>
#include <span>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "mote/tasks.hpp"

#include "refill.hpp"
#include "solvers/pair_constraints.hpp"

namespace mote::detail {
namespace {

// Particle k as the lister tests it: its index, position and reach, once in
// scalars and once broadcast to four lanes.
struct Probe {
    std::uint32_t index;
    float x, y, z, reach;
#if defined(__SSE2__)
    __m128 px, py, pz, pr;
#endif
};

// Sorted particle k as the lister tests it, broadcast once for the SIMD tests.
template <bool RadiusColumn>
inline Probe probe_of(const SortedParticles& s, std::uint32_t k, float extra) {
    Probe probe;
    probe.index = s.index != nullptr ? s.index[k] : k;
    probe.x = s.x[k], probe.y = s.y[k], probe.z = s.z[k];
    probe.reach = RadiusColumn ? s.radius[k] + extra : 0.0f;
#if defined(__SSE2__)
    probe.px = _mm_set1_ps(probe.x), probe.py = _mm_set1_ps(probe.y), probe.pz = _mm_set1_ps(probe.z);
    probe.pr = _mm_set1_ps(probe.reach);
#endif
    return probe;
}

// Tests the probe against the candidates [lo, hi) four at a time, writing
// every pair in reach at `slot` (room for hi - lo); returns how many. The same
// sums in the same order as one at a time, so the same pairs.
template <bool RadiusColumn>
inline std::uint32_t test_range(const SortedParticles& s, const Probe& k, float fixed_reach2, std::uint32_t lo,
                                std::uint32_t hi, Pair* __restrict slot) {
    std::uint32_t kept = 0;
    auto keep = [&](std::uint32_t j) { slot[kept++] = {k.index, s.index != nullptr ? s.index[j] : j}; };
#if defined(__SSE2__)
    const __m128 fixed = _mm_set1_ps(fixed_reach2);
    for (std::uint32_t j = lo; j < hi; j += 4) {
        const __m128 dx = _mm_sub_ps(k.px, _mm_loadu_ps(s.x + j));
        const __m128 dy = _mm_sub_ps(k.py, _mm_loadu_ps(s.y + j));
        const __m128 dz = _mm_sub_ps(k.pz, _mm_loadu_ps(s.z + j));
        const __m128 d2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
        __m128 reach2 = fixed;
        if constexpr (RadiusColumn) {
            const __m128 reach = _mm_add_ps(k.pr, _mm_loadu_ps(s.radius + j));
            reach2 = _mm_mul_ps(reach, reach);
        }
        const std::uint32_t left = hi - j;
        const unsigned lanes = left >= 4 ? 15u : (1u << left) - 1u;
        // Pairs in reach are few: a loop over the set bits, not a store per lane.
        for (unsigned in = static_cast<unsigned>(_mm_movemask_ps(_mm_cmplt_ps(d2, reach2))) & lanes; in != 0;
             in &= in - 1) {
            keep(j + static_cast<std::uint32_t>(std::countr_zero(in)));
        }
    }
#else
    for (std::uint32_t j = lo; j < hi; ++j) {
        const float dx = k.x - s.x[j], dy = k.y - s.y[j], dz = k.z - s.z[j];
        float reach2 = fixed_reach2;
        if constexpr (RadiusColumn) {
            const float reach = k.reach + s.radius[j];
            reach2 = reach * reach;
        }
        if (dx * dx + dy * dy + dz * dz < reach2) keep(j);
    }
#endif
    return kept;
}

// The candidates of a run of particles of a row in some neighbouring rows: the
// sorted positions whose minor cell is within one of the particle's. Rows are
// in minor-cell order, so a window only moves forward as the particle does.
// When the rows are short they are taken whole instead: testing a few more
// candidates costs less than finding the window's ends, which the branch
// predictor cannot guess.
struct Window {
    std::uint32_t lo, hi, end;
};

constexpr std::uint32_t kWhole = 16;

// Moves `w` to particle k's minor cell m.
inline void slide(Window& w, const std::uint32_t* minor, std::uint32_t m) {
    while (w.lo < w.end && minor[w.lo] + 1 < m) ++w.lo;
    if (w.hi < w.lo) w.hi = w.lo;
    while (w.hi < w.end && minor[w.hi] <= m + 1) ++w.hi;
}

template <bool RadiusColumn>
void list_layer(const SortedParticles& s, const RowGrid& grid, std::uint32_t layer, float skin, PairList& out) {
    const std::uint32_t per_layer = grid.rows_per_layer();
    const std::uint32_t* minor = grid.minor();
    const float fixed_reach = 2.0f * s.radius_constant + s.contact_margin + skin;
    const float fixed_reach2 = fixed_reach * fixed_reach;
    const float extra = s.contact_margin + skin;
    const bool next_layer = layer + 1 < grid.layers();
    for (std::uint32_t r = 0; r < per_layer; ++r) {
        const std::uint32_t row = layer * per_layer + r;
        const std::uint32_t begin = grid.row_begin(row), end = grid.row_begin(row + 1);
        if (begin == end) continue;
        // Rows next to each other in a layer are next to each other in the
        // sorted order: the row and the next one make one range, and the
        // three rows of the next layer another.
        const bool has_next = r + 1 < per_layer;
        const std::uint32_t near_end = grid.row_begin(has_next ? row + 2 : row + 1);
        const std::uint32_t above = row + per_layer;
        const std::uint32_t up_lo = next_layer ? grid.row_begin(r > 0 ? above - 1 : above) : 0;
        const std::uint32_t up_hi = next_layer ? grid.row_begin(has_next ? above + 2 : above + 1) : 0;
        const bool near_whole = near_end - begin <= kWhole, up_whole = up_hi - up_lo <= kWhole;
        // Windows of the long rows: the row, the next, and the three above.
        Window windows[5];
        if (!near_whole) {
            windows[0] = {begin, begin, end};
            windows[1] = {end, end, near_end};
        }
        if (!up_whole) {
            std::uint32_t up_row = r > 0 ? above - 1 : above;
            for (int w = 2; w < 5; ++w, ++up_row) {
                const bool exists = next_layer && up_row < above + (has_next ? 2u : 1u);
                const std::uint32_t b = exists ? grid.row_begin(up_row) : 0,
                                    e = exists ? grid.row_begin(up_row + 1) : 0;
                windows[w] = {b, b, e};
            }
        }
        for (std::uint32_t k = begin; k < end; ++k) {
            const std::uint32_t m = minor[k];
            const Probe probe = probe_of<RadiusColumn>(s, k, extra);
            auto test = [&](std::uint32_t lo, std::uint32_t hi) {
                if (lo >= hi) return;
                Pair* slot = out.room(hi - lo);
                out.keep(test_range<RadiusColumn>(s, probe, fixed_reach2, lo, hi, slot));
            };
            if (near_whole) {
                test(k + 1, near_end);
            } else {
                windows[0].lo = k + 1;
                for (int w = 0; w < 2; ++w) {
                    slide(windows[w], minor, m);
                    test(windows[w].lo, windows[w].hi);
                }
            }
            if (up_whole) {
                test(up_lo, up_hi);
            } else {
                for (int w = 2; w < 5; ++w) {
                    slide(windows[w], minor, m);
                    test(windows[w].lo, windows[w].hi);
                }
            }
        }
    }
}

// list_layer() for a dense grid: the windows come from the cell starts.
template <bool RadiusColumn>
void list_layer_dense(const SortedParticles& s, const RowGrid& grid, std::uint32_t layer, float skin, PairList& out) {
    const std::uint32_t per_layer = grid.rows_per_layer();
    const std::uint32_t cells = grid.minor_cells();
    const std::uint32_t* minor = grid.minor();
    const float fixed_reach = 2.0f * s.radius_constant + s.contact_margin + skin;
    const float fixed_reach2 = fixed_reach * fixed_reach;
    const float extra = s.contact_margin + skin;
    const bool next_layer = layer + 1 < grid.layers();
    for (std::uint32_t r = 0; r < per_layer; ++r) {
        const std::uint32_t row = layer * per_layer + r;
        const std::uint32_t begin = grid.row_begin(row), end = grid.row_begin(row + 1);
        if (begin == end) continue;
        // The neighbour rows this row's cells meet forward (pair_lists.hpp).
        std::uint32_t neighbours[4];
        std::uint32_t count = 0;
        if (r + 1 < per_layer) neighbours[count++] = row + 1;
        if (next_layer) {
            const std::uint32_t above = row + per_layer;
            if (r > 0) neighbours[count++] = above - 1;
            neighbours[count++] = above;
            if (r + 1 < per_layer) neighbours[count++] = above + 1;
        }
        for (std::uint32_t k = begin; k < end; ++k) {
            const std::uint32_t m = minor[k];
            const std::uint32_t lo = m > 0 ? m - 1 : 0, hi = m + 2 < cells ? m + 2 : cells;
            const Probe probe = probe_of<RadiusColumn>(s, k, extra);
            auto test = [&](std::uint32_t from, std::uint32_t to) {
                if (from >= to) return;
                Pair* slot = out.room(to - from);
                out.keep(test_range<RadiusColumn>(s, probe, fixed_reach2, from, to, slot));
            };
            test(k + 1, grid.cell_begin(row, hi));
            for (std::uint32_t n = 0; n < count; ++n)
                test(grid.cell_begin(neighbours[n], lo), grid.cell_begin(neighbours[n], hi));
        }
    }
}

// Deals `listed` into batches of kBatch pairs without a particle in common,
// greedily in list order: each pair joins the lowest of kSlots open batches
// that holds neither of its particles (`slots_of`: per particle, the open
// batches holding it, all clear between layers), and a batch is emitted when
// full. The batches still open at the end are emitted with holes; the rare
// pair whose particles are in every open batch ends the list, pair by pair.
constexpr std::uint32_t kSlots = 32;

// Pair slots the dealing of n listed pairs may write: every batch full, the
// open ones with holes, and the left pairs in batches of their own.
std::size_t most_slots(std::uint32_t n) {
    return std::size_t{n} + std::size_t{kBatch - 1} * std::min(n, kSlots) + n + kBatch;
}

// Grows `v` to at least `n` elements, and then to at least `hint` (the
// previous build's total, so a worker's share of a steady scene fits without
// another growth); never shrinks it, so a build after the first writes no
// element twice.
template <class V>
void grow_to(V& v, std::size_t n, std::size_t hint) {
    if (v.size() < n) v.resize(std::max({n, v.size() + v.size() / 2, hint}));
}

// Deals the n pairs at `listed` into batches at `batched` and `whole` (room
// for most_slots(n) pairs), with `left` room for n pairs. Returns the number
// of batches.
std::uint32_t deal_into_batches(const Pair* listed, std::uint32_t n, std::uint32_t* slots_of, Pair* batched,
                                std::uint8_t* whole, Pair* left) {
    const std::uint8_t* const whole_begin = whole;
    Pair* out = batched;
    std::uint8_t* out_whole = whole;
    std::size_t left_count = 0;
    Pair open[kSlots][kBatch];
    std::uint32_t count[kSlots] = {};
    // The pairs come grouped by their first particle: its slots stay in a
    // register while its pairs are dealt (a chain through memory otherwise).
    std::uint32_t current = kNoParticle, current_slots = 0;
    auto emit = [&](std::uint32_t slot) {
        const std::uint32_t clear = ~(1u << slot);
        for (std::uint32_t k = 0; k < count[slot]; ++k) {
            const Pair pair = open[slot][k];
            slots_of[pair.a] &= clear;
            slots_of[pair.b] &= clear;
            current_slots &= pair.a == current || pair.b == current ? clear : ~0u;
            *out++ = pair;
        }
        for (std::uint32_t k = count[slot]; k < kBatch; ++k) *out++ = Pair{kNoParticle, kNoParticle};
        *out_whole++ = 1;
        count[slot] = 0;
    };
    for (const Pair& pair : std::span<const Pair>(listed, n)) {
        if (pair.a != current) {
            if (current != kNoParticle) slots_of[current] = current_slots;
            current = pair.a;
            current_slots = slots_of[current];
        }
        const std::uint32_t taken = current_slots | slots_of[pair.b];
        if (taken == ~0u) {
            left[left_count++] = pair;
            continue;
        }
        const auto slot = static_cast<std::uint32_t>(std::countr_one(taken));
        open[slot][count[slot]++] = pair;
        current_slots |= 1u << slot;
        slots_of[pair.b] |= 1u << slot;
        if (count[slot] == kBatch) emit(slot);
    }
    if (current != kNoParticle) slots_of[current] = current_slots;
    for (std::uint32_t slot = 0; slot < kSlots; ++slot) {
        if (count[slot] > 0) emit(slot);
    }
    for (std::size_t k = 0; k < left_count; k += kBatch) {
        for (std::size_t lane = 0; lane < kBatch; ++lane)
            *out++ = k + lane < left_count ? left[k + lane] : Pair{kNoParticle, kNoParticle};
        *out_whole++ = 0;
    }
    return static_cast<std::uint32_t>(out_whole - whole_begin);
}

}  // namespace

void PairList::grow(std::uint32_t needed) {
    const std::uint32_t capacity = std::max({needed, capacity_ + capacity_ / 2 + 256, growth_hint_});
    std::unique_ptr<Pair[]> data(new Pair[capacity]);
    std::copy(data_.get(), data_.get() + size_, data.get());
    data_ = std::move(data);
    capacity_ = capacity;
}

void PairLists::build(const SortedParticles& s, const RowGrid& grid, float skin, TaskSystem& tasks) {
    layers_ = grid.layers();
    if (layers_data_.size() < layers_) layers_data_.resize(layers_);
    const std::uint32_t workers = tasks.worker_count();
    if (arenas_.size() < workers) arenas_.resize(workers);
    // A worker takes any share of the layers, up to all of them: an arena
    // that must grow is grown to the most pairs any build has listed, so a
    // steady scene's arenas stop growing whichever layers each worker gets
    // (the totals swing with the skin, so the peak, not the last).
    peak_ = std::max(peak_, total_);
    const auto hint = static_cast<std::uint32_t>(std::min<std::uint64_t>(peak_, ~0u >> 1));
    // Slots of the batches of `hint` pairs dealt over every layer, at most.
    const std::size_t hint_slots = 2 * std::size_t{hint} + std::size_t{layers_} * ((kBatch - 1) * kSlots + 2 * kBatch);
    for (std::uint32_t w = 0; w < workers; ++w) {
        Arena& a = arenas_[w];
        a.listed.clear();
        a.listed.set_growth_hint(hint);
        a.batches = 0;
        refill(a.slots_of, s.particles, 0u);
    }
    tasks.for_each_range(layers_, [&](std::uint32_t layer, std::uint32_t worker) {
        Arena& a = arenas_[worker];
        Layer& l = layers_data_[layer];
        const std::uint32_t begin = a.listed.size();
        const bool radii = s.radius != nullptr;
        if (grid.dense()) {
            radii ? list_layer_dense<true>(s, grid, layer, skin, a.listed)
                  : list_layer_dense<false>(s, grid, layer, skin, a.listed);
        } else {
            radii ? list_layer<true>(s, grid, layer, skin, a.listed)
                  : list_layer<false>(s, grid, layer, skin, a.listed);
        }
        const std::uint32_t n = a.listed.size() - begin;
        const std::size_t first = a.batches;
        const std::size_t slots = first * kBatch + most_slots(n);
        grow_to(a.batched, slots, hint_slots);
        grow_to(a.whole, slots / kBatch + 1, hint_slots / kBatch + 1);
        grow_to(a.left, n, hint);
        const std::uint32_t batches =
            deal_into_batches(a.listed.data() + begin, n, a.slots_of.data(), a.batched.data() + first * kBatch,
                              a.whole.data() + first, a.left.data());
        grow_to(a.incoming, (first + batches) * kBatch, hint_slots);
        l = {worker, static_cast<std::uint32_t>(first), batches, n};
        a.batches += batches;
    });
    total_ = 0;
    for (std::uint32_t layer = 0; layer < layers_; ++layer) total_ += layers_data_[layer].listed;
}

}  // namespace mote::detail
