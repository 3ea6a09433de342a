#pragma once
/// RenderMesh: the immutable geometry of a user mesh drawn as particles
/// (ParticleShape::mesh), shared by every look that draws it, as mesh
/// colliders share a TriangleMesh. io makes one from an OBJ, PLY or glTF file
/// when it reads a look; a host that builds looks in code makes one with
/// make_render_mesh. The renderer uploads each distinct mesh once.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "mote/math.hpp"
#include "mote/validate.hpp"

namespace mote::render {

/// The most triangles a render mesh may hold (as a mesh collider's).
inline constexpr std::uint64_t kMaxRenderMeshTriangles = 4'000'000ull;

/// Which normals a mesh is lit with.
enum class MeshNormals : std::uint8_t {
    file,    ///< the file's own normals; smooth ones where the file has none
    smooth,  ///< per vertex: the area-weighted mean of the faces around it
    flat,    ///< per face: every triangle lit as one plane (facets show)
};

class RenderMesh {
public:
    std::span<const vec3> positions() const { return positions_; }
    /// One per position, unit length; empty when the source gave none.
    std::span<const vec3> normals() const { return normals_; }
    /// Three per triangle, counter-clockwise seen from outside, into positions().
    std::span<const std::uint32_t> indices() const { return indices_; }
    /// The box around every position (unit: the file's).
    const Aabb& bounds() const { return bounds_; }
    std::size_t triangle_count() const { return indices_.size() / 3; }

    /// Same positions, normals and indices.
    bool same_content(const RenderMesh& other) const;

private:
    friend std::shared_ptr<const RenderMesh> make_render_mesh(std::vector<vec3>, std::vector<std::uint32_t>,
                                                              std::vector<vec3>, std::vector<Problem>*);
    RenderMesh() = default;
    std::vector<vec3> positions_;
    std::vector<vec3> normals_;
    std::vector<std::uint32_t> indices_;
    Aabb bounds_;
};

/// A mesh of `positions` and triangles `indices` (three each), with the
/// source's `normals` (one per position, or none). Null, with the problems
/// ("indices: must be a multiple of 3", "normals: must be one per position")
/// in `problems` when given, if the input breaks a rule: finite positions,
/// indices in range, at most kMaxRenderMeshTriangles triangles, at least one.
std::shared_ptr<const RenderMesh> make_render_mesh(std::vector<vec3> positions, std::vector<std::uint32_t> indices,
                                                   std::vector<vec3> normals = {},
                                                   std::vector<Problem>* problems = nullptr);

/// The vertices a mesh is drawn with for `mode`: flat duplicates each
/// triangle's corners so every face has its own normal.
struct LitVertices {
    std::vector<vec3> positions;
    std::vector<vec3> normals;  ///< unit length (a degenerate corner gets +y)
    std::vector<std::uint32_t> indices;
};
LitVertices lit_vertices(const RenderMesh& mesh, MeshNormals mode);

/// The factor that scales `mesh` so the longest edge of its bounds is 1 m
/// (1 for a mesh of zero extent): with MeshDesc::fit_to_unit a 2 m file and
/// a 2 cm file both draw at SizeDesc::scale.
float unit_fit_scale(const RenderMesh& mesh);

}  // namespace mote::render
