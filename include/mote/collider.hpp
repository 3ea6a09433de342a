#pragma once
/// World colliders: the game's floors, crates, characters and paddles that
/// particles land on and bounce off (World::create_collider). Each is a shape
/// in its own frame, placed by a Transform, with a surface material and a
/// layer; an emitter's particles collide with the colliders whose layer is in
/// their `Collider::layer_mask`. The per-emitter boundary is separate and
/// stays as it is.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mote/collider_geometry.hpp"
#include "mote/math.hpp"
#include "mote/validate.hpp"

namespace mote {

/// Shapes, in the collider's own frame (the Transform places it; no scale).
enum class ColliderShape : std::uint8_t {
    plane,        ///< the half-space below local y = 0: an endless floor, normal +y
    sphere,       ///< a ball of `radius` around the origin
    box,          ///< an oriented box of `half_extents` around the origin
    capsule,      ///< the points within `radius` of the segment from -half_height to +half_height on local y
    heightfield,  ///< terrain: the solid under `heightfield`'s surface, within its footprint
    mesh,         ///< `mesh`'s triangles as a two-sided surface (open meshes: roofs, ramps)
};

/// Every layer: an emitter's default mask.
inline constexpr std::uint32_t kAllLayers = 0xffff'ffffu;

struct ColliderDesc {
    ColliderShape shape = ColliderShape::box;
    float radius = 0.5f;       ///< sphere, capsule (unit: m, > 0)
    float half_height = 0.5f;  ///< capsule: half its segment's length (unit: m, >= 0)
    vec3 half_extents{0.5f};   ///< box (unit: m, each > 0)
    /// heightfield, mesh: the shared, immutable geometry (make_heightfield,
    /// make_triangle_mesh); required by its shape, ignored by the others.
    std::shared_ptr<const HeightfieldShape> heightfield;
    std::shared_ptr<const TriangleMesh> mesh;
    /// Static colliders jump where World::set_collider_transform puts them.
    /// Kinematic ones move there over the next step: their motion pushes
    /// particles and gives them the surface's velocity (a paddle flicks
    /// sand, a moving platform carries it).
    bool kinematic = false;
    /// The material. A particle's normal speed after a bounce is the
    /// surface's `restitution` times the speed it came with (the boundary's
    /// rule); friction combines with the particle's own coefficients by the
    /// geometric mean, sqrt(surface * particle) (Box2D's and Jolt's rule), so
    /// zero on either side is frictionless (docs/physics.md).
    float restitution = 0.3f;       ///< (0 .. 1)
    float static_friction = 0.6f;   ///< Coulomb: sticks while tangential <= this x normal (>= 0)
    float dynamic_friction = 0.5f;  ///< Coulomb: while sliding (>= 0, <= static_friction)
    /// Which bit of an emitter's `Collider::layer_mask` selects it. (0 .. 31)
    std::uint32_t layer = 0;
    /// Compares the geometry by content, not by pointer (a file read twice
    /// gives equal descs).
    bool operator==(const ColliderDesc& other) const;
};

/// A handle to a world collider, as EmitterId is to an instance.
struct ColliderId {
    std::uint32_t index = 0;
    std::uint32_t generation = 0;  ///< 0 is never issued: ColliderId{} is null
    bool is_null() const { return generation == 0; }
    bool operator==(const ColliderId&) const = default;
};

std::string_view to_string(ColliderShape shape);

/// Every problem in `desc`, as validate(EmitterDesc) reports them; the
/// dimensions are checked for the chosen shape only.
std::vector<Problem> validate(const ColliderDesc& desc, const std::string& prefix = "");

}  // namespace mote
