#pragma once
// The broad phase over world colliders, built per update of one emitter: a
// uniform grid over the colliders' swept boxes, each cell listing the
// colliders whose box meets it. A particle looks up the cells its path's box
// covers and tests only the colliders listed there; planes, which have no
// box, are tested by every particle. So 1,000 colliders spread over a level
// cost a particle the few near it, not 1,000 box tests.

#include <cstdint>
#include <span>
#include <vector>

#include "mote/math.hpp"

#include "world_colliders.hpp"

namespace mote::detail {

class ColliderGrid {
public:
    /// Rebuilds the grid over `colliders` (reusing its memory).
    void build(const std::vector<PlacedCollider>& colliders);

    /// The colliders whose boxes may meet the box [lo, hi], in ascending
    /// order (creation order): a cell's own list when the box is in one cell
    /// (the common case: nothing is copied), else gathered into `scratch`. A
    /// box over too many cells to look up (a very long path) gets every collider.
    std::span<const std::uint32_t> candidates(vec3 lo, vec3 hi, std::vector<std::uint32_t>& scratch) const {
        if (nx_ == 0) return unbounded_;
        const int x0 = cell_of(lo.x, origin_.x, nx_), x1 = cell_of(hi.x, origin_.x, nx_);
        const int y0 = cell_of(lo.y, origin_.y, ny_), y1 = cell_of(hi.y, origin_.y, ny_);
        const int z0 = cell_of(lo.z, origin_.z, nz_), z1 = cell_of(hi.z, origin_.z, nz_);
        if (x1 < 0 || y1 < 0 || z1 < 0 || x0 >= nx_ || y0 >= ny_ || z0 >= nz_) return unbounded_;  // outside
        if (x0 == x1 && y0 == y1 && z0 == z1 && unbounded_.empty()) {
            const std::size_t c = (std::size_t(z0) * std::size_t(ny_) + std::size_t(y0)) * std::size_t(nx_) + x0;
            return {items_.data() + start_[c], items_.data() + start_[c + 1]};
        }
        return gather(x0, x1, y0, y1, z0, z1, scratch);
    }

    /// Whether the box [lo, hi] may meet a collider (a plane, a cell that
    /// lists one, or more than one cell), without a branch: the filter every
    /// particle goes through before candidates().
    bool may_touch(vec3 lo, vec3 hi) const {
        if (nx_ == 0) return !unbounded_.empty();
        const int x0 = cell_of(lo.x, origin_.x, nx_), x1 = cell_of(hi.x, origin_.x, nx_);
        const int y0 = cell_of(lo.y, origin_.y, ny_), y1 = cell_of(hi.y, origin_.y, ny_);
        const int z0 = cell_of(lo.z, origin_.z, nz_), z1 = cell_of(hi.z, origin_.z, nz_);
        const bool inside = (x1 >= 0) & (y1 >= 0) & (z1 >= 0) & (x0 < nx_) & (y0 < ny_) & (z0 < nz_);
        const bool single = (x0 == x1) & (y0 == y1) & (z0 == z1);
        const auto at = [](int v, int n) { return std::size_t(v < 0 ? 0 : (v >= n ? n - 1 : v)); };
        const std::size_t c = (at(z0, nz_) * std::size_t(ny_) + at(y0, ny_)) * std::size_t(nx_) + at(x0, nx_);
        const bool planes = !unbounded_.empty(), listed = occupied_[c] != 0;
        return planes | (inside & ((!single) | listed));
    }

    /// The most a gather can write into candidates()' scratch before it
    /// removes duplicates: a scratch of that capacity never grows.
    std::size_t scratch_capacity() const { return scratch_capacity_; }

    /// Whether collider k's swept box meets [lo, hi] (kept here, packed, for the lookups).
    bool meets(std::uint32_t k, vec3 lo, vec3 hi) const {
        const Aabb& b = boxes_[k];
        return (lo.x <= b.max.x) & (hi.x >= b.min.x) & (lo.y <= b.max.y) & (hi.y >= b.min.y) & (lo.z <= b.max.z) &
               (hi.z >= b.min.z);
    }

private:
    int cell_of(float v, float o, int n) const {
        const float f = (v - o) * inverse_cell_;
        return f < 0.0f ? -1 : (f >= float(n) ? n : int(f));
    }
    std::span<const std::uint32_t> gather(int x0, int x1, int y0, int y1, int z0, int z1,
                                          std::vector<std::uint32_t>& out) const;

    std::vector<std::uint32_t> unbounded_;  // planes: every particle meets them
    std::vector<std::uint32_t> start_;      // per cell, into items_ (one more than the cells)
    std::vector<std::uint32_t> items_;      // collider indices, ascending in each cell
    std::vector<std::uint32_t> all_;        // 0 .. n-1
    std::vector<std::uint8_t> occupied_;    // per cell: 1 if it lists a collider
    std::size_t scratch_capacity_ = 0;
    std::vector<Aabb> boxes_;             // per collider: its swept box
    std::vector<float> widths_;           // scratch of build()
    std::vector<std::uint32_t> cursors_;  // scratch of build(): per cell, where its next item goes
    vec3 origin_{0.0f};
    float inverse_cell_ = 0.0f;
    int nx_ = 0, ny_ = 0, nz_ = 0;
};

}  // namespace mote::detail
