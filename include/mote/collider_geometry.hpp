#pragma once
/// The geometry of the two world collider shapes that are data rather than a
/// few numbers: heightfields (terrain) and triangle meshes (roofs, ramps,
/// level geometry). Each is immutable once made and shared by every
/// ColliderDesc that uses it (copying a desc copies a pointer); the factory
/// functions check the input and build what the queries need, once.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "mote/math.hpp"
#include "mote/validate.hpp"

namespace mote {

/// A grid of heights in the collider's frame: `columns` samples along x,
/// `rows` along z, `cell_x` and `cell_z` apart, centred on the origin
/// (sample (i, j) at x = (i - (columns - 1) / 2) cell_x, z likewise, y =
/// height(i, j)). Each cell is two triangles, split along the diagonal from
/// its (i, j) corner to its (i + 1, j + 1) corner. The solid lies under the
/// surface, within the grid's footprint; there is nothing beyond it (no side
/// walls: a particle that enters the footprint below the surface is pushed
/// up onto it).
class HeightfieldShape {
public:
    std::uint32_t columns() const { return columns_; }
    std::uint32_t rows() const { return rows_; }
    float cell_x() const { return cell_x_; }
    float cell_z() const { return cell_z_; }
    /// Row-major: heights()[j * columns() + i] is sample (i, j). (unit: m)
    std::span<const float> heights() const { return heights_; }
    float height(std::uint32_t i, std::uint32_t j) const { return heights_[std::size_t(j) * columns_ + i]; }
    /// The local position of sample (i, j).
    vec3 sample(std::uint32_t i, std::uint32_t j) const;
    /// The lowest and highest sample.
    float min_height() const { return min_height_; }
    float max_height() const { return max_height_; }
    /// Half the footprint: x in [-half_x, half_x], z in [-half_z, half_z].
    float half_x() const { return 0.5f * float(columns_ - 1) * cell_x_; }
    float half_z() const { return 0.5f * float(rows_ - 1) * cell_z_; }

    /// Equal when the grids are (the same samples, spacing and heights).
    bool operator==(const HeightfieldShape& other) const;

private:
    friend std::shared_ptr<const HeightfieldShape> make_heightfield(std::uint32_t, std::uint32_t, float, float,
                                                                    std::vector<float>, std::vector<Problem>*);
    HeightfieldShape() = default;
    std::uint32_t columns_ = 0, rows_ = 0;
    float cell_x_ = 0.0f, cell_z_ = 0.0f;
    std::vector<float> heights_;
    float min_height_ = 0.0f, max_height_ = 0.0f;
};

/// The most samples a heightfield may hold (4096 x 4096).
inline constexpr std::uint64_t kMaxHeightfieldSamples = 4096ull * 4096ull;
/// The most triangles a mesh may hold.
inline constexpr std::uint64_t kMaxMeshTriangles = 4'000'000ull;

/// A node of a mesh's bounding-volume hierarchy: a box around its
/// triangles; a leaf lists `count` of the mesh's triangle order from
/// `first`, an inner node's children are `first` and `first + 1`.
struct MeshNode {
    Aabb box;
    std::uint32_t first = 0;
    std::uint32_t count = 0;  ///< 0: an inner node
};

/// Indexed triangles in the collider's frame. The mesh is a two-sided
/// surface (meshes are often open: a roof, a ramp): a particle is pushed to
/// the side it is on. Triangles of no area are kept in indices() but meet
/// nothing.
class TriangleMesh {
public:
    std::span<const vec3> vertices() const { return vertices_; }
    /// Three per triangle, into vertices().
    std::span<const std::uint32_t> indices() const { return indices_; }
    std::size_t triangle_count() const { return indices_.size() / 3; }
    /// The box around every vertex.
    const Aabb& bounds() const { return bounds_; }
    /// The hierarchy, root first; empty never (a mesh has a triangle of area).
    std::span<const MeshNode> nodes() const { return nodes_; }
    /// The triangles (indices into triangle_count()) in the hierarchy's
    /// leaf order, those of no area left out.
    std::span<const std::uint32_t> leaf_triangles() const { return order_; }

    /// Equal when the vertices and indices are (the hierarchy follows from them).
    bool operator==(const TriangleMesh& other) const;

private:
    friend std::shared_ptr<const TriangleMesh> make_triangle_mesh(std::vector<vec3>, std::vector<std::uint32_t>,
                                                                  std::vector<Problem>*);
    TriangleMesh() = default;
    std::vector<vec3> vertices_;
    std::vector<std::uint32_t> indices_;
    Aabb bounds_;
    std::vector<MeshNode> nodes_;
    std::vector<std::uint32_t> order_;
};

/// A heightfield of `columns` x `rows` samples (each >= 2), `cell_x` and
/// `cell_z` apart (> 0, unit: m), heights row-major (columns x rows finite
/// values). Returns null, with every problem in `problems` when given, for
/// bad input ("heights: must hold columns x rows = 12 values, got 11").
std::shared_ptr<const HeightfieldShape> make_heightfield(std::uint32_t columns, std::uint32_t rows, float cell_x,
                                                         float cell_z, std::vector<float> heights,
                                                         std::vector<Problem>* problems = nullptr);

/// A mesh of `vertices` (finite) and `indices` (three per triangle, each
/// < vertices.size()), with its hierarchy built. Returns null, with every
/// problem, for bad input: a count not a multiple of 3, an index out of
/// range, a non-finite vertex, no triangle of any area.
std::shared_ptr<const TriangleMesh> make_triangle_mesh(std::vector<vec3> vertices, std::vector<std::uint32_t> indices,
                                                       std::vector<Problem>* problems = nullptr);

}  // namespace mote
