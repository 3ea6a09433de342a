#include "collider_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "select.hpp"
#include "simd.hpp"

#if MOTE_HAS_AVX2_KERNELS
#include <immintrin.h>
#endif

namespace mote::detail {
namespace {

#define MOTE_KERNEL_FILE "collider_near_kernel.inl"
#include "kernel_variants.inl"

using NearFn = void (*)(const NearMap&, const PathColumns&, std::uint32_t, std::uint32_t, std::uint32_t*);

#if MOTE_HAS_AVX2_KERNELS
// near_pass_avx2 by hand, eight particles at a time: GCC 12 emulates the
// two column lookups with scalar loads; AVX2's gathers are faster. The same
// operations, in the same order, as the kernel (min_ps(b, a) is lesser(a, b),
// max_ps(b, a) is greater(a, b)): the same flags. The kernel does the tail.
template <bool RadiusColumn, bool Dead, bool Back>
__attribute__((target("avx2"))) void near_pass_gather(const NearMap& m, const PathColumns& p, std::uint32_t begin,
                                                      std::uint32_t end, std::uint32_t* flags) {
    const __m256 inv = _mm256_set1_ps(m.inverse_cell), limit = _mm256_set1_ps(m.limit);
    const __m256 ox = _mm256_set1_ps(m.origin.x), oz = _mm256_set1_ps(m.origin.z);
    const __m256 nx = _mm256_set1_ps(m.nx), nz = _mm256_set1_ps(m.nz), minus_one = _mm256_set1_ps(-1.0f);
    const __m256 back = _mm256_set1_ps(p.back), radius_constant = _mm256_set1_ps(p.radius.constant);
    const __m256i px = _mm256_set1_epi32(int(m.px)), one = _mm256_set1_epi32(1);
    std::uint32_t i = begin;
    for (; i + 8 <= end; i += 8) {
        const __m256 r = RadiusColumn ? _mm256_loadu_ps(p.radius.data + i) : radius_constant;
        __m256 ax = _mm256_loadu_ps(p.sx + i), ay = _mm256_loadu_ps(p.sy + i), az = _mm256_loadu_ps(p.sz + i);
        if constexpr (Back) {  // (a lambda would not be compiled for AVX2)
            ax = _mm256_sub_ps(ax, _mm256_mul_ps(_mm256_loadu_ps(p.ux + i), back));
            ay = _mm256_sub_ps(ay, _mm256_mul_ps(_mm256_loadu_ps(p.uy + i), back));
            az = _mm256_sub_ps(az, _mm256_mul_ps(_mm256_loadu_ps(p.uz + i), back));
        }
        const __m256 bx = _mm256_loadu_ps(p.x + i), by = _mm256_loadu_ps(p.y + i), bz = _mm256_loadu_ps(p.z + i);
        const __m256 lox = _mm256_sub_ps(_mm256_min_ps(bx, ax), r), hix = _mm256_add_ps(_mm256_max_ps(bx, ax), r);
        const __m256 loy = _mm256_sub_ps(_mm256_min_ps(by, ay), r), hiy = _mm256_add_ps(_mm256_max_ps(by, ay), r);
        const __m256 loz = _mm256_sub_ps(_mm256_min_ps(bz, az), r), hiz = _mm256_add_ps(_mm256_max_ps(bz, az), r);
        const __m256 wide = _mm256_or_ps(_mm256_cmp_ps(_mm256_sub_ps(hix, lox), limit, _CMP_GT_OQ),
                                         _mm256_cmp_ps(_mm256_sub_ps(hiz, loz), limit, _CMP_GT_OQ));
        const __m256 fx = _mm256_mul_ps(_mm256_sub_ps(lox, ox), inv), fz = _mm256_mul_ps(_mm256_sub_ps(loz, oz), inv);
        const __m256 in =
            _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(fx, minus_one, _CMP_GE_OQ), _mm256_cmp_ps(fx, nx, _CMP_LT_OQ)),
                          _mm256_and_ps(_mm256_cmp_ps(fz, minus_one, _CMP_GE_OQ), _mm256_cmp_ps(fz, nz, _CMP_LT_OQ)));
        const __m256 cx = _mm256_and_ps(in, fx), cz = _mm256_and_ps(in, fz);
        const __m256i tx = _mm256_cvttps_epi32(cx), tz = _mm256_cvttps_epi32(cz);
        // floor + 1: the truncation, less one where it rounded up (the mask is -1 there).
        const __m256i lx = _mm256_add_epi32(
            _mm256_add_epi32(tx, _mm256_castps_si256(_mm256_cmp_ps(cx, _mm256_cvtepi32_ps(tx), _CMP_LT_OQ))), one);
        const __m256i lz = _mm256_add_epi32(
            _mm256_add_epi32(tz, _mm256_castps_si256(_mm256_cmp_ps(cz, _mm256_cvtepi32_ps(tz), _CMP_LT_OQ))), one);
        const __m256i column = _mm256_add_epi32(_mm256_mullo_epi32(lz, px), lx);
        const __m256 high = _mm256_i32gather_ps(m.high.data(), column, 4);
        const __m256 low = _mm256_i32gather_ps(m.low.data(), column, 4);
        const __m256 meets = _mm256_and_ps(_mm256_cmp_ps(loy, high, _CMP_LE_OQ), _mm256_cmp_ps(hiy, low, _CMP_GE_OQ));
        __m256i flag = _mm256_castps_si256(_mm256_or_ps(wide, _mm256_and_ps(in, meets)));
        if constexpr (Dead) {
            std::int64_t eight;
            std::memcpy(&eight, p.dead + i, 8);
            const __m256i dead = _mm256_cvtepu8_epi32(_mm_cvtsi64_si128(eight));
            flag = _mm256_andnot_si256(_mm256_cmpgt_epi32(dead, _mm256_setzero_si256()), flag);
        }
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(flags + (i - begin)), _mm256_and_si256(flag, one));
    }
    if (i < end) near_pass_avx2<RadiusColumn, Dead, Back>(m, p, i, end, flags + (i - begin));
}
#endif

template <bool RadiusColumn, bool Dead, bool Back>
NearFn near_kernel() {
#if MOTE_HAS_AVX2_KERNELS
    if (simd() == Simd::avx2) return &near_pass_gather<RadiusColumn, Dead, Back>;
#endif
    return &near_pass_sse2<RadiusColumn, Dead, Back>;
}

template <bool RadiusColumn, bool Dead>
NearFn near_kernel(bool back) {
    return back ? near_kernel<RadiusColumn, Dead, true>() : near_kernel<RadiusColumn, Dead, false>();
}

// The near map's columns: a quarter of the grid's cells wide (a path's box
// a few centimetres wide then passes few particles beside a collider),
// coarser if that makes more than fit a core's cache. Paths wider than
// `limit` of a column are all near; the margin under a column keeps rounding
// in the column arithmetic from putting a box's high corner two columns past
// its low one.
constexpr double kMaxNearColumns = double(1u << 16);
constexpr float kNearColumnsPerGridCell = 4.0f;
constexpr float kNearLimit = 0.75f;

// Cells of the grid at most, and cells one lookup may visit before it takes
// every collider instead (a path long enough to cross that many is rare).
constexpr std::uint32_t kMaxCells = 1u << 15;
constexpr std::uint32_t kMaxLookupCells = 64;

bool bounded(const Aabb& b) {
    return std::isfinite(b.min.x) && std::isfinite(b.min.y) && std::isfinite(b.min.z) && std::isfinite(b.max.x) &&
           std::isfinite(b.max.y) && std::isfinite(b.max.z);
}

}  // namespace

void ColliderGrid::build(const std::vector<PlacedCollider>& colliders) {
    unbounded_.clear();
    start_.clear();
    items_.clear();
    occupied_.clear();
    all_.resize(colliders.size());
    for (std::uint32_t k = 0; k < all_.size(); ++k) all_[k] = k;  // what a lookup over too many cells gets
    nx_ = ny_ = nz_ = 0;
    Aabb span{vec3{INFINITY}, vec3{-INFINITY}};
    widths_.clear();
    boxes_.resize(colliders.size());
    for (std::uint32_t k = 0; k < colliders.size(); ++k) {
        const Aabb& b = colliders[k].bounds;
        boxes_[k] = b;
        if (!bounded(b)) {
            unbounded_.push_back(k);
            continue;
        }
        span.min = glm::min(span.min, b.min), span.max = glm::max(span.max, b.max);
        const vec3 size = b.max - b.min;
        widths_.push_back(std::max(size.x, std::max(size.y, size.z)));
    }
    near_.everything = true;
    if (widths_.empty()) return;
    // Cells as wide as the median collider (a cell lists few colliders, a
    // collider covers few cells), coarser if that makes too many.
    std::nth_element(widths_.begin(), widths_.begin() + widths_.size() / 2, widths_.end());
    const vec3 size = glm::max(span.max - span.min, vec3{1e-6f});
    float cell = std::max(widths_[widths_.size() / 2], 1e-4f);
    const auto count = [&](float c) {
        return double(std::ceil(size.x / c)) * double(std::ceil(size.y / c)) * double(std::ceil(size.z / c));
    };
    while (count(cell) > kMaxCells) cell *= 1.5f;
    origin_ = span.min;
    inverse_cell_ = 1.0f / cell;
    nx_ = std::max(1, int(std::ceil(size.x / cell)));
    ny_ = std::max(1, int(std::ceil(size.y / cell)));
    nz_ = std::max(1, int(std::ceil(size.z / cell)));
    const std::size_t cells = std::size_t(nx_) * std::size_t(ny_) * std::size_t(nz_);
    // Counting sort of (cell, collider) pairs: count, prefix sums, fill.
    start_.assign(cells + 1, 0);
    auto each_cell = [&](const Aabb& b, auto&& f) {
        const auto lo = [&](float v, float o, int n) { return std::clamp(int((v - o) * inverse_cell_), 0, n - 1); };
        const int x0 = lo(b.min.x, origin_.x, nx_), x1 = lo(b.max.x, origin_.x, nx_);
        const int y0 = lo(b.min.y, origin_.y, ny_), y1 = lo(b.max.y, origin_.y, ny_);
        const int z0 = lo(b.min.z, origin_.z, nz_), z1 = lo(b.max.z, origin_.z, nz_);
        for (int z = z0; z <= z1; ++z) {
            for (int y = y0; y <= y1; ++y) {
                for (int x = x0; x <= x1; ++x) f((std::size_t(z) * std::size_t(ny_) + std::size_t(y)) * nx_ + x);
            }
        }
    };
    for (std::uint32_t k = 0; k < colliders.size(); ++k) {
        if (bounded(colliders[k].bounds)) each_cell(colliders[k].bounds, [&](std::size_t c) { ++start_[c + 1]; });
    }
    for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
    items_.resize(start_[cells]);
    std::vector<std::uint32_t>& fill = cursors_;
    fill.assign(start_.begin(), start_.end() - 1);
    for (std::uint32_t k = 0; k < colliders.size(); ++k) {
        if (bounded(colliders[k].bounds)) each_cell(colliders[k].bounds, [&](std::size_t c) { items_[fill[c]++] = k; });
    }
    occupied_.resize(cells);
    std::uint32_t fullest = 0;
    for (std::size_t c = 0; c < cells; ++c) {
        occupied_[c] = start_[c + 1] > start_[c] ? 1 : 0;
        fullest = std::max(fullest, start_[c + 1] - start_[c]);
    }
    scratch_capacity_ = unbounded_.size() + std::size_t{kMaxLookupCells} * fullest;
    build_near(colliders, span, cell);
}

void ColliderGrid::build_near(const std::vector<PlacedCollider>& colliders, const Aabb& span, float grid_cell) {
    NearMap& m = near_;
    m.everything = !unbounded_.empty();
    if (m.everything) return;
    const vec3 size = span.max - span.min;
    float cell = grid_cell / kNearColumnsPerGridCell;
    // Columns over the span per axis: the column of the span's high corner, plus one.
    const auto columns = [&](float extent, float inverse) { return std::floor(extent * inverse) + 1.0f; };
    const auto padded = [&](float c) {
        return double(columns(size.x, 1.0f / c) + 1.0f) * double(columns(size.z, 1.0f / c) + 1.0f);
    };
    while (padded(cell) > kMaxNearColumns) cell *= 1.25f;
    m.origin = span.min;
    m.inverse_cell = 1.0f / cell;
    m.limit = kNearLimit * cell;
    m.nx = columns(size.x, m.inverse_cell), m.nz = columns(size.z, m.inverse_cell);
    m.px = std::uint32_t(m.nx) + 1;
    const std::uint32_t pz = std::uint32_t(m.nz) + 1;
    m.low.assign(std::size_t(m.px) * pz, INFINITY);
    m.high.assign(std::size_t(m.px) * pz, -INFINITY);
    // A box's columns on one axis, as the kernel computes a low corner's (the
    // same operations, monotonic: a box that meets this one has its low
    // corner at most one column below this one's first), shifted by the padding.
    const auto first = [&](float v, float o) { return std::uint32_t((v - o) * m.inverse_cell); };
    for (const PlacedCollider& c : colliders) {
        const Aabb& b = c.bounds;
        const std::uint32_t x0 = first(b.min.x, m.origin.x), x1 = std::min(first(b.max.x, m.origin.x) + 1, m.px - 1);
        const std::uint32_t z0 = first(b.min.z, m.origin.z), z1 = std::min(first(b.max.z, m.origin.z) + 1, pz - 1);
        for (std::uint32_t z = z0; z <= z1; ++z) {
            for (std::size_t k = std::size_t(z) * m.px + x0; k <= std::size_t(z) * m.px + x1; ++k) {
                m.low[k] = std::min(m.low[k], b.min.y), m.high[k] = std::max(m.high[k], b.max.y);
            }
        }
    }
}

void ColliderGrid::near_paths(const PathColumns& paths, std::uint32_t begin, std::uint32_t end,
                              std::uint32_t* flags) const {
    if (near_.everything) {
        for (std::uint32_t i = begin; i < end; ++i) flags[i - begin] = paths.dead == nullptr || paths.dead[i] == 0;
        return;
    }
    const bool column = paths.radius.data != nullptr, dead = paths.dead != nullptr, back = paths.ux != nullptr;
    const NearFn fn = column ? (dead ? near_kernel<true, true>(back) : near_kernel<true, false>(back))
                             : (dead ? near_kernel<false, true>(back) : near_kernel<false, false>(back));
    fn(near_, paths, begin, end, flags);
}

std::span<const std::uint32_t> ColliderGrid::gather(int x0, int x1, int y0, int y1, int z0, int z1,
                                                    std::vector<std::uint32_t>& out) const {
    x0 = std::max(x0, 0), y0 = std::max(y0, 0), z0 = std::max(z0, 0);
    x1 = std::min(x1, nx_ - 1), y1 = std::min(y1, ny_ - 1), z1 = std::min(z1, nz_ - 1);
    const std::uint64_t cells = std::uint64_t(x1 - x0 + 1) * std::uint64_t(y1 - y0 + 1) * std::uint64_t(z1 - z0 + 1);
    if (cells > kMaxLookupCells) return all_;
    out.assign(unbounded_.begin(), unbounded_.end());
    for (int z = z0; z <= z1; ++z) {
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                const std::size_t c = (std::size_t(z) * std::size_t(ny_) + std::size_t(y)) * std::size_t(nx_) + x;
                out.insert(out.end(), items_.begin() + start_[c], items_.begin() + start_[c + 1]);
            }
        }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

}  // namespace mote::detail
