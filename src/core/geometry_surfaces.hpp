#pragma once
// The surfaces of the shapes that are data (heightfields, triangle meshes):
// the distance from a point and the normal there, found by visiting only the
// part of the shape within reach of the point (the heightfield's nearby
// cells, the mesh's hierarchy nodes closer than the best triangle so far).
// No allocation: a query is a few loops over the shape's own arrays.

#include "mote/collider_geometry.hpp"
#include "mote/math.hpp"

namespace mote::detail {

/// The closest surface: its signed distance and outward unit normal.
struct SurfacePoint {
    float distance = 0.0f;
    vec3 normal{0.0f, 1.0f, 0.0f};
};

/// The closest point to p of the triangle (a, b, c) (Ericson, "Real-Time
/// Collision Detection", 5.1.5).
vec3 closest_on_triangle(vec3 p, vec3 a, vec3 b, vec3 c);

/// Signed: negative under the surface within the footprint. Exact within
/// about two cells of the surface; farther, a lower bound (never more than
/// the true distance), so a march by it never steps through.
SurfacePoint heightfield_surface(const HeightfieldShape& h, vec3 p);

/// Unsigned (a two-sided surface): the distance to the nearest triangle and
/// the normal towards p's side.
SurfacePoint mesh_surface(const TriangleMesh& m, vec3 p);

}  // namespace mote::detail
