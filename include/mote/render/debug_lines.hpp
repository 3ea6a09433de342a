#pragma once
/// Debug geometry as coloured line segments, built on the CPU: the boundary,
/// the spawn shape, bounds, the ground grid and axes. GL-free, so it is tested
/// without a context and an editor with another renderer can reuse it.
/// Everything is appended in world space.

#include <vector>

#include "mote/collider.hpp"
#include "mote/emitter_desc.hpp"
#include "mote/math.hpp"
#include "mote/render/view_desc.hpp"
#include "mote/volume.hpp"

namespace mote::render {

struct LineVertex {
    vec3 position{0.0f};  ///< world space (unit: m)
    vec3 color{1.0f};     ///< linear RGB
};

/// Line segments: vertices 2k and 2k+1 make segment k. Cleared and refilled
/// every frame; its capacity is kept, so a steady scene allocates nothing.
struct LineList {
    std::vector<LineVertex> vertices;
    void clear() { vertices.clear(); }
    void add(vec3 a, vec3 b, vec3 color) {
        vertices.push_back({a, color});
        vertices.push_back({b, color});
    }
    std::size_t segments() const { return vertices.size() / 2; }
};

/// The colours debug drawing uses, so tests and docs can name them.
/// Debug colours are as shown on screen (sRGB): the line shader decodes them
/// when the output encodes, so they look the same with either output.
namespace debug_colors {
inline constexpr vec3 boundary{1.0f, 0.45f, 0.1f};
inline constexpr vec3 spawn_shape{0.2f, 0.9f, 1.0f};
inline constexpr vec3 bounds{1.0f, 1.0f, 0.3f};
inline constexpr vec3 collider{0.6f, 1.0f, 0.4f};
inline constexpr vec3 world_collider{0.85f, 0.5f, 1.0f};
inline constexpr vec3 kill_volume{1.0f, 0.25f, 0.3f};
inline constexpr vec3 trigger_volume{0.3f, 1.0f, 0.8f};
inline constexpr vec3 grid{0.42f, 0.43f, 0.47f};
inline constexpr vec3 axis_x{0.95f, 0.2f, 0.2f};
inline constexpr vec3 axis_y{0.2f, 0.9f, 0.2f};
inline constexpr vec3 axis_z{0.25f, 0.4f, 1.0f};
}  // namespace debug_colors

/// Segments used for circles and for each circle of a wire sphere.
inline constexpr int kCircleSegments = 48;

/// Maps points of the simulation space to the world: the emitter's transform
/// for local emitters, identity for global ones.
struct SpaceToWorld {
    Transform transform;  ///< identity for global space
    vec3 point(vec3 p) const { return transform.position + transform.orientation * p; }
    vec3 direction(vec3 d) const { return transform.orientation * d; }
};
SpaceToWorld space_to_world(SimulationSpace space, const Transform& emitter_transform);

void add_circle(LineList& lines, vec3 center, vec3 normal, float radius, vec3 color);
/// Three great circles, one about each axis of `frame`.
void add_wire_sphere(LineList& lines, const SpaceToWorld& frame, vec3 center, float radius, vec3 color);
/// A box from its corners in `frame`'s space (so a local box turns with its emitter).
void add_box(LineList& lines, const SpaceToWorld& frame, vec3 min, vec3 max, vec3 color);
void add_aabb(LineList& lines, const Aabb& box, vec3 color);
/// A square grid patch on a plane, centred on `center`, lines `spacing` apart.
void add_grid(LineList& lines, vec3 center, vec3 normal, float half_size, float spacing, vec3 color);
void add_axes(LineList& lines, float length);

/// The boundary in world space: a grid patch for planes (centred on the point
/// of the plane nearest the emitter), a wire sphere, or a box.
void add_boundary(LineList& lines, const Boundary& boundary, const SpaceToWorld& frame, float plane_patch_half_size);
/// The most segments one heightfield or mesh collider draws: a larger grid
/// draws every nth grid line, a larger mesh every nth triangle.
inline constexpr std::size_t kMaxColliderDebugLines = 30000;

/// A world collider (mote/collider.hpp) where `transform` puts it: a grid
/// patch and its normal for a plane, a wire sphere, a box, a capsule's two
/// end circles joined by four lines, each cap a cross of half circles, a
/// heightfield's grid lines, a mesh's triangle edges.
void add_world_collider(LineList& lines, const ColliderDesc& collider, const Transform& transform,
                        float plane_patch_half_size);
/// A kill or trigger volume (mote/volume.hpp) where its transform puts it: a
/// wire sphere, a box, or a capsule's end spheres joined by four lines.
void add_volume(LineList& lines, const SceneVolume& volume);
/// The spawn shape, placed by the emitter's transform (spawn shapes always
/// are, whatever the simulation space).
void add_spawn_shape(LineList& lines, const SpawnShape& shape, const Transform& emitter_transform);
/// The ground grid and axes of `debug`, at the ground's height.
void add_view_guides(LineList& lines, const DebugDrawDesc& debug, float ground_height);

}  // namespace mote::render
