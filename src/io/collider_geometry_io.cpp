#include "collider_geometry_io.hpp"

namespace mote::io::detail {
namespace {

void report_rules(JsonReader& r, const std::string& path, const std::vector<Problem>& problems) {
    for (const Problem& p : problems) r.error_at(path + "." + p.path, p.rule, p.value);
}

// "cell_size": [x, z], each a number.
bool read_cell_size(JsonReader& r, const Json* node, const std::string& path, float& x, float& z) {
    if (node == nullptr) {
        r.error_at(path, "is missing; it must be [x, z] in metres");
        return false;
    }
    if (!node->is_array() || node->size() != 2) {
        r.type_error(*node, path, "must be [x, z], two numbers");
        return false;
    }
    const bool ok = r.read((*node)[0], element_path(path, 0), x);
    return r.read((*node)[1], element_path(path, 1), z) && ok;
}

bool read_heights(JsonReader& r, const Json* node, const std::string& path, std::vector<float>& out) {
    if (node == nullptr) {
        r.error_at(path, "is missing; it must be an array of columns x rows numbers");
        return false;
    }
    if (!node->is_array()) {
        r.type_error(*node, path, "must be an array of numbers");
        return false;
    }
    if (node->size() > kMaxHeightfieldSamples) {
        r.error_at(path, "must hold at most " + std::to_string(kMaxHeightfieldSamples) + " values",
                   std::to_string(node->size()) + " values");
        return false;
    }
    out.assign(node->size(), 0.0f);
    bool ok = true;
    for (std::size_t k = 0; k < node->size(); ++k) ok = r.read((*node)[k], element_path(path, k), out[k]) && ok;
    return ok;
}

void read_heightfield(JsonReader& r, const Json& node, const std::string& path, ColliderDesc& c) {
    std::uint32_t columns = 0, rows = 0;
    float cell_x = 0.0f, cell_z = 0.0f;
    std::vector<float> heights;
    bool ok = true;
    r.read_object(node, path, {}, [&] {
        const Json* n_columns = r.take_member("columns");
        const Json* n_rows = r.take_member("rows");
        if (n_columns == nullptr) r.error_at(path + ".columns", "is missing");
        if (n_rows == nullptr) r.error_at(path + ".rows", "is missing");
        ok = n_columns != nullptr && r.read(*n_columns, path + ".columns", columns);
        ok = n_rows != nullptr && r.read(*n_rows, path + ".rows", rows) && ok;
        ok = read_cell_size(r, r.take_member("cell_size"), path + ".cell_size", cell_x, cell_z) && ok;
        ok = read_heights(r, r.take_member("heights"), path + ".heights", heights) && ok;
    });
    if (!ok || !node.is_object()) return;
    std::vector<Problem> problems;
    c.heightfield = make_heightfield(columns, rows, cell_x, cell_z, std::move(heights), &problems);
    report_rules(r, path, problems);
}

}  // namespace

void read_collider_geometry(JsonReader& r, const std::string& path, SceneCollider& c, const MeshResolver& meshes) {
    // null: none (what the writer writes for the other shapes).
    if (const Json* node = r.take_member("heightfield"); node != nullptr && !node->is_null()) {
        read_heightfield(r, *node, path + ".heightfield", c.collider);
    }
    const Json* node = r.take_member("mesh");
    if (node == nullptr || node->is_null()) return;
    const std::string mesh_path = path + ".mesh";
    if (!r.read(*node, mesh_path, c.mesh_path)) return;
    if (c.mesh_path.empty()) {
        r.error_at(mesh_path, "must not be an empty path", "\"\"");
        return;
    }
    ResolvedMesh found;
    if (meshes)
        found = meshes(c.mesh_path);
    else
        found.error = "this reader was given no way to open mesh files";
    if (found.mesh == nullptr) {
        r.error_at(mesh_path, "cannot read \"" + c.mesh_path + "\": " + found.error);
        r.mark_failed(mesh_path);
        return;
    }
    c.collider.mesh = std::move(found.mesh);
}

void write_collider_geometry(Json& item, const SceneCollider& c) {
    if (const auto& h = c.collider.heightfield) {
        Json grid = Json::object();
        grid["columns"] = h->columns();
        grid["rows"] = h->rows();
        grid["cell_size"] = Json::array({h->cell_x(), h->cell_z()});
        Json heights = Json::array();
        for (float v : h->heights()) heights.push_back(v);
        grid["heights"] = std::move(heights);
        item["heightfield"] = std::move(grid);
    } else {
        item["heightfield"] = nullptr;
    }
    item["mesh"] = c.mesh_path.empty() ? Json(nullptr) : Json(c.mesh_path);
}

void put_collider_geometry(BinaryWriter& out, const std::vector<SceneCollider>& colliders) {
    for (const SceneCollider& c : colliders) {
        const auto& h = c.collider.heightfield;
        out.put(h != nullptr);
        if (h != nullptr) {
            out.put(h->columns()), out.put(h->rows()), out.put(h->cell_x()), out.put(h->cell_z());
            out.put(std::uint32_t(h->heights().size()));
            for (float v : h->heights()) out.put(v);
        }
        out.put(c.mesh_path);
        const auto& m = c.collider.mesh;
        out.put(m != nullptr);
        if (m != nullptr) {
            out.put(std::uint32_t(m->vertices().size()));
            for (vec3 v : m->vertices()) out.put(v);
            out.put(std::uint32_t(m->indices().size()));
            for (std::uint32_t k : m->indices()) out.put(k);
        }
    }
}

namespace {

void fail_rules(ByteReader& bytes, const std::vector<Problem>& problems) {
    if (problems.empty()) return;
    bytes.push("." + problems.front().path);
    bytes.fail(problems.front().rule, problems.front().value);
    bytes.pop();
}

void get_heightfield(BinaryReader& in, ColliderDesc& c) {
    ByteReader& bytes = in.bytes();
    std::uint32_t columns = 0, rows = 0, count = 0;
    float cell_x = 0.0f, cell_z = 0.0f;
    if (!in.get(columns) || !in.get(rows) || !in.get(cell_x) || !in.get(cell_z) || !in.get(count)) return;
    if (count > kMaxHeightfieldSamples) {
        bytes.fail("must hold at most " + std::to_string(kMaxHeightfieldSamples) + " heights", std::to_string(count));
        return;
    }
    if (!bytes.fits(count, 4, "heights")) return;
    std::vector<float> heights(count, 0.0f);
    for (float& v : heights) {
        if (!in.get(v)) return;
    }
    std::vector<Problem> problems;
    c.heightfield = make_heightfield(columns, rows, cell_x, cell_z, std::move(heights), &problems);
    fail_rules(bytes, problems);
}

void get_mesh(BinaryReader& in, ColliderDesc& c) {
    ByteReader& bytes = in.bytes();
    std::uint32_t count = 0;
    if (!in.get(count) || !bytes.fits(count, 12, "vertices")) return;
    std::vector<vec3> vertices(count, vec3{0.0f});
    for (vec3& v : vertices) {
        if (!in.get(v)) return;
    }
    if (!in.get(count)) return;
    if (count / 3 > kMaxMeshTriangles) {
        bytes.fail("must hold at most " + std::to_string(kMaxMeshTriangles) + " triangles", std::to_string(count / 3));
        return;
    }
    if (!bytes.fits(count, 4, "indices")) return;
    std::vector<std::uint32_t> indices(count, 0);
    for (std::uint32_t& k : indices) {
        if (!in.get(k)) return;
    }
    std::vector<Problem> problems;
    c.mesh = make_triangle_mesh(std::move(vertices), std::move(indices), &problems);
    fail_rules(bytes, problems);
}

}  // namespace

void get_collider_geometry(BinaryReader& in, std::vector<SceneCollider>& colliders) {
    ByteReader& bytes = in.bytes();
    for (std::size_t k = 0; k < colliders.size() && !bytes.failed(); ++k) {
        bytes.push("colliders[" + std::to_string(k) + "]");
        bool has = false;
        bytes.push(".heightfield");
        if (in.get(has) && has) get_heightfield(in, colliders[k].collider);
        bytes.pop();
        in.field("mesh_path", colliders[k].mesh_path);
        bytes.push(".mesh");
        if (in.get(has) && has) get_mesh(in, colliders[k].collider);
        bytes.pop();
        bytes.pop();
    }
}

}  // namespace mote::io::detail
