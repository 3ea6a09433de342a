#include "look_mesh_io.hpp"

#include <limits>
#include <vector>

namespace mote::io::detail {
namespace {

constexpr std::uint32_t kNoMesh = std::numeric_limits<std::uint32_t>::max();

// The geometries of `looks`, each once, and each look's index among them.
struct MeshTable {
    std::vector<const render::RenderMesh*> meshes;
    std::vector<std::uint32_t> index;  // per look
};

MeshTable table_of(std::span<const render::RenderDesc* const> looks) {
    MeshTable t;
    std::map<const render::RenderMesh*, std::uint32_t> seen;
    for (const render::RenderDesc* look : looks) {
        const render::RenderMesh* mesh = look != nullptr ? look->mesh.geometry.get() : nullptr;
        if (mesh == nullptr) {
            t.index.push_back(kNoMesh);
            continue;
        }
        const auto [it, added] = seen.emplace(mesh, static_cast<std::uint32_t>(t.meshes.size()));
        if (added) t.meshes.push_back(mesh);
        t.index.push_back(it->second);
    }
    return t;
}

bool get_vec3s(BinaryReader& in, const char* name, std::vector<vec3>& out) {
    std::uint32_t count = 0;
    if (!in.get(count) || !in.bytes().fits(count, 12, name)) return false;
    out.assign(count, vec3{0.0f});
    for (vec3& v : out) {
        if (!in.get(v)) return false;
    }
    return true;
}

std::shared_ptr<const render::RenderMesh> get_mesh(BinaryReader& in) {
    ByteReader& bytes = in.bytes();
    std::vector<vec3> positions, normals;
    if (!get_vec3s(in, "positions", positions) || !get_vec3s(in, "normals", normals)) return nullptr;
    std::uint32_t count = 0;
    if (!in.get(count)) return nullptr;
    if (count / 3 > render::kMaxRenderMeshTriangles) {
        bytes.fail("must hold at most " + std::to_string(render::kMaxRenderMeshTriangles) + " triangles",
                   std::to_string(count / 3));
        return nullptr;
    }
    if (!bytes.fits(count, 4, "indices")) return nullptr;
    std::vector<std::uint32_t> indices(count, 0);
    for (std::uint32_t& k : indices) {
        if (!in.get(k)) return nullptr;
    }
    std::vector<Problem> problems;
    auto mesh = render::make_render_mesh(std::move(positions), std::move(indices), std::move(normals), &problems);
    if (mesh == nullptr && !problems.empty()) {
        bytes.push("." + problems.front().path);
        bytes.fail(problems.front().rule, problems.front().value);
        bytes.pop();
    }
    return mesh;
}

}  // namespace

std::filesystem::path folder_of(const std::string& file_name) {
    const std::filesystem::path file(file_name);
    return file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
}

void LookMeshes::resolve(JsonReader& r, const std::string& path, render::RenderDesc& look) {
    if (look.shape != render::ParticleShape::mesh || look.mesh.path.empty()) return;
    const std::string field = path.empty() ? "mesh.path" : path + ".mesh.path";
    auto found = loaded_.find(look.mesh.path);
    if (found == loaded_.end()) {
        found =
            loaded_.emplace(look.mesh.path, load_render_mesh(folder_ / std::filesystem::path(look.mesh.path))).first;
    }
    if (found->second.mesh == nullptr) {
        r.error_at(field, "cannot read \"" + look.mesh.path + "\": " + found->second.error);
        return;
    }
    look.mesh.geometry = found->second.mesh;
}

void put_look_meshes(BinaryWriter& out, std::span<const render::RenderDesc* const> looks) {
    const MeshTable t = table_of(looks);
    out.put(static_cast<std::uint32_t>(t.meshes.size()));
    for (const render::RenderMesh* mesh : t.meshes) {
        out.put(static_cast<std::uint32_t>(mesh->positions().size()));
        for (vec3 p : mesh->positions()) out.put(p);
        out.put(static_cast<std::uint32_t>(mesh->normals().size()));
        for (vec3 n : mesh->normals()) out.put(n);
        out.put(static_cast<std::uint32_t>(mesh->indices().size()));
        for (std::uint32_t k : mesh->indices()) out.put(k);
    }
    for (std::size_t k = 0; k < looks.size(); ++k) {
        if (looks[k] != nullptr) out.put(t.index[k]);
    }
}

void get_look_meshes(BinaryReader& in, std::span<render::RenderDesc* const> looks) {
    ByteReader& bytes = in.bytes();
    std::uint32_t count = 0;
    bytes.push("meshes");
    const bool sized = in.get(count) && bytes.fits(count, 12, "meshes");  // a mesh takes at least its three counts
    bytes.pop();
    if (!sized) return;
    bytes.push("meshes");
    std::vector<std::shared_ptr<const render::RenderMesh>> table;
    for (std::uint32_t k = 0; k < count && !bytes.failed(); ++k) {
        bytes.push("[" + std::to_string(k) + "]");
        table.push_back(get_mesh(in));
        bytes.pop();
    }
    bytes.pop();
    for (render::RenderDesc* look : looks) {
        if (look == nullptr || bytes.failed()) continue;
        bytes.push("look.mesh");
        std::uint32_t at = 0;
        if (in.get(at) && at != kNoMesh) {
            if (at >= table.size()) {
                bytes.fail("must index the " + std::to_string(table.size()) + " stored meshes", std::to_string(at));
            } else {
                look->mesh.geometry = table[at];
            }
        }
        bytes.pop();
    }
}

}  // namespace mote::io::detail
