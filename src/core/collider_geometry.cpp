// Heightfields and triangle meshes: their factories (the rules of their
// input) and the mesh's bounding-volume hierarchy, built once.

#include "mote/collider_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mote/checker.hpp"
#include "mote/format_value.hpp"

namespace mote {

vec3 HeightfieldShape::sample(std::uint32_t i, std::uint32_t j) const {
    return {float(i) * cell_x_ - half_x(), height(i, j), float(j) * cell_z_ - half_z()};
}

bool HeightfieldShape::operator==(const HeightfieldShape& o) const {
    return columns_ == o.columns_ && rows_ == o.rows_ && cell_x_ == o.cell_x_ && cell_z_ == o.cell_z_ &&
           heights_ == o.heights_;
}

bool TriangleMesh::operator==(const TriangleMesh& o) const {
    return vertices_ == o.vertices_ && indices_ == o.indices_;
}

namespace {

void report(Checker& c, std::vector<Problem>* problems) {
    if (problems != nullptr) *problems = c.take();
}

}  // namespace

std::shared_ptr<const HeightfieldShape> make_heightfield(std::uint32_t columns, std::uint32_t rows, float cell_x,
                                                         float cell_z, std::vector<float> heights,
                                                         std::vector<Problem>* problems) {
    Checker c;
    if (columns < 2) c.fail("columns", "must be >= 2", std::to_string(columns));
    if (rows < 2) c.fail("rows", "must be >= 2", std::to_string(rows));
    const std::uint64_t samples = std::uint64_t(columns) * rows;
    if (samples > kMaxHeightfieldSamples) {
        c.fail("columns", "columns x rows must be at most " + std::to_string(kMaxHeightfieldSamples),
               std::to_string(samples));
    }
    c.positive("cell_size.x", cell_x);
    c.positive("cell_size.z", cell_z);
    if (heights.size() != samples) {
        c.fail("heights",
               "must hold columns x rows = " + std::to_string(columns) + " x " + std::to_string(rows) + " = " +
                   std::to_string(samples) + " values",
               std::to_string(heights.size()));
    }
    for (std::size_t k = 0; k < heights.size(); ++k) {
        if (!std::isfinite(heights[k])) {
            c.fail("heights[" + std::to_string(k) + "]", "must be finite", format_value(heights[k]));
            break;
        }
    }
    if (!c.ok()) {
        report(c, problems);
        return nullptr;
    }
    std::shared_ptr<HeightfieldShape> h(new HeightfieldShape());
    h->columns_ = columns, h->rows_ = rows;
    h->cell_x_ = cell_x, h->cell_z_ = cell_z;
    const auto [lo, hi] = std::minmax_element(heights.begin(), heights.end());
    h->min_height_ = *lo, h->max_height_ = *hi;
    h->heights_ = std::move(heights);
    report(c, problems);
    return h;
}

namespace {

constexpr std::uint32_t kLeafTriangles = 4;

struct BuildItem {
    Aabb box;
    vec3 centre{0.0f};
    std::uint32_t triangle = 0;
};

Aabb around(std::span<const BuildItem> items) {
    Aabb b{vec3{INFINITY}, vec3{-INFINITY}};
    for (const BuildItem& it : items) b.min = glm::min(b.min, it.box.min), b.max = glm::max(b.max, it.box.max);
    return b;
}

// Median splits along the longest axis of the centres: a tree of depth
// log2(n / 4), built in O(n log n); the two children sit side by side.
void build_node(std::vector<MeshNode>& nodes, std::uint32_t node, std::span<BuildItem> items, std::uint32_t first) {
    nodes[node].box = around(items);
    if (items.size() <= kLeafTriangles) {
        nodes[node].first = first;
        nodes[node].count = std::uint32_t(items.size());
        return;
    }
    vec3 lo{INFINITY}, hi{-INFINITY};
    for (const BuildItem& it : items) lo = glm::min(lo, it.centre), hi = glm::max(hi, it.centre);
    const vec3 extent = hi - lo;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
    const std::size_t half = items.size() / 2;
    std::nth_element(items.begin(), items.begin() + std::ptrdiff_t(half), items.end(),
                     [axis](const BuildItem& a, const BuildItem& b) {
                         return a.centre[axis] < b.centre[axis] ||
                                (a.centre[axis] == b.centre[axis] && a.triangle < b.triangle);
                     });
    const auto children = std::uint32_t(nodes.size());
    nodes[node].first = children;
    nodes[node].count = 0;
    nodes.emplace_back();
    nodes.emplace_back();
    build_node(nodes, children, items.first(half), first);
    build_node(nodes, children + 1, items.subspan(half), first + std::uint32_t(half));
}

}  // namespace

std::shared_ptr<const TriangleMesh> make_triangle_mesh(std::vector<vec3> vertices, std::vector<std::uint32_t> indices,
                                                       std::vector<Problem>* problems) {
    Checker c;
    for (std::size_t k = 0; k < vertices.size(); ++k) {
        if (!c.finite("vertices[" + std::to_string(k) + "]", vertices[k])) break;
    }
    if (indices.size() % 3 != 0) c.fail("indices", "must hold three per triangle", std::to_string(indices.size()));
    if (indices.size() / 3 > kMaxMeshTriangles) {
        c.fail("indices", "must hold at most " + std::to_string(kMaxMeshTriangles) + " triangles",
               std::to_string(indices.size() / 3));
    }
    for (std::size_t k = 0; k < indices.size(); ++k) {
        if (indices[k] >= vertices.size()) {
            c.fail("indices[" + std::to_string(k) + "]",
                   "must be < the vertex count " + std::to_string(vertices.size()), std::to_string(indices[k]));
            break;
        }
    }
    std::vector<BuildItem> items;
    if (c.ok()) {
        for (std::uint32_t t = 0; t < indices.size() / 3; ++t) {
            const std::size_t k = 3 * std::size_t(t);
            const vec3 a = vertices[indices[k]], b = vertices[indices[k + 1]], d = vertices[indices[k + 2]];
            const float area2 = glm::length(glm::cross(b - a, d - a));
            if (!(area2 > 0.0f) || !std::isfinite(area2)) continue;
            BuildItem it;
            it.box = {glm::min(a, glm::min(b, d)), glm::max(a, glm::max(b, d))};
            it.centre = (a + b + d) / 3.0f;
            it.triangle = t;
            items.push_back(it);
        }
        if (items.empty()) {
            c.fail("indices", "must make at least one triangle of non-zero area",
                   std::to_string(indices.size() / 3) + " triangles");
        }
    }
    if (!c.ok()) {
        report(c, problems);
        return nullptr;
    }
    std::shared_ptr<TriangleMesh> m(new TriangleMesh());
    m->bounds_ = {vec3{INFINITY}, vec3{-INFINITY}};
    for (const vec3& v : vertices)
        m->bounds_.min = glm::min(m->bounds_.min, v), m->bounds_.max = glm::max(m->bounds_.max, v);
    m->nodes_.reserve(2 * (items.size() / kLeafTriangles + 1));
    m->nodes_.emplace_back();
    build_node(m->nodes_, 0, items, 0);
    m->order_.resize(items.size());
    for (std::size_t k = 0; k < items.size(); ++k) m->order_[k] = items[k].triangle;
    m->vertices_ = std::move(vertices);
    m->indices_ = std::move(indices);
    report(c, problems);
    return m;
}

}  // namespace mote
