#include "solvers/grid.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "mote/tasks.hpp"
#include "random.hpp"

namespace mote::detail {
namespace {

constexpr std::uint32_t kDead = ~0u;
constexpr std::uint32_t kRangeSize = 4096;  // particles per parallel range: fixed, whatever the thread count
constexpr std::int64_t kAxisOffset = std::int64_t{1} << (CellGrid::kAxisBits - 1);
constexpr std::uint64_t kAxisMask = (std::uint64_t{1} << CellGrid::kAxisBits) - 1;

std::uint64_t axis_cell(float coordinate, float inverse_cell) {
    const float c = std::floor(coordinate * inverse_cell);
    // Clamped so far-away (or non-finite) particles land in the outermost
    // cells: still checked exactly, only less efficiently.
    const float lo = -float(kAxisOffset), hi = float(kAxisOffset - 1);
    const float clamped = std::isnan(c) ? 0.0f : std::min(std::max(c, lo), hi);
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(clamped) + kAxisOffset);
}

std::uint64_t pack(std::uint64_t ux, std::uint64_t uy, std::uint64_t uz) {
    return ux | (uy << CellGrid::kAxisBits) | (uz << (2 * CellGrid::kAxisBits));
}

std::uint32_t colour_of(std::uint64_t key) {
    const std::uint64_t ux = key & kAxisMask, uy = (key >> CellGrid::kAxisBits) & kAxisMask,
                        uz = key >> (2 * CellGrid::kAxisBits);
    return static_cast<std::uint32_t>(ux % 3 + 3 * (uy % 3) + 9 * (uz % 3));
}

}  // namespace

const std::array<std::array<int, 3>, 13>& CellGrid::forward_offsets() {
    static const std::array<std::array<int, 3>, 13> offsets = [] {
        std::array<std::array<int, 3>, 13> o{};
        int n = 0;
        for (int dz = -1; dz <= 1; ++dz) {
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const bool forward = dz > 0 || (dz == 0 && (dy > 0 || (dy == 0 && dx > 0)));
                    if (forward) o[n++] = {dx, dy, dz};
                }
            }
        }
        return o;
    }();
    return offsets;
}

// The bucket of a cell is its coordinates wrapped into a tile of 2^k cells
// (x fastest), shifted by a hash of which tile it is in. Within a tile,
// neighbouring cells get neighbouring buckets, so sorting by bucket lays
// neighbours out close in memory; the hashed shift keeps the cells of
// different tiles from piling into the same buckets when the particles spread
// over more than one tile (a plain wrap would stack every tile on the same
// buckets). The cell key tells apart the cells that still share a bucket.
std::uint32_t CellGrid::bucket(std::uint64_t key) const {
    const std::uint64_t ux = key & kAxisMask, uy = (key >> kAxisBits) & kAxisMask, uz = key >> (2 * kAxisBits);
    const std::uint64_t within = (ux & wrap_mask_[0]) | ((uy & wrap_mask_[1]) << wrap_shift_[0]) |
                                 ((uz & wrap_mask_[2]) << wrap_shift_[1]);
    const std::uint64_t tile = pack(ux >> wrap_shift_[0], uy >> (wrap_shift_[1] - wrap_shift_[0]), uz >> wrap_bits_z_);
    return static_cast<std::uint32_t>((within + mix64(tile)) & bucket_mask_);
}

void CellGrid::build(const CollisionParticles& p, float cell_size, TaskSystem& tasks) {
    const std::uint32_t n = p.count;
    inverse_cell_ = 1.0f / cell_size;
    // Twice as many buckets as particles keeps most buckets to one cell.
    const std::uint32_t buckets = std::bit_ceil(std::max<std::uint32_t>(2 * n, 64));
    const int bits = std::countr_zero(buckets);
    const int bx = (bits + 2) / 3, by = (bits + 1) / 3, bz = bits / 3;
    bucket_mask_ = buckets - 1;
    wrap_mask_ = {(1ull << bx) - 1, (1ull << by) - 1, (1ull << bz) - 1};
    wrap_shift_ = {bx, bx + by};
    wrap_bits_z_ = bz;
    keys_.resize(n);
    bucket_of_.resize(n);

    // Cell keys and buckets: independent per particle.
    const std::uint32_t ranges = (n + kRangeSize - 1) / kRangeSize;
    tasks.for_each_range(ranges, [&](std::uint32_t range, std::uint32_t) {
        const std::uint32_t begin = range * kRangeSize, end = std::min(n, begin + kRangeSize);
        for (std::uint32_t i = begin; i < end; ++i) {
            const std::uint64_t key = pack(axis_cell(p.x[i], inverse_cell_), axis_cell(p.y[i], inverse_cell_),
                                           axis_cell(p.z[i], inverse_cell_));
            keys_[i] = key;
            bucket_of_[i] = p.dead[i] ? kDead : bucket(key);
        }
    });

    // Counting sort by bucket; stable, so equal buckets keep index order.
    bucket_start_.assign(buckets + 1, 0);
    for (std::uint32_t i = 0; i < n; ++i) {
        if (bucket_of_[i] != kDead) ++bucket_start_[bucket_of_[i] + 1];
    }
    for (std::uint32_t b = 0; b < buckets; ++b) bucket_start_[b + 1] += bucket_start_[b];
    const std::uint32_t live = bucket_start_[buckets];
    order_.resize(live);
    {
        std::vector<std::uint32_t>& cursor = bucket_runs_;  // reused as scratch before it holds runs
        cursor.assign(bucket_start_.begin(), bucket_start_.end() - 1);
        for (std::uint32_t i = 0; i < n; ++i) {
            if (bucket_of_[i] != kDead) order_[cursor[bucket_of_[i]]++] = i;
        }
    }

    // Within a bucket, group by cell (buckets hold a few particles: insertion sort, stable).
    runs_.clear();
    bucket_runs_.assign(buckets + 1, 0);
    for (std::uint32_t b = 0; b < buckets; ++b) {
        const std::uint32_t begin = bucket_start_[b], end = bucket_start_[b + 1];
        for (std::uint32_t k = begin + 1; k < end; ++k) {
            const std::uint32_t moving = order_[k];
            const std::uint64_t key = keys_[moving];
            std::uint32_t j = k;
            while (j > begin && keys_[order_[j - 1]] > key) {
                order_[j] = order_[j - 1];
                --j;
            }
            order_[j] = moving;
        }
        bucket_runs_[b] = static_cast<std::uint32_t>(runs_.size());
        for (std::uint32_t k = begin; k < end;) {
            const std::uint64_t key = keys_[order_[k]];
            std::uint32_t e = k + 1;
            while (e < end && keys_[order_[e]] == key) ++e;
            runs_.push_back({key, k, e});
            k = e;
        }
    }
    bucket_runs_[buckets] = static_cast<std::uint32_t>(runs_.size());
    // One bit per bucket, small enough to stay in cache: most neighbour
    // lookups are for empty cells and end here without touching the runs.
    occupied_.assign((buckets + 63) / 64, 0);
    for (std::uint32_t b = 0; b < buckets; ++b) {
        if (bucket_runs_[b + 1] != bucket_runs_[b]) occupied_[b >> 6] |= std::uint64_t{1} << (b & 63);
    }

    // Group runs by colour (counting sort again, stable).
    colour_begin_.fill(0);
    for (const Run& r : runs_) ++colour_begin_[colour_of(r.key) + 1];
    for (std::uint32_t c = 0; c < kColours; ++c) colour_begin_[c + 1] += colour_begin_[c];
    colour_runs_.resize(runs_.size());
    std::array<std::uint32_t, kColours> cursor{};
    std::copy(colour_begin_.begin(), colour_begin_.end() - 1, cursor.begin());
    for (std::uint32_t r = 0; r < runs_.size(); ++r) colour_runs_[cursor[colour_of(runs_[r].key)]++] = r;
}

const CellGrid::Run* CellGrid::neighbour(std::uint64_t key, int dx, int dy, int dz) const {
    const std::int64_t ux = std::int64_t(key & kAxisMask) + dx;
    const std::int64_t uy = std::int64_t((key >> kAxisBits) & kAxisMask) + dy;
    const std::int64_t uz = std::int64_t(key >> (2 * kAxisBits)) + dz;
    constexpr std::int64_t limit = std::int64_t{1} << kAxisBits;
    if (ux < 0 || uy < 0 || uz < 0 || ux >= limit || uy >= limit || uz >= limit) return nullptr;
    const std::uint64_t wanted = pack(std::uint64_t(ux), std::uint64_t(uy), std::uint64_t(uz));
    const std::uint32_t b = bucket(wanted);
    if ((occupied_[b >> 6] >> (b & 63) & 1) == 0) return nullptr;
    for (std::uint32_t r = bucket_runs_[b]; r < bucket_runs_[b + 1]; ++r) {
        if (runs_[r].key == wanted) return &runs_[r];
    }
    return nullptr;
}

}  // namespace mote::detail
