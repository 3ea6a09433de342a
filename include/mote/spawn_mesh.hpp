#pragma once
/// SpawnMesh: the triangles of a mesh spawn shape (ShapeType::mesh), as
/// plain data. io reads one from a mesh file; a host may build one in code.
/// The core samples its surface by area and its inside by rejection, with
/// the surface normal as the direction (docs/physics.md, "Spawn shapes").

#include <cstdint>
#include <vector>

#include "mote/math.hpp"

namespace mote {

/// The most triangles a spawn mesh may have (validate() enforces it).
inline constexpr std::uint32_t kMaxSpawnMeshTriangles = 1u << 20;

struct SpawnMesh {
    std::vector<vec3> vertices;          ///< (unit: m, finite)
    std::vector<std::uint32_t> indices;  ///< three per triangle, counter-clockwise seen from outside
    bool operator==(const SpawnMesh&) const = default;
};

}  // namespace mote
