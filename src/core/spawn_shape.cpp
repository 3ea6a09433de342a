#include "spawn_shape.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "random.hpp"

namespace mote::detail {
namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
constexpr vec3 kUp{0.0f, 1.0f, 0.0f};
// Below this tan(cone_angle) a cone is sampled as the cylinder it nearly is:
// inverting its cubic or quadratic by the angle would lose every digit.
constexpr float kCylinderSlope = 1e-4f;
// Salt of ShapeDraws::extra's keyed draws.
constexpr std::uint64_t kShapeSalt = 0x5348'4150'4500ull;

// A point in the xz plane at a radius drawn uniformly by area between r0 and r1.
vec3 annulus(float r0, float r1, float a, float b) {
    const float r = std::sqrt(r0 * r0 + (r1 * r1 - r0 * r0) * a);
    const float phi = kTwoPi * b;
    return {r * std::cos(phi), 0.0f, r * std::sin(phi)};
}

// In the shape's frame, then placed: position and orientation of the shape.
ShapeSample placed(const SpawnShape& s, vec3 local, vec3 direction) {
    return {s.position + s.orientation * local, s.orientation * direction};
}

// Circle and ring: the disc or band by area; surface and edge: its rims by length.
ShapeSample sample_disc(const SpawnShape& s, const ShapeDraws& u) {
    const quat r = rotation_from_up(s.normal);
    const float half = s.type == ShapeType::ring ? 0.5f * s.ring_width : 0.0f;
    const float inner = s.type == ShapeType::ring ? std::max(0.0f, s.radius - half) : 0.0f;
    const float outer = s.radius + half;
    vec3 local;
    if (s.emit_from == EmitFrom::volume) {
        local = annulus(inner, outer, u.a, u.b);
    } else {
        const float rim = u.c * (inner + outer) < outer ? outer : inner;
        local = annulus(rim, rim, 0.0f, u.b);
    }
    return {s.position + r * local, r * kUp};
}

ShapeSample sample_ball(const SpawnShape& s, const ShapeDraws& u) {
    const vec3 radial = unit_sphere(u.a, u.b);
    float distance = s.radius;
    if (s.emit_from == EmitFrom::volume) {
        if (s.type == ShapeType::sphere) {
            distance = s.radius * std::cbrt(u.c);
        } else {
            const float outer = s.radius;
            const float inner = std::max(0.0f, s.radius - s.thickness);
            const float i3 = inner * inner * inner, o3 = outer * outer * outer;
            distance = std::cbrt(i3 + (o3 - i3) * u.c);
        }
    }
    return placed(s, radial * distance, radial);
}

// Surface: the six faces by area, each with its outward normal.
ShapeSample box_face(const SpawnShape& s, const ShapeDraws& u) {
    const vec3 e = s.box_size;
    const float areas[3] = {e.y * e.z, e.x * e.z, e.x * e.y};
    const float total = areas[0] + areas[1] + areas[2];
    if (!(total > 0.0f)) return placed(s, vec3{0.0f}, kUp);
    float pick = u.d * total;
    int axis = 0;
    while (axis < 2 && pick >= areas[axis]) pick -= areas[axis++];
    const float side = pick < 0.5f * areas[axis] ? -1.0f : 1.0f;
    vec3 local{0.0f};
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    local[i] = (u.a - 0.5f) * e[i];
    local[j] = (u.b - 0.5f) * e[j];
    local[axis] = 0.5f * side * e[axis];
    vec3 normal{0.0f};
    normal[axis] = side;
    return placed(s, local, normal);
}

// Edge: the twelve edges by length, directed away from the centre.
ShapeSample box_edge(const SpawnShape& s, const ShapeDraws& u) {
    const vec3 e = s.box_size;
    const float total = 4.0f * (e.x + e.y + e.z);
    if (!(total > 0.0f)) return placed(s, vec3{0.0f}, kUp);
    float pick = u.d * total;
    int axis = 0;
    while (axis < 2 && pick >= 4.0f * e[axis]) pick -= 4.0f * e[axis++];
    const int edge = std::min(3, static_cast<int>(pick / std::max(e[axis], 1e-30f)));
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    const float si = (edge & 1) != 0 ? 1.0f : -1.0f, sj = (edge & 2) != 0 ? 1.0f : -1.0f;
    vec3 local{0.0f}, out{0.0f};
    local[axis] = (u.a - 0.5f) * e[axis];
    local[i] = 0.5f * si * e[i], local[j] = 0.5f * sj * e[j];
    out[i] = si, out[j] = sj;
    return placed(s, local, glm::normalize(out));
}

ShapeSample sample_box(const SpawnShape& s, const ShapeDraws& u) {
    switch (s.emit_from) {
        case EmitFrom::volume: return placed(s, (vec3{u.a, u.b, u.c} - 0.5f) * s.box_size, kUp);
        case EmitFrom::surface: return box_face(s, u);
        case EmitFrom::edge: return box_edge(s, u);
    }
    return placed(s, vec3{0.0f}, kUp);
}

// A cone (a frustum): radius r at its base (y = 0), r + h tan(angle) at
// height h <= cone_length. Volume by volume, surface (its side) by area,
// edge its base rim. The direction leans out with the point's distance from
// the axis, to the side line's at the side (Unity's cone).
ShapeSample sample_cone(const SpawnShape& s, const ShapeDraws& u) {
    const float r = s.radius, slope = std::tan(s.cone_angle);
    const float length = s.emit_from == EmitFrom::edge ? 0.0f : std::max(0.0f, s.cone_length);
    const float top = r + length * slope;
    float h = 0.0f, rho = r;
    const bool cylinder = slope < kCylinderSlope;
    if (s.emit_from == EmitFrom::volume) {
        if (length > 0.0f) {
            const float r3 = r * r * r;
            h = cylinder ? u.a * length : (std::cbrt(r3 + u.a * (top * top * top - r3)) - r) / slope;
        }
        rho = (r + h * slope) * std::sqrt(u.c);
    } else if (length > 0.0f) {
        if (cylinder) {
            h = u.a * length;
            rho = r + h * slope;
        } else {
            rho = std::sqrt(r * r + u.a * (top * top - r * r));
            h = (rho - r) / slope;
        }
    }
    h = std::clamp(h, 0.0f, length);
    const float phi = kTwoPi * u.b;
    const vec3 radial{std::cos(phi), 0.0f, std::sin(phi)};
    const float lean = s.cone_angle * std::clamp(rho / (r + h * slope), 0.0f, 1.0f);
    const vec3 direction = std::sin(lean) * radial + std::cos(lean) * kUp;
    return placed(s, radial * rho + kUp * h, direction);
}

// Whether p lies inside the closed mesh: the parity of a ray's crossings. The
// ray leans off the axes so that it misses the edges of axis-aligned meshes.
bool inside_mesh(const MeshTable& t, vec3 p) {
    const SpawnMesh& m = *t.mesh;
    const vec3 ray = glm::normalize(vec3{1.0f, 0.0137f, 0.0291f});
    bool inside = false;
    for (std::size_t k = 0; k + 2 < m.indices.size(); k += 3) {
        const vec3 a = m.vertices[m.indices[k]] * t.scale;
        const vec3 e1 = m.vertices[m.indices[k + 1]] * t.scale - a;
        const vec3 e2 = m.vertices[m.indices[k + 2]] * t.scale - a;
        const vec3 q = glm::cross(ray, e2);
        const float det = glm::dot(e1, q);
        if (std::abs(det) < 1e-20f) continue;
        const vec3 o = p - a;
        const float bu = glm::dot(o, q) / det;
        if (bu < 0.0f || bu > 1.0f) continue;
        const vec3 r = glm::cross(o, e1);
        const float bv = glm::dot(ray, r) / det;
        if (bv < 0.0f || bu + bv > 1.0f) continue;
        if (glm::dot(e2, r) / det > 0.0f) inside = !inside;
    }
    return inside;
}

vec3 mesh_vertex(const MeshTable& t, std::size_t triangle, std::size_t corner) {
    return t.mesh->vertices[t.mesh->indices[3 * triangle + corner]] * t.scale;
}

vec3 triangle_normal(const MeshTable& t, std::size_t triangle) {
    const vec3 a = mesh_vertex(t, triangle, 0);
    const vec3 n = glm::cross(mesh_vertex(t, triangle, 1) - a, mesh_vertex(t, triangle, 2) - a);
    const float length = glm::length(n);
    return length > 0.0f ? n / length : kUp;
}

// The entry of a prefix table that holds `u` of its total.
std::size_t pick(const std::vector<double>& prefix, float u) {
    const double target = double(u) * prefix.back();
    const auto it = std::upper_bound(prefix.begin(), prefix.end(), target);
    return std::min<std::size_t>(static_cast<std::size_t>(it - prefix.begin()), prefix.size() - 1);
}

ShapeSample mesh_surface(const SpawnShape& s, const MeshTable& t, const ShapeDraws& u) {
    const std::size_t tri = pick(t.area_prefix, u.d);
    const float su = std::sqrt(u.a);
    const vec3 p = (1.0f - su) * mesh_vertex(t, tri, 0) + su * (1.0f - u.b) * mesh_vertex(t, tri, 1) +
                   su * u.b * mesh_vertex(t, tri, 2);
    return placed(s, p, triangle_normal(t, tri));
}

ShapeSample sample_mesh(const SpawnShape& s, const MeshTable& t, const ShapeDraws& u) {
    if (t.empty() || !(t.area_prefix.back() > 0.0)) return placed(s, vec3{0.0f}, kUp);
    if (s.emit_from == EmitFrom::surface) return mesh_surface(s, t, u);
    if (s.emit_from == EmitFrom::edge) {
        const std::size_t k = pick(t.edge_prefix, u.d);
        const vec3 from = mesh_vertex(t, k / 3, k % 3), to = mesh_vertex(t, k / 3, (k + 1) % 3);
        return placed(s, from + (to - from) * u.a, triangle_normal(t, k / 3));
    }
    // Inside, by rejection in the bounds: a bounded number of tries, then the
    // surface, so a mesh that is not closed still spawns somewhere sensible.
    const vec3 centre = 0.5f * (t.lo + t.hi);
    for (std::uint32_t k = 0; k < kMeshVolumeTries; ++k) {
        const vec3 f = k == 0 ? vec3{u.a, u.b, u.c} : vec3{u.extra(3 * k), u.extra(3 * k + 1), u.extra(3 * k + 2)};
        const vec3 p = t.lo + (t.hi - t.lo) * f;
        if (!inside_mesh(t, p)) continue;
        const vec3 out = p - centre;
        const float length = glm::length(out);
        return placed(s, p, length > 0.0f ? out / length : kUp);
    }
    return mesh_surface(s, t, u);
}

}  // namespace

float ShapeDraws::extra(std::uint32_t k) const { return random_keyed(key, kShapeSalt, index, k); }

vec3 unit_sphere(float a, float b) {
    // z uniform in [-1, 1] and a uniform azimuth (Archimedes' hat-box theorem
    // makes this uniform over the surface).
    const float z = 2.0f * a - 1.0f;
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const float phi = kTwoPi * b;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

quat rotation_from_up(vec3 normal) {
    const float length = glm::length(normal);
    if (!(length > 0.0f)) return quat{1.0f, 0.0f, 0.0f, 0.0f};
    const vec3 n = normal / length;
    const float cosine = glm::dot(kUp, n);
    if (cosine < -0.999999f) return quat{0.0f, 1.0f, 0.0f, 0.0f};  // half turn about x
    const vec3 axis = glm::cross(kUp, n);
    const quat q{1.0f + cosine, axis.x, axis.y, axis.z};
    return glm::normalize(q);
}

MeshTable build_mesh_table(const SpawnShape& shape) {
    MeshTable t;
    if (shape.type != ShapeType::mesh || shape.mesh.geometry == nullptr) return t;
    t.mesh = shape.mesh.geometry;
    t.scale = shape.mesh.scale;
    const SpawnMesh& m = *t.mesh;
    const std::size_t triangles = m.indices.size() / 3;
    t.area_prefix.resize(triangles);
    t.edge_prefix.resize(3 * triangles);
    double area = 0.0, length = 0.0;
    for (std::size_t k = 0; k < triangles; ++k) {
        const vec3 v[3] = {mesh_vertex(t, k, 0), mesh_vertex(t, k, 1), mesh_vertex(t, k, 2)};
        area += 0.5 * double(glm::length(glm::cross(v[1] - v[0], v[2] - v[0])));
        t.area_prefix[k] = area;
        for (std::size_t e = 0; e < 3; ++e) {
            length += double(glm::distance(v[e], v[(e + 1) % 3]));
            t.edge_prefix[3 * k + e] = length;
        }
    }
    if (!m.vertices.empty()) t.lo = t.hi = m.vertices.front() * t.scale;
    for (const vec3& v : m.vertices) t.lo = glm::min(t.lo, v * t.scale), t.hi = glm::max(t.hi, v * t.scale);
    return t;
}

ShapeSample sample_shape(const SpawnShape& shape, const MeshTable& mesh, const ShapeDraws& u) {
    switch (shape.type) {
        case ShapeType::point: return {shape.position, shape.orientation * kUp};
        case ShapeType::circle:
        case ShapeType::ring: return sample_disc(shape, u);
        case ShapeType::sphere:
        case ShapeType::hollow_sphere: return sample_ball(shape, u);
        case ShapeType::box: return sample_box(shape, u);
        case ShapeType::cone: return sample_cone(shape, u);
        case ShapeType::line: return placed(shape, vec3{(u.a - 0.5f) * shape.line_length, 0.0f, 0.0f}, kUp);
        case ShapeType::mesh: return sample_mesh(shape, mesh, u);
    }
    return {shape.position, kUp};
}

vec3 sample_spawn_shape(const SpawnShape& shape, float a, float b, float c) {
    ShapeDraws u;
    u.a = a, u.b = b, u.c = c;
    return sample_shape(shape, MeshTable{}, u).position;
}

}  // namespace mote::detail
