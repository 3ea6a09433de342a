#include "spawn_mesh_io.hpp"

#include "binary_fields.hpp"
#include "mesh_file_access.hpp"

namespace mote::io::detail {

std::shared_ptr<const SpawnMesh> load_spawn_mesh(const std::filesystem::path& file, std::string& error) {
    MeshSoup soup;
    error = read_mesh_soup(file, soup);
    if (!error.empty()) return nullptr;
    if (soup.indices.size() / 3 > kMaxSpawnMeshTriangles) {
        error = "holds " + std::to_string(soup.indices.size() / 3) + " triangles, more than " +
                std::to_string(kMaxSpawnMeshTriangles);
        return nullptr;
    }
    auto mesh = std::make_shared<SpawnMesh>();
    mesh->vertices = std::move(soup.positions);
    mesh->indices = std::move(soup.indices);
    return mesh;
}

void SpawnMeshes::resolve(JsonReader& r, const std::string& path, EmitterDesc& desc) {
    MeshShape& shape = desc.instantiation.shape.mesh;
    if (desc.instantiation.shape.type != ShapeType::mesh || shape.path.empty()) return;
    const std::string field = (path.empty() ? "" : path + ".") + "instantiation.shape.mesh.path";
    auto found = loaded_.find(shape.path);
    if (found == loaded_.end()) {
        Entry entry;
        entry.mesh = load_spawn_mesh(folder_ / std::filesystem::path(shape.path), entry.error);
        found = loaded_.emplace(shape.path, std::move(entry)).first;
    }
    if (found->second.mesh == nullptr) {
        r.error_at(field, "cannot read \"" + shape.path + "\": " + found->second.error);
        return;
    }
    shape.geometry = found->second.mesh;
}

// u8 has triangles; then u32 vertex count, the vertices (3 f32 each), u32
// index count, the indices (u32 each). A shape that named no geometry stores 0.
void BinaryWriter::spawn_mesh(const std::shared_ptr<const SpawnMesh>& mesh) {
    put(mesh != nullptr);
    if (mesh == nullptr) return;
    put(static_cast<std::uint32_t>(mesh->vertices.size()));
    for (vec3 v : mesh->vertices) put(v);
    put(static_cast<std::uint32_t>(mesh->indices.size()));
    for (std::uint32_t k : mesh->indices) put(k);
}

void BinaryReader::spawn_mesh(std::shared_ptr<const SpawnMesh>& mesh) {
    ByteReader& bytes = in_;
    bytes.push(".geometry");
    bool has = false;
    if (!get(has) || !has) {
        bytes.pop();
        return;
    }
    auto m = std::make_shared<SpawnMesh>();
    std::uint32_t count = 0;
    if (get(count) && bytes.fits(count, 12, "vertices")) {
        m->vertices.resize(count);
        for (vec3& v : m->vertices) get(v);
    }
    count = 0;
    if (!bytes.failed() && get(count)) {
        if (count / 3 > kMaxSpawnMeshTriangles) {
            bytes.fail("must hold at most " + std::to_string(3ull * kMaxSpawnMeshTriangles) + " indices",
                       std::to_string(count));
        } else if (bytes.fits(count, 4, "indices")) {
            m->indices.resize(count);
            for (std::uint32_t& k : m->indices) get(k);
        }
    }
    bytes.pop();
    if (!bytes.failed()) mesh = std::move(m);
}

}  // namespace mote::io::detail
