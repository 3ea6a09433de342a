#pragma once
// Spawn positions: a sample of the spawn shape, in the emitter's frame, with
// the shape's direction there (version 7: its surface normal, a cone's side
// line, +y of a point or a line), from uniform numbers in [0, 1). Every
// part of a shape (volume, surface, edge: SpawnShape::emit_from) is sampled
// uniformly over its volume, area or length, so that dense shapes do not
// clump (docs/physics.md, "Spawn shapes").

#include <cstdint>
#include <memory>
#include <vector>

#include "mote/emitter_desc.hpp"

namespace mote::detail {

/// A mesh shape's sampling tables, built once when a desc is accepted
/// (sync_desc) and kept on the instance: prefix sums of the triangles' areas
/// and of their edges' lengths (double, so a million small triangles keep
/// their weights), the bounds for rejection sampling of the inside.
struct MeshTable {
    std::shared_ptr<const SpawnMesh> mesh;  // keeps the triangles alive while the table points at them
    float scale = 1.0f;
    std::vector<double> area_prefix;  // area_prefix[t]: area of triangles 0 .. t
    std::vector<double> edge_prefix;  // edge_prefix[3 t + e]: length of edges up to triangle t's edge e
    vec3 lo{0.0f}, hi{0.0f};          // bounds of the scaled vertices
    bool empty() const { return area_prefix.empty(); }
};

/// The table of `shape` when it is a mesh with geometry; an empty one otherwise.
MeshTable build_mesh_table(const SpawnShape& shape);

/// The draws one sample may use: four from the particle's streams, and more
/// keyed by the particle (volume rejection's tries).
struct ShapeDraws {
    float a = 0.0f, b = 0.0f, c = 0.0f, d = 0.0f;
    std::uint64_t key = 0, index = 0;
    float extra(std::uint32_t k) const;  // the k-th further draw, deterministic in (key, index, k)
};

struct ShapeSample {
    vec3 position{0.0f};               // emitter frame (unit: m)
    vec3 direction{0.0f, 1.0f, 0.0f};  // unit, emitter frame
};

/// Tries a mesh volume sample makes before it takes a surface point instead.
inline constexpr std::uint32_t kMeshVolumeTries = 32;

ShapeSample sample_shape(const SpawnShape& shape, const MeshTable& mesh, const ShapeDraws& u);

/// The position alone, from three numbers (the point of shapes before version 7).
vec3 sample_spawn_shape(const SpawnShape& shape, float a, float b, float c);

/// A rotation taking +y to `normal` (normalised here; must be non-zero).
quat rotation_from_up(vec3 normal);

/// A unit direction, uniform on the sphere, from two numbers.
vec3 unit_sphere(float a, float b);

}  // namespace mote::detail
