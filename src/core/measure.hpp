#pragma once
// Per-update measurements of an emitter's particles: the thesis's max distance
// and max speed (kept squared until the end, as the thesis did) and the bounds,
// taken by the last pass of an update's motion (free_update.cpp, contact_passes.cpp).

#include "mote/math.hpp"

#include "particle_pool.hpp"

namespace mote::detail {

struct Extent {
    float max_distance2 = 0.0f;  // from `origin`
    float max_speed2 = 0.0f;
    Aabb box;  // of the positions; empty pool: min > max
};

/// The world-space box of a simulation-space box under `transform`.
Aabb transform_box(const Aabb& box, const Transform& transform);

/// The overlap of two boxes (empty if they do not meet).
Aabb intersect(const Aabb& a, const Aabb& b);

}  // namespace mote::detail
