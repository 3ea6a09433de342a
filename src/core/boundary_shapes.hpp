#pragma once
// The geometry of the three boundaries, shared by the fused pass of
// particles without inter-collisions (free_update.cpp, which bounces within
// the update by mirroring) and the substeps of particles with them
// (contact_passes.cpp, which projects positions and bounces in the velocity
// pass). A particle's collider radius counts: it is kept `r` inside.

#include <algorithm>
#include <cmath>

#include "mote/emitter_desc.hpp"

#include "select.hpp"

namespace mote::detail {

/// The plane's unit normal; +y if the stored normal is zero.
inline vec3 plane_unit_normal(const Boundary& b) {
    const float length = glm::length(b.plane_normal);
    return length > 0.0f ? b.plane_normal / length : vec3{0.0f, 1.0f, 0.0f};
}

/// Signed distance of a centre from the plane, less the radius: < 0 outside.
inline float plane_clearance(vec3 n, float distance, float px, float py, float pz, float r) {
    return n.x * px + n.y * py + n.z * pz - (distance + r);
}

/// How far a centre may be from the sphere's centre.
inline float sphere_room(const Boundary& b, float r) { return greater(0.0f, b.sphere_radius - r); }

/// The range a centre may take along one box axis (never empty).
struct AxisRange {
    float lo, hi;
};
inline AxisRange box_axis_range(float box_min, float box_max, float r) {
    const float lo = box_min + r;
    return {lo, greater(box_max - r, lo)};
}

}  // namespace mote::detail
