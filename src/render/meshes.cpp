#include "meshes.hpp"

#include <cmath>
#include <cstddef>
#include <numbers>

#include "shader_sources.hpp"

namespace mote::render {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

void add_face(MeshData& m, vec3 normal, vec3 u, vec3 v) {
    const auto base = static_cast<std::uint16_t>(m.vertices.size());
    const vec3 c = 0.5f * normal;
    m.vertices.push_back({c - 0.5f * u - 0.5f * v, normal, 0.0f, 1.0f});
    m.vertices.push_back({c + 0.5f * u - 0.5f * v, normal, 1.0f, 1.0f});
    m.vertices.push_back({c + 0.5f * u + 0.5f * v, normal, 1.0f, 0.0f});
    m.vertices.push_back({c - 0.5f * u + 0.5f * v, normal, 0.0f, 0.0f});
    for (int i : {0, 1, 2, 0, 2, 3}) m.indices.push_back(static_cast<std::uint16_t>(base + i));
}

}  // namespace

MeshData quad_mesh() {
    MeshData m;
    add_face(m, {0.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f});
    for (MeshVertex& v : m.vertices) v.position.z = 0.0f;  // flat, centred on the particle
    return m;
}

MeshData cube_mesh() {
    MeshData m;
    // u x v = normal, so every face winds counter-clockwise seen from outside.
    add_face(m, {1, 0, 0}, {0, 0, -1}, {0, 1, 0});
    add_face(m, {-1, 0, 0}, {0, 0, 1}, {0, 1, 0});
    add_face(m, {0, 1, 0}, {1, 0, 0}, {0, 0, -1});
    add_face(m, {0, -1, 0}, {1, 0, 0}, {0, 0, 1});
    add_face(m, {0, 0, 1}, {1, 0, 0}, {0, 1, 0});
    add_face(m, {0, 0, -1}, {-1, 0, 0}, {0, 1, 0});
    return m;
}

MeshData sphere_mesh(int slices, int stacks) {
    MeshData m;
    for (int j = 0; j <= stacks; ++j) {
        const float theta = kPi * static_cast<float>(j) / static_cast<float>(stacks);  // from +y down
        for (int i = 0; i <= slices; ++i) {
            const float phi = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(slices);
            const vec3 n{std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)};
            m.vertices.push_back({0.5f * n, n, static_cast<float>(i) / static_cast<float>(slices),
                                  static_cast<float>(j) / static_cast<float>(stacks)});
        }
    }
    const int row = slices + 1;
    for (int j = 0; j < stacks; ++j) {
        for (int i = 0; i < slices; ++i) {
            const int a = j * row + i, b = a + row;
            for (int k : {a, b, a + 1, a + 1, b, b + 1}) m.indices.push_back(static_cast<std::uint16_t>(k));
        }
    }
    return m;
}

MeshData circle_lines(int segments) {
    MeshData m;
    for (int i = 0; i < segments; ++i) {
        const float a = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(segments);
        m.vertices.push_back({{std::cos(a), std::sin(a), 0.0f}, {0.0f, 0.0f, 1.0f}, 0.0f, 0.0f});
        m.indices.push_back(static_cast<std::uint16_t>(i));
        m.indices.push_back(static_cast<std::uint16_t>((i + 1) % segments));
    }
    return m;
}

GpuMesh GpuMesh::upload(const MeshData& data, GLenum mode) {
    GpuMesh mesh;
    mesh.vertices = gl::make_buffer();
    mesh.indices = gl::make_buffer();
    mesh.index_count = static_cast<GLsizei>(data.indices.size());
    mesh.mode = mode;
    glBindBuffer(GL_ARRAY_BUFFER, mesh.vertices.get());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.vertices.size() * sizeof(MeshVertex)),
                 data.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    // The element buffer binding belongs to a vertex array; bind it there in attach().
    glBindBuffer(GL_COPY_WRITE_BUFFER, mesh.indices.get());
    glBufferData(GL_COPY_WRITE_BUFFER, static_cast<GLsizeiptr>(data.indices.size() * sizeof(std::uint16_t)),
                 data.indices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
    return mesh;
}

GpuMesh GpuMesh::upload(const std::vector<MeshVertex>& vertices, const std::vector<std::uint32_t>& indices) {
    GpuMesh mesh;
    mesh.vertices = gl::make_buffer();
    mesh.indices = gl::make_buffer();
    mesh.index_count = static_cast<GLsizei>(indices.size());
    mesh.index_type = GL_UNSIGNED_INT;
    glBindBuffer(GL_ARRAY_BUFFER, mesh.vertices.get());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(MeshVertex)), vertices.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_COPY_WRITE_BUFFER, mesh.indices.get());
    glBufferData(GL_COPY_WRITE_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
    return mesh;
}

void GpuMesh::attach() const {
    namespace loc = shaders::location;
    glBindBuffer(GL_ARRAY_BUFFER, vertices.get());
    const auto stride = static_cast<GLsizei>(sizeof(MeshVertex));
    glEnableVertexAttribArray(loc::vertex);
    glVertexAttribPointer(loc::vertex, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(MeshVertex, position)));
    glVertexAttribDivisor(loc::vertex, 0);
    glEnableVertexAttribArray(loc::normal);
    glVertexAttribPointer(loc::normal, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(MeshVertex, normal)));
    glVertexAttribDivisor(loc::normal, 0);
    glEnableVertexAttribArray(loc::uv);
    glVertexAttribPointer(loc::uv, 2, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(MeshVertex, u)));
    glVertexAttribDivisor(loc::uv, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices.get());
}

}  // namespace mote::render
