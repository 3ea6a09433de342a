// Heightfield and mesh colliders in scene files (version 3): the grid
// inline, meshes by path (OBJ, PLY through assimp, read once through the
// resource cache), binary scenes self-contained; bad grids and bad mesh
// files refused with messages that name the field and the reason.

#include <gtest/gtest.h>

#include "mote/io/mesh_file.hpp"
#include "mote/io/resource_cache.hpp"
#include "mote/io/scene_file.hpp"

#include "temp_folder.hpp"

namespace mote::io {
namespace {

using testing::TempFolder;
using testing::write_text;

// A pitched roof: two quads, written as triangles and as a quad (assimp triangulates).
constexpr const char* kRoofObj = R"(# a pitched roof
v -1 0 -1
v -1 0 1
v 0 0.5 -1
v 0 0.5 1
v 1 0 -1
v 1 0 1
f 1 2 4 3
f 3 4 6
f 3 6 5
)";

constexpr const char* kTrianglePly = R"(ply
format ascii 1.0
element vertex 3
property float x
property float y
property float z
element face 1
property list uchar int vertex_indices
end_header
0 0 0
1 0 0
0 0 1
3 0 1 2
)";

std::string scene_text(const std::string& colliders) {
    return R"({"format": "mote.scene", "version": 3, "emitters": [], "colliders": [)" + colliders + "]}";
}

constexpr const char* kField =
    R"({"name": "hill", "shape": "heightfield", "heightfield": {"columns": 3, "rows": 2, "cell_size": [0.5, 2],
        "heights": [0, 0.5, 0, 0.25, 1, 0.25]}})";

TEST(ColliderFiles, AHeightfieldIsStoredInlineAndSurvivesJsonBinaryJson) {
    const Loaded<SceneDesc> read = read_scene_json(scene_text(kField), "s.json", nullptr);
    ASSERT_TRUE(read.ok()) << read.report();
    const ColliderDesc& c = read.value->colliders.at(0).collider;
    ASSERT_NE(c.heightfield, nullptr);
    EXPECT_EQ(c.heightfield->columns(), 3u);
    EXPECT_EQ(c.heightfield->rows(), 2u);
    EXPECT_EQ(c.heightfield->cell_z(), 2.0f);
    EXPECT_EQ(c.heightfield->height(1, 1), 1.0f);
    const std::string text = write_scene_json(*read.value);
    const Loaded<SceneDesc> decoded = decode_scene(encode_scene(*read.value), "s.bin");
    ASSERT_TRUE(decoded.ok()) << decoded.report();
    EXPECT_EQ(*decoded.value, *read.value);
    EXPECT_EQ(write_scene_json(*decoded.value), text);
    const Loaded<SceneDesc> again = read_scene_json(text, "again.json", nullptr);
    ASSERT_TRUE(again.ok()) << again.report();
    EXPECT_EQ(*again.value, *read.value);
}

TEST(ColliderFiles, AMeshIsNamedByPathReadOnceAndStoredWhole) {
    TempFolder folder;
    std::filesystem::create_directories(folder.path() / "meshes");
    write_text(folder.path() / "meshes" / "roof.obj", kRoofObj);
    write_text(folder.path() / "meshes" / "one.ply", kTrianglePly);
    write_text(folder.path() / "a.scene.json",
               scene_text(R"({"name": "roof", "shape": "mesh", "mesh": "meshes/roof.obj"},
                             {"name": "again", "shape": "mesh", "mesh": "meshes/roof.obj"},
                             {"name": "one", "shape": "mesh", "mesh": "meshes/one.ply"})"));
    ResourceCache cache;
    const Loaded<SceneDesc> read = load_scene(folder.path() / "a.scene.json", cache);
    ASSERT_TRUE(read.ok()) << read.report();
    const std::vector<SceneCollider>& cs = read.value->colliders;
    ASSERT_NE(cs[0].collider.mesh, nullptr);
    EXPECT_EQ(cs[0].mesh_path, "meshes/roof.obj");
    EXPECT_EQ(cs[0].collider.mesh->triangle_count(), 4u);
    EXPECT_EQ(cs[0].collider.mesh->bounds().max.y, 0.5f);
    EXPECT_EQ(cs[0].collider.mesh, cs[1].collider.mesh);  // one file, one mesh
    EXPECT_EQ(cs[2].collider.mesh->triangle_count(), 1u);
    EXPECT_EQ(cache.mesh_count(), 2u);

    // Binary: the triangles travel with the file, which needs no mesh file to read.
    const Loaded<SceneDesc> decoded = decode_scene(encode_scene(*read.value), "a.scene.bin");
    ASSERT_TRUE(decoded.ok()) << decoded.report();
    EXPECT_EQ(*decoded.value, *read.value);
    // JSON again names the file.
    const std::string text = write_scene_json(*decoded.value);
    EXPECT_NE(text.find("\"mesh\": \"meshes/roof.obj\""), std::string::npos) << text;
    const Loaded<SceneDesc> again =
        read_scene_json(text, "a.scene.json", nullptr, {}, cache.mesh_resolver(folder.path()));
    ASSERT_TRUE(again.ok()) << again.report();
    EXPECT_EQ(*again.value, *read.value);
}

std::string first_error(const std::string& colliders, const std::filesystem::path& folder = {}) {
    ResourceCache cache;
    const Loaded<SceneDesc> read = read_scene_json(scene_text(colliders), "s.json", nullptr, {},
                                                   folder.empty() ? MeshResolver{} : cache.mesh_resolver(folder));
    EXPECT_FALSE(read.ok());
    return read.diagnostics.empty()
               ? ""
               : read.diagnostics.front().path + ": " + read.diagnostics.front().rule +
                     (read.diagnostics.front().value.empty() ? "" : ", got " + read.diagnostics.front().value);
}

TEST(ColliderFiles, BadMeshFilesAreRefusedWithTheirReason) {
    TempFolder folder;
    write_text(folder.path() / "garbage.obj", "this is not a mesh\x01\x02\n");
    write_text(folder.path() / "lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n");
    write_text(folder.path() / "flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
    EXPECT_EQ(first_error(R"({"shape": "mesh", "mesh": "missing.obj"})", folder.path()),
              "colliders[0].mesh: cannot read \"missing.obj\": No such file or directory");
    EXPECT_NE(first_error(R"({"shape": "mesh", "mesh": "garbage.obj"})", folder.path())
                  .find("colliders[0].mesh: cannot read \"garbage.obj\": "),
              std::string::npos);
    EXPECT_EQ(first_error(R"({"shape": "mesh", "mesh": "lines.obj"})", folder.path()),
              "colliders[0].mesh: cannot read \"lines.obj\": holds no triangles");
    EXPECT_EQ(first_error(R"({"shape": "mesh", "mesh": "flat.obj"})", folder.path()),
              "colliders[0].mesh: cannot read \"flat.obj\": indices: must make at least one triangle of non-zero "
              "area, got 1 triangles");
    EXPECT_EQ(first_error(R"({"shape": "mesh", "mesh": "."})", folder.path()),
              "colliders[0].mesh: cannot read \".\": not a regular file");
    EXPECT_EQ(first_error(R"({"shape": "mesh", "mesh": "missing.obj"})"),
              "colliders[0].mesh: cannot read \"missing.obj\": this reader was given no way to open mesh files");
    EXPECT_EQ(first_error(R"({"shape": "mesh"})"),
              "colliders[0].mesh: must be set for shape mesh (make_triangle_mesh), got none");
}

TEST(ColliderFiles, BadGridsAreRefusedWithTheirRule) {
    EXPECT_EQ(first_error(R"({"shape": "heightfield", "heightfield": {"columns": 2, "rows": 2, "cell_size": [1, 1],
                                                                    "heights": [0, 1, 2]}})"),
              "colliders[0].heightfield.heights: must hold columns x rows = 2 x 2 = 4 values, got 3");
    EXPECT_EQ(first_error(R"({"shape": "heightfield", "heightfield": {"columns": 2, "rows": 2, "cell_size": [1, 0],
                                                                    "heights": [0, 1, 2, 3]}})"),
              "colliders[0].heightfield.cell_size.z: must be > 0, got 0");
    EXPECT_EQ(
        first_error(R"({"shape": "heightfield", "heightfield": {"columns": 2, "rows": 2, "heights": [0, 1, 2, 3]}})"),
        "colliders[0].heightfield.cell_size: is missing; it must be [x, z] in metres");
    EXPECT_EQ(first_error(R"({"shape": "heightfield", "heightfield": {"columns": 2, "rows": 2, "cell_size": 1,
                                                                    "heights": [0, 1, 2, 3]}})"),
              "colliders[0].heightfield.cell_size: must be [x, z], two numbers, got 1");
    EXPECT_EQ(first_error(R"({"shape": "heightfield"})"),
              "colliders[0].heightfield: must be set for shape heightfield (make_heightfield), got none");
}

TEST(ColliderFiles, BadGeometryInBinaryIsRefused) {
    const Loaded<SceneDesc> read = read_scene_json(scene_text(kField), "s.json", nullptr);
    ASSERT_TRUE(read.ok()) << read.report();
    std::string bytes = encode_scene(*read.value);
    // Every truncation is refused cleanly (the header's CRC makes most flips a CRC error).
    for (std::size_t n = 0; n + 1 < bytes.size(); n += 7) {
        const Loaded<SceneDesc> cut = decode_scene(std::string_view(bytes).substr(0, n), "cut.bin");
        EXPECT_FALSE(cut.ok()) << n;
    }
}

}  // namespace
}  // namespace mote::io
