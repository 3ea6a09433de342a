// User meshes of looks in files (version 6): the mesh files io reads (OBJ,
// PLY, glTF 2 under tests/data/meshes), a look's mesh path resolved against
// the folder of the file naming it, errors naming the field, binary files
// that carry the geometry (each mesh once), and the version 5 lights'
// migration.

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "mote/io/emitter_file.hpp"
#include "mote/io/render_mesh_file.hpp"
#include "mote/io/scene_file.hpp"

#include "binary_fields.hpp"

namespace mote::io {
namespace {

const std::filesystem::path kMeshes = std::filesystem::path(MOTE_SOURCE_DIR) / "tests" / "data" / "meshes";

std::string messages(const std::vector<Diagnostic>& diagnostics) {
    std::string text;
    for (const Diagnostic& d : diagnostics) text += d.message() + "\n";
    return text;
}

// An emitter file whose look draws `mesh_path`, as if read from kMeshes.
Loaded<EmitterFile> read_mesh_look(const std::string& mesh_path) {
    const std::string text = R"({"format": "mote.emitter", "version": 6,
 "render": {"shape": "mesh", "mesh": {"path": ")" +
                             mesh_path + R"(", "normals": "smooth"}}})";
    return read_emitter_file_json(text, (kMeshes / "look.emitter.json").string());
}

TEST(LookMeshes, ObjWithItsNormals) {
    const ResolvedRenderMesh crate = load_render_mesh(kMeshes / "crate.obj");
    ASSERT_NE(crate.mesh, nullptr) << crate.error;
    EXPECT_EQ(crate.mesh->triangle_count(), 12u);
    EXPECT_EQ(crate.mesh->bounds(), (Aabb{vec3{-1.0f}, vec3{1.0f}}));
    ASSERT_EQ(crate.mesh->normals().size(), crate.mesh->positions().size());
    for (std::size_t k = 0; k < crate.mesh->positions().size(); ++k) {
        // A face normal of a cube centred on the origin: one axis, pointing out.
        const vec3 n = crate.mesh->normals()[k];
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(n, crate.mesh->positions()[k]), 1.0f, 1e-6f);
    }
    EXPECT_FLOAT_EQ(render::unit_fit_scale(*crate.mesh), 0.5f);
}

TEST(LookMeshes, PlyWithoutNormalsGetsSmoothOnesPointingOut) {
    const ResolvedRenderMesh tetra = load_render_mesh(kMeshes / "tetra.ply");
    ASSERT_NE(tetra.mesh, nullptr) << tetra.error;
    EXPECT_EQ(tetra.mesh->triangle_count(), 4u);
    EXPECT_TRUE(tetra.mesh->normals().empty());
    const render::LitVertices lit = render::lit_vertices(*tetra.mesh, render::MeshNormals::file);
    ASSERT_EQ(lit.normals.size(), 4u);
    for (std::size_t k = 0; k < 4; ++k) {
        // The corners of a regular tetrahedron centred on the origin: the smooth normal is the corner's direction.
        EXPECT_NEAR(glm::dot(lit.normals[k], glm::normalize(lit.positions[k])), 1.0f, 1e-5f);
    }
}

TEST(LookMeshes, GltfTwo) {
    const ResolvedRenderMesh wedge = load_render_mesh(kMeshes / "wedge.gltf");
    ASSERT_NE(wedge.mesh, nullptr) << wedge.error;
    EXPECT_EQ(wedge.mesh->triangle_count(), 1u);
    ASSERT_EQ(wedge.mesh->normals().size(), 3u);
    for (vec3 n : wedge.mesh->normals()) EXPECT_EQ(n, (vec3{0.0f, 0.0f, 1.0f}));
}

TEST(LookMeshes, ALookResolvesItsMeshAgainstItsFilesFolder) {
    const Loaded<EmitterFile> read = read_mesh_look("crate.obj");
    ASSERT_TRUE(read.ok()) << messages(read.diagnostics);
    const render::MeshDesc& mesh = read.value->render->mesh;
    ASSERT_NE(mesh.geometry, nullptr);
    EXPECT_EQ(mesh.geometry->triangle_count(), 12u);
    EXPECT_EQ(mesh.normals, render::MeshNormals::smooth);
    EXPECT_TRUE(mesh.fit_to_unit);

    // The JSON keeps the path; reading it again gives an equal look (same content).
    const Loaded<EmitterFile> again =
        read_emitter_file_json(write_emitter_json(*read.value), (kMeshes / "again.emitter.json").string());
    ASSERT_TRUE(again.ok()) << messages(again.diagnostics);
    EXPECT_NE(again.value->render->mesh.geometry, mesh.geometry);
    EXPECT_EQ(*again.value->render, *read.value->render);
}

TEST(LookMeshes, AMissingOrBadMeshFileIsAnErrorOnThePath) {
    const Loaded<EmitterFile> missing = read_mesh_look("nope.obj");
    EXPECT_FALSE(missing.ok());
    EXPECT_NE(
        messages(missing.diagnostics).find("render.mesh.path: cannot read \"nope.obj\": No such file or directory"),
        std::string::npos)
        << messages(missing.diagnostics);
    const Loaded<EmitterFile> bad = read_mesh_look("broken.obj");
    EXPECT_FALSE(bad.ok());
    EXPECT_NE(messages(bad.diagnostics).find("render.mesh.path: cannot read \"broken.obj\": "), std::string::npos)
        << messages(bad.diagnostics);
    const Loaded<EmitterFile> none = read_mesh_look("");
    EXPECT_FALSE(none.ok());
    EXPECT_NE(messages(none.diagnostics).find("render.mesh.path: must name a mesh file"), std::string::npos)
        << messages(none.diagnostics);
}

TEST(LookMeshes, BinaryEmitterFilesCarryTheGeometry) {
    const Loaded<EmitterFile> read = read_mesh_look("tetra.ply");
    ASSERT_TRUE(read.ok()) << messages(read.diagnostics);
    // Decoded elsewhere: nothing is read from the mesh's folder.
    const Loaded<EmitterFile> decoded = decode_emitter_file(encode_emitter(*read.value), "/nowhere/e.emitter.bin");
    ASSERT_TRUE(decoded.ok()) << messages(decoded.diagnostics);
    ASSERT_NE(decoded.value->render->mesh.geometry, nullptr);
    EXPECT_TRUE(decoded.value->render->mesh.geometry->same_content(*read.value->render->mesh.geometry));
    EXPECT_EQ(*decoded.value->render, *read.value->render);
}

TEST(LookMeshes, BinaryScenesStoreEachMeshOnce) {
    const ResolvedRenderMesh crate = load_render_mesh(kMeshes / "crate.obj");
    ASSERT_NE(crate.mesh, nullptr);
    SceneFile file;
    for (int k = 0; k < 3; ++k) {
        SceneEmitter e;
        e.name = "crates " + std::to_string(k);
        e.emitter = std::make_shared<EmitterDesc>();
        file.scene.emitters.push_back(e);
        auto look = std::make_shared<render::RenderDesc>();
        look->shape = render::ParticleShape::mesh;
        look->mesh.path = "crate.obj";
        look->mesh.fit_to_unit = k != 1;
        if (k < 2) look->mesh.geometry = crate.mesh;                 // the third stores a path only
        if (k == 2) look->mesh.normals = render::MeshNormals::flat;  // and is no copy of the first
        file.looks.push_back(look);
    }
    const std::string once = encode_scene(file);
    const Loaded<SceneFile> decoded = decode_scene_file(once, "s.scene.bin", ReadOptions{.validate = false});
    ASSERT_TRUE(decoded.ok()) << messages(decoded.diagnostics);
    const auto& looks = decoded.value->looks;
    ASSERT_EQ(looks.size(), 3u);
    ASSERT_NE(looks[0]->mesh.geometry, nullptr);
    EXPECT_EQ(looks[0]->mesh.geometry, looks[1]->mesh.geometry);  // shared again, as written
    EXPECT_EQ(looks[2]->mesh.geometry, nullptr);
    EXPECT_FALSE(looks[1]->mesh.fit_to_unit);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(*looks[k], *file.looks[k]);

    // A second look drawing the same mesh adds its index, not the mesh again.
    file.looks[2]->mesh.geometry = crate.mesh;
    EXPECT_EQ(encode_scene(file).size(), once.size());
}

TEST(LookMeshes, Version5LightsMigrate) {
    const std::string text = R"({"format": "mote.emitter", "version": 5, "render": {"light": {
 "mode": "per_particle", "use_particle_color": true}}})";
    const Loaded<EmitterFile> read = read_emitter_file_json(text, "old.emitter.json");
    ASSERT_TRUE(read.ok()) << messages(read.diagnostics);
    EXPECT_TRUE(read.diagnostics.empty()) << messages(read.diagnostics);
    const render::LightDesc& light = read.value->render->light;
    EXPECT_EQ(light.color_source, render::LightColor::particle);
    EXPECT_EQ(light.subsample, 8u);  // version 5's default max_lights
    EXPECT_EQ(light.specular, 0.0f);

    const std::string capped = R"({"format": "mote.scene", "version": 5, "emitters": [{"emitter": {"render": {
 "light": {"mode": "per_particle", "use_particle_color": false, "max_lights": 3}}}}]})";
    const Loaded<SceneFile> scene = read_scene_file_json(capped, "old.scene.json", nullptr);
    ASSERT_TRUE(scene.ok()) << messages(scene.diagnostics);
    EXPECT_TRUE(scene.diagnostics.empty()) << messages(scene.diagnostics);
    EXPECT_EQ(scene.value->looks[0]->light.subsample, 3u);
    EXPECT_EQ(scene.value->looks[0]->light.color_source, render::LightColor::fixed);
}

TEST(LookMeshes, Version5BinaryLightsAreReadByTheirVersion) {
    render::RenderDesc old;
    old.light.mode = render::LightMode::per_particle;
    old.light.color_source = render::LightColor::particle;
    old.light.subsample = 5;
    old.light.intensity = 0.25f;
    // A version 5 look's bytes: use_particle_color after color, max_lights after offset, nothing after.
    detail::ByteWriter out;
    detail::BinaryWriter writer(out, 5);
    writer.put(old);
    const std::size_t v5_size = out.bytes().size();
    detail::ByteWriter now;
    detail::BinaryWriter current(now);
    current.put(old);
    EXPECT_GT(now.bytes().size(), v5_size);  // version 6 adds fields

    detail::ByteReader bytes(out.bytes(), 0);
    detail::BinaryReader reader(bytes, 5);
    render::RenderDesc read;
    ASSERT_TRUE(reader.get(read));
    EXPECT_EQ(bytes.remaining(), 0u);
    EXPECT_EQ(read, old);  // the new fields at their defaults, which draw as version 5 did
    EXPECT_EQ(read.light.specular, 0.0f);
}

}  // namespace
}  // namespace mote::io
