// Mesh spawn shapes in files (version 7): JSON names the mesh file, read
// through the assimp reader against the folder of the file naming it;
// binary files carry the triangles; a file that cannot be used is an error
// on instantiation.shape.mesh.path.

#include <gtest/gtest.h>

#include "mote/io/emitter_file.hpp"
#include "mote/io/scene_file.hpp"

namespace mote::io {
namespace {

const std::filesystem::path kMeshes = std::filesystem::path(MOTE_SOURCE_DIR) / "tests" / "data" / "meshes";

std::string messages(const std::vector<Diagnostic>& diagnostics) {
    std::string text;
    for (const Diagnostic& d : diagnostics) text += d.message() + "\n";
    return text;
}

std::string shape_json(const std::string& mesh_path) {
    return R"({"instantiation": {"shape": {"type": "mesh", "emit_from": "surface", "mesh": {"path": ")" + mesh_path +
           R"(", "scale": 2.0}}}})";
}

Loaded<EmitterFile> read_mesh_emitter(const std::string& mesh_path) {
    std::string text = shape_json(mesh_path);
    text.insert(1, R"("format": "mote.emitter", "version": 7, )");
    return read_emitter_file_json(text, (kMeshes / "spawn.emitter.json").string());
}

TEST(SpawnMeshFiles, AnEmitterResolvesItsMeshAgainstItsFolder) {
    const Loaded<EmitterFile> read = read_mesh_emitter("crate.obj");
    ASSERT_TRUE(read.ok()) << messages(read.diagnostics);
    const MeshShape& mesh = read.value->emitter->instantiation.shape.mesh;
    ASSERT_NE(mesh.geometry, nullptr);
    EXPECT_EQ(mesh.geometry->indices.size(), 36u);  // the crate's 12 triangles
    EXPECT_EQ(mesh.scale, 2.0f);
    for (const vec3& v : mesh.geometry->vertices)
        EXPECT_FLOAT_EQ(std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}), 1.0f);
    // JSON keeps the path only: reading what it writes gives an equal desc.
    const Loaded<EmitterFile> again =
        read_emitter_file_json(write_emitter_json(*read.value), (kMeshes / "again.emitter.json").string());
    ASSERT_TRUE(again.ok()) << messages(again.diagnostics);
    EXPECT_EQ(*again.value->emitter, *read.value->emitter);
    EXPECT_EQ(write_emitter_json(*read.value).find("vertices"), std::string::npos);
}

TEST(SpawnMeshFiles, MissingOrBadFilesAreErrorsOnThePath) {
    const Loaded<EmitterFile> missing = read_mesh_emitter("nope.obj");
    EXPECT_FALSE(missing.ok());
    EXPECT_NE(messages(missing.diagnostics)
                  .find("instantiation.shape.mesh.path: cannot read \"nope.obj\": No such file or directory"),
              std::string::npos)
        << messages(missing.diagnostics);
    const Loaded<EmitterFile> bad = read_mesh_emitter("broken.obj");
    EXPECT_FALSE(bad.ok());
    EXPECT_NE(messages(bad.diagnostics).find("instantiation.shape.mesh.path: cannot read \"broken.obj\": "),
              std::string::npos)
        << messages(bad.diagnostics);
    // No path and no geometry: validate()'s rule.
    const Loaded<EmitterFile> none = read_mesh_emitter("");
    EXPECT_FALSE(none.ok());
    EXPECT_NE(messages(none.diagnostics).find("instantiation.shape.mesh"), std::string::npos)
        << messages(none.diagnostics);
}

TEST(SpawnMeshFiles, BinaryEmittersCarryTheTriangles) {
    const Loaded<EmitterFile> read = read_mesh_emitter("tetra.ply");
    ASSERT_TRUE(read.ok()) << messages(read.diagnostics);
    // Decoded elsewhere: nothing is read from the mesh's folder.
    const Loaded<EmitterFile> decoded = decode_emitter_file(encode_emitter(*read.value), "/nowhere/e.emitter.bin");
    ASSERT_TRUE(decoded.ok()) << messages(decoded.diagnostics);
    const MeshShape& mesh = decoded.value->emitter->instantiation.shape.mesh;
    ASSERT_NE(mesh.geometry, nullptr);
    EXPECT_EQ(*mesh.geometry, *read.value->emitter->instantiation.shape.mesh.geometry);
    EXPECT_EQ(*decoded.value->emitter, *read.value->emitter);

    // Other shapes' bytes carry no geometry: as long as before version 7 added it.
    EmitterDesc plain;
    const std::size_t plain_size = encode_emitter(plain).size();
    plain.instantiation.shape.mesh.geometry = read.value->emitter->instantiation.shape.mesh.geometry;
    EXPECT_EQ(encode_emitter(plain).size(), plain_size);

    // A truncated geometry is an error naming it.
    const std::string bytes = encode_emitter(*read.value);
    const Loaded<EmitterFile> cut = decode_emitter_file(bytes.substr(0, bytes.size() - 20), "cut.emitter.bin");
    EXPECT_FALSE(cut.ok());
}

TEST(SpawnMeshFiles, InlineSceneEmittersResolveAgainstTheScenesFolder) {
    const std::string text = R"({"format": "mote.scene", "version": 7, "emitters": [{"name": "a", "emitter": )" +
                             shape_json("crate.obj") + R"(}, {"name": "b", "emitter": )" + shape_json("nope.obj") +
                             "}]}";
    const Loaded<SceneFile> read = read_scene_file_json(text, (kMeshes / "s.scene.json").string(), EmitterResolver{});
    EXPECT_FALSE(read.ok());
    EXPECT_NE(messages(read.diagnostics).find("emitters[1].emitter.instantiation.shape.mesh.path: cannot read"),
              std::string::npos)
        << messages(read.diagnostics);
    EXPECT_EQ(messages(read.diagnostics).find("emitters[0]"), std::string::npos) << messages(read.diagnostics);

    // A scene of the good one, through binary and back.
    const std::string good = R"({"format": "mote.scene", "version": 7, "emitters": [{"name": "a", "emitter": )" +
                             shape_json("crate.obj") + "}]}";
    const Loaded<SceneFile> ok = read_scene_file_json(good, (kMeshes / "s.scene.json").string(), EmitterResolver{});
    ASSERT_TRUE(ok.ok()) << messages(ok.diagnostics);
    const Loaded<SceneFile> decoded = decode_scene_file(encode_scene(*ok.value), "/nowhere/s.scene.bin");
    ASSERT_TRUE(decoded.ok()) << messages(decoded.diagnostics);
    ASSERT_NE(decoded.value->scene.emitters[0].emitter->instantiation.shape.mesh.geometry, nullptr);
    EXPECT_EQ(*decoded.value->scene.emitters[0].emitter, *ok.value->scene.emitters[0].emitter);
}

}  // namespace
}  // namespace mote::io
