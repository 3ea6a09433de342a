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

#include "kernels.hpp"
#include "world_colliders.hpp"

namespace mote::detail {

/// One update's paths as the filter reads them: each particle went from
/// (sx, sy, sz) to (x, y, z), a sphere of its radius. With `ux` set, from
/// (sx, sy, sz) - (ux, uy, uz) * back instead (a substep's start, as
/// project_world computes it).
struct PathColumns {
    const float* sx = nullptr;
    const float* sy = nullptr;
    const float* sz = nullptr;
    const float* x = nullptr;
    const float* y = nullptr;
    const float* z = nullptr;
    ColumnRef radius;
    const std::uint8_t* dead = nullptr;  // null: every particle is live
    const float* ux = nullptr;
    const float* uy = nullptr;
    const float* uz = nullptr;
    float back = 0.0f;
};

/// The map near_paths() reads: columns over x and z, finer than the grid's
/// cells, each holding the span in y of the colliders' boxes a path's box
/// may meet when its low corner (x, z) lies in the column and it is at most
/// `limit` wide in x and z: those whose boxes cover the column or the one
/// just past it on each axis. Padded by one column below the colliders'
/// span, so a low corner just under it has a column too. Empty columns hold
/// an empty span (+inf, -inf).
struct NearMap {
    std::vector<float> low, high;  // per column, x fastest
    vec3 origin{0.0f};
    float inverse_cell = 0.0f;
    float limit = 0.0f;          // paths wider in x or z are always near
    float nx = 0.0f, nz = 0.0f;  // columns over the span, per axis (the padded have one more)
    std::uint32_t px = 0;        // padded columns along x
    bool everything = true;      // a plane (or no box): every live particle is near
};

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

    /// The filter every particle of an update goes through before
    /// candidates(): flags[i - begin] is 1 for each live particle of
    /// [begin, end) whose path's box may meet a collider's, 0 for the others
    /// (never 0 for one that meets). One pass without branches over the
    /// columns, vectorised, against a bitmap of the cells near a collider.
    void near_paths(const PathColumns& paths, std::uint32_t begin, std::uint32_t end, std::uint32_t* flags) const;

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
    void build_near(const std::vector<PlacedCollider>& colliders, const Aabb& span, float cell);

    NearMap near_;
    std::vector<Aabb> boxes_;             // per collider: its swept box
    std::vector<float> widths_;           // scratch of build()
    std::vector<std::uint32_t> cursors_;  // scratch of build(): per cell, where its next item goes
    vec3 origin_{0.0f};
    float inverse_cell_ = 0.0f;
    int nx_ = 0, ny_ = 0, nz_ = 0;
};

}  // namespace mote::detail
