// Distances to heightfields and triangle meshes (geometry_surfaces.hpp).

#include "geometry_surfaces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mote::detail {

vec3 closest_on_triangle(vec3 p, vec3 a, vec3 b, vec3 c) {
    const vec3 ab = b - a, ac = c - a, ap = p - a;
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0f && d2 <= 0.0f) return a;
    const vec3 bp = p - b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0f && d4 <= d3) return b;
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) return a + ab * (d1 / (d1 - d3));
    const vec3 cp = p - c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0f && d5 <= d6) return c;
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) return a + ac * (d2 / (d2 - d6));
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0.0f && d4 - d3 >= 0.0f && d5 - d6 >= 0.0f) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const float denominator = 1.0f / (va + vb + vc);
    return a + ab * (vb * denominator) + ac * (vc * denominator);
}

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Cells searched at most on each side of the query's own: beyond them the
// distance is bounded from below instead of found (5 x 5 cells, 50 triangles).
constexpr int kReachCells = 2;

// The cell index of grid coordinate f, clamped to [0, n - 1] (in float
// first, so that a point a kilometre away converts safely).
int cell_index(float f, int n) { return int(std::clamp(std::floor(f), 0.0f, float(n - 1))); }

vec3 unit_normal(vec3 a, vec3 b, vec3 c) {
    const vec3 n = glm::cross(b - a, c - a);
    const float length = glm::length(n);
    return length > 0.0f ? n / length : vec3{0.0f, 1.0f, 0.0f};
}

// The surface's height at local (x, z) within the footprint.
float height_at(const HeightfieldShape& h, float x, float z) {
    const int cells_x = int(h.columns()) - 1, cells_z = int(h.rows()) - 1;
    const float fx = (x + h.half_x()) / h.cell_x(), fz = (z + h.half_z()) / h.cell_z();
    const int i = cell_index(fx, cells_x), j = cell_index(fz, cells_z);
    const float u = std::clamp(fx - float(i), 0.0f, 1.0f), w = std::clamp(fz - float(j), 0.0f, 1.0f);
    const auto ui = std::uint32_t(i), uj = std::uint32_t(j);
    const float ha = h.height(ui, uj), hb = h.height(ui + 1, uj), hc = h.height(ui, uj + 1),
                hd = h.height(ui + 1, uj + 1);
    // Split along the diagonal from (i, j) to (i + 1, j + 1): (a, b, d) where u >= w, else (a, d, c).
    return u >= w ? ha + u * (hb - ha) + w * (hd - hb) : ha + w * (hc - ha) + u * (hd - hc);
}

// The nearest triangle so far; its face normal is worked out once, at the end.
struct Nearest {
    float d2 = kInf;
    vec3 point{0.0f};
    vec3 a{0.0f}, b{0.0f, 0.0f, 1.0f}, c{1.0f, 0.0f, 0.0f};
    vec3 face() const { return unit_normal(a, b, c); }
};

void consider(Nearest& n, vec3 p, vec3 a, vec3 b, vec3 c) {
    const vec3 q = closest_on_triangle(p, a, b, c);
    const float d2 = glm::dot(p - q, p - q);
    if (d2 < n.d2) n = {d2, q, a, b, c};
}

// The two triangles of cell (i, j), unless its box is no nearer than the best so far.
void consider_cell(Nearest& n, const HeightfieldShape& h, vec3 p, std::uint32_t i, std::uint32_t j) {
    const vec3 a = h.sample(i, j), b = h.sample(i + 1, j), c = h.sample(i, j + 1), d = h.sample(i + 1, j + 1);
    const float lo = std::min(std::min(a.y, b.y), std::min(c.y, d.y));
    const float hi = std::max(std::max(a.y, b.y), std::max(c.y, d.y));
    const float dx = std::max({a.x - p.x, 0.0f, p.x - d.x}), dz = std::max({a.z - p.z, 0.0f, p.z - d.z});
    const float dy = std::max({lo - p.y, 0.0f, p.y - hi});
    if (dx * dx + dy * dy + dz * dz >= n.d2) return;
    consider(n, p, a, d, b);  // wound so that the face normal points up (+y)
    consider(n, p, a, c, d);
}

}  // namespace

SurfacePoint heightfield_surface(const HeightfieldShape& h, vec3 p) {
    const int cells_x = int(h.columns()) - 1, cells_z = int(h.rows()) - 1;
    const float hx = h.half_x(), hz = h.half_z();
    // The surface point straight above or below (or at the footprint's edge
    // nearest p) bounds the distance from above: the cells it reaches are
    // the only ones that can hold a nearer point.
    const float cx = std::clamp(p.x, -hx, hx), cz = std::clamp(p.z, -hz, hz);
    const float ground = height_at(h, cx, cz);
    const bool inside = cx == p.x && cz == p.z && p.y < ground;
    const float reach = glm::length(p - vec3{cx, ground, cz});
    const float fx = (p.x + hx) / h.cell_x(), fz = (p.z + hz) / h.cell_z();
    const int ci = cell_index(fx, cells_x), cj = cell_index(fz, cells_z);
    const int i0 = std::max(cell_index((p.x - reach + hx) / h.cell_x(), cells_x), ci - kReachCells);
    const int i1 = std::min(cell_index((p.x + reach + hx) / h.cell_x(), cells_x), ci + kReachCells);
    const int j0 = std::max(cell_index((p.z - reach + hz) / h.cell_z(), cells_z), cj - kReachCells);
    const int j1 = std::min(cell_index((p.z + reach + hz) / h.cell_z(), cells_z), cj + kReachCells);
    // The query's own cell first: its distance skips most of the others by their boxes.
    Nearest n;
    consider_cell(n, h, p, std::uint32_t(ci), std::uint32_t(cj));
    for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) {
            if (i != ci || j != cj) consider_cell(n, h, p, std::uint32_t(i), std::uint32_t(j));
        }
    }
    // Every cell not searched lies beyond one of the searched block's inner
    // sides, and every sample between the lowest and highest height.
    float side = kInf;
    if (i0 > 0) side = std::min(side, std::max(0.0f, p.x - (float(i0) * h.cell_x() - hx)));
    if (i1 < cells_x - 1) side = std::min(side, std::max(0.0f, (float(i1 + 1) * h.cell_x() - hx) - p.x));
    if (j0 > 0) side = std::min(side, std::max(0.0f, p.z - (float(j0) * h.cell_z() - hz)));
    if (j1 < cells_z - 1) side = std::min(side, std::max(0.0f, (float(j1 + 1) * h.cell_z() - hz) - p.z));
    const float vertical = std::max({0.0f, h.min_height() - p.y, p.y - h.max_height()});
    const float beyond2 = side * side + vertical * vertical;  // infinite when the block is the whole grid
    const float d = std::sqrt(std::min(n.d2, beyond2));
    const float found = std::sqrt(n.d2);
    const float tiny = 1e-6f * std::max(h.cell_x(), h.cell_z());
    const vec3 normal = found > tiny ? (p - n.point) / found * (inside ? -1.0f : 1.0f) : n.face();
    return {inside ? -d : d, normal};
}

SurfacePoint mesh_surface(const TriangleMesh& m, vec3 p) {
    const std::span<const MeshNode> nodes = m.nodes();
    const std::span<const std::uint32_t> order = m.leaf_triangles();
    const std::span<const vec3> v = m.vertices();
    const std::span<const std::uint32_t> index = m.indices();
    const auto box_d2 = [&p](const Aabb& b) {
        const vec3 out = glm::max(glm::max(b.min - p, p - b.max), vec3{0.0f});
        return glm::dot(out, out);
    };
    Nearest n;
    // Depth first, the nearer child first; a node no nearer than the best
    // triangle so far is skipped. The tree is at most ~23 levels deep
    // (kMaxMeshTriangles in leaves of 4), so the stack never fills.
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const MeshNode& node = nodes[stack[--top]];
        if (box_d2(node.box) >= n.d2) continue;
        if (node.count > 0) {
            for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
                const std::size_t t = 3 * std::size_t(order[k]);
                consider(n, p, v[index[t]], v[index[t + 1]], v[index[t + 2]]);
            }
            continue;
        }
        const float da = box_d2(nodes[node.first].box), db = box_d2(nodes[node.first + 1].box);
        const std::uint32_t near = da <= db ? node.first : node.first + 1;
        const std::uint32_t far = da <= db ? node.first + 1 : node.first;
        if (std::max(da, db) < n.d2) stack[top++] = far;
        if (std::min(da, db) < n.d2) stack[top++] = near;
    }
    const float d = std::sqrt(n.d2);
    if (!(d > 0.0f)) return {0.0f, n.face()};
    return {d, (p - n.point) / d};
}

}  // namespace mote::detail
