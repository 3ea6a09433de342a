// Heightfield and mesh colliders in the editor: a heightfield respaced and
// its heights scaled, a mesh read from its file (again when it changed),
// each an undo step the running world follows; values the shape's rules
// refuse change nothing and show their problem beside the field; the same
// edits from a script.

#include <algorithm>
#include <chrono>
#include <limits>

#include <nlohmann/json.hpp>

#include "editor_test_support.hpp"
#include "script_commands.hpp"

namespace mote::editor {
namespace {

using test::ScratchFolder;

const std::vector<SceneCollider>& colliders(const Editor& editor) { return editor.document().file.scene.colliders; }
const HeightfieldShape& grid(const Editor& editor, std::size_t k) { return *colliders(editor)[k].collider.heightfield; }

/// A square of two triangles, 2 m wide, at height `y`; `fan` more triangles
/// (a strip along x) after it.
std::string quad_obj(float y, int fan = 0) {
    std::string text;
    const auto vertex = [&](float x, float z) {
        text += "v " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
    };
    vertex(-1, -1), vertex(1, -1), vertex(1, 1), vertex(-1, 1);
    text += "f 1 2 3\nf 1 3 4\n";
    for (int k = 0; k < fan; ++k) {
        vertex(1.0f + float(k + 1), -1), vertex(1.0f + float(k + 1), 1);
        const int a = 5 + 2 * k;  // the new pair; the previous pair is a - 2, a - 1 (2 and 3 for k = 0)
        const int prev_bottom = k == 0 ? 2 : a - 2, prev_top = k == 0 ? 3 : a - 1;
        text += "f " + std::to_string(prev_bottom) + " " + std::to_string(a) + " " + std::to_string(a + 1) + "\n";
        text +=
            "f " + std::to_string(prev_bottom) + " " + std::to_string(a + 1) + " " + std::to_string(prev_top) + "\n";
    }
    return text;
}

bool has_problem(const std::vector<Problem>& problems, const std::string& path, const std::string& rule_part) {
    for (const Problem& p : problems) {
        if (p.path == path && p.message().find(rule_part) != std::string::npos) return true;
    }
    return false;
}

/// A heightfield collider whose heights are 0.1 x (i + j) (a slope), at index 0.
Editor sloped_editor() {
    Editor editor;
    editor.add_collider(ColliderShape::heightfield);
    SceneCollider c = colliders(editor)[0];
    std::vector<float> heights(4 * 3);
    for (std::uint32_t j = 0; j < 3; ++j) {
        for (std::uint32_t i = 0; i < 4; ++i) heights[j * 4 + i] = 0.1f * float(i + j);
    }
    c.collider.heightfield = make_heightfield(4, 3, 0.5f, 0.25f, heights);
    editor.edit_collider(0, c);
    editor.seal();
    return editor;
}

TEST(ColliderGeometry, ANewHeightfieldIsAValidFlatGrid) {
    Editor editor;
    const std::size_t k = editor.add_collider(ColliderShape::heightfield);
    const HeightfieldShape& h = grid(editor, k);
    EXPECT_EQ(h.columns(), 17u);
    EXPECT_EQ(h.rows(), 17u);
    EXPECT_EQ(h.cell_x(), 0.25f);
    EXPECT_EQ(h.max_height(), 0.0f);
    EXPECT_TRUE(editor.collider_problems(k).empty());
    EXPECT_EQ(editor.simulation().world().colliders().size(), 1u) << "the world has it at once";

    // Switching another collider's shape to heightfield gives it the same grid (the script's way).
    editor.add_collider(ColliderShape::box);
    SceneCollider box = colliders(editor)[1];
    std::string key, error;
    ASSERT_TRUE(set_collider_field(box, "shape heightfield", key, error)) << error;
    ASSERT_NE(box.collider.heightfield, nullptr);
    EXPECT_EQ(*box.collider.heightfield, h);
}

TEST(ColliderGeometry, TheCellSizeIsOneDragStepTheWorldFollowsAndUndoes) {
    Editor editor = sloped_editor();
    const std::size_t steps = editor.history().steps();
    for (const float x : {0.6f, 0.7f, 0.8f})
        EXPECT_TRUE(editor.set_heightfield_cell_size(0, x, 0.3f, "heightfield.cell_size"));
    editor.seal();
    EXPECT_EQ(editor.history().steps(), steps + 1) << "a drag is one step";
    EXPECT_EQ(grid(editor, 0).cell_x(), 0.8f);
    EXPECT_EQ(grid(editor, 0).cell_z(), 0.3f);
    EXPECT_EQ(grid(editor, 0).height(3, 2), 0.1f * 5.0f) << "the heights stay";
    const World& world = editor.simulation().world();
    EXPECT_EQ(world.collider_desc(world.colliders()[0]).heightfield->cell_x(), 0.8f);
    ASSERT_TRUE(editor.undo());
    EXPECT_EQ(grid(editor, 0).cell_x(), 0.5f);
    EXPECT_EQ(world.collider_desc(world.colliders()[0]).heightfield->cell_x(), 0.5f);
}

TEST(ColliderGeometry, ARefusedCellSizeChangesNothingAndShowsItsRule) {
    Editor editor = sloped_editor();
    const std::size_t steps = editor.history().steps();
    EXPECT_FALSE(editor.set_heightfield_cell_size(0, -1.0f, 0.25f));
    EXPECT_EQ(editor.history().steps(), steps);
    EXPECT_EQ(grid(editor, 0).cell_x(), 0.5f);
    EXPECT_TRUE(has_problem(editor.collider_problems(0), "heightfield.cell_size.x", "must be > 0, got -1"));
    EXPECT_TRUE(editor.collider_problems(0).size() == 1u) << "only the refused edit's problem";
    // The next edit that works clears it.
    EXPECT_TRUE(editor.set_heightfield_cell_size(0, 1.0f, 0.25f));
    EXPECT_TRUE(editor.collider_problems(0).empty());
    EXPECT_FALSE(editor.set_heightfield_cell_size(0, 1.0f, 0.0f));
    EXPECT_TRUE(has_problem(editor.collider_problems(0), "heightfield.cell_size.z", "must be > 0"));
    editor.select_collider(0);
    EXPECT_TRUE(editor.collider_problems(0).empty()) << "a new selection starts clean";
}

TEST(ColliderGeometry, HeightsScaleAsOneStepAndAnOverflowIsRefused) {
    Editor editor = sloped_editor();
    const std::size_t steps = editor.history().steps();
    ASSERT_TRUE(editor.scale_heightfield_heights(0, 2.0f));
    ASSERT_TRUE(editor.scale_heightfield_heights(0, 1.5f));
    EXPECT_EQ(editor.history().steps(), steps + 2) << "each scale is its own step";
    EXPECT_FLOAT_EQ(grid(editor, 0).max_height(), 0.5f * 3.0f);
    EXPECT_FLOAT_EQ(grid(editor, 0).height(1, 1), 0.2f * 3.0f);
    EXPECT_EQ(grid(editor, 0).cell_x(), 0.5f) << "the spacing stays";
    ASSERT_TRUE(editor.undo());
    EXPECT_FLOAT_EQ(grid(editor, 0).max_height(), 0.5f * 2.0f);

    EXPECT_FALSE(editor.scale_heightfield_heights(0, std::numeric_limits<float>::infinity()));
    EXPECT_TRUE(has_problem(editor.collider_problems(0), "heightfield.height_scale", "must be finite"));
    ASSERT_TRUE(editor.scale_heightfield_heights(0, 1e30f));
    EXPECT_FALSE(editor.scale_heightfield_heights(0, 1e10f)) << "1e30 m x 1e10 is past a float";
    EXPECT_TRUE(has_problem(editor.collider_problems(0), "heightfield.height_scale", "every height finite"));
    EXPECT_FLOAT_EQ(grid(editor, 0).max_height(), 1e30f) << "unchanged";
    EXPECT_FALSE(editor.scale_heightfield_heights(7, 2.0f)) << "no such collider";
}

class MeshCollider : public ::testing::Test {
protected:
    void SetUp() override {
        test::write_text(folder_.path() / "ramp.obj", quad_obj(0.5f));
        ASSERT_TRUE(editor_.save_as(folder_.path() / "level.scene.json"));  // mesh paths are relative to it
        index_ = editor_.add_collider(ColliderShape::mesh);
    }
    const SceneCollider& mesh_collider() const { return colliders(editor_)[index_]; }

    ScratchFolder folder_;
    Editor editor_;
    std::size_t index_ = 0;
};

TEST_F(MeshCollider, AFileLoadsAsOneStepAndTheWorldHasIt) {
    EXPECT_TRUE(has_problem(editor_.collider_problems(index_), "mesh", "must be set"))
        << "a new mesh collider has no mesh yet";
    EXPECT_TRUE(editor_.simulation().world().colliders().empty()) << "the world leaves it out until it has one";
    std::string error;
    ASSERT_TRUE(editor_.load_collider_mesh(index_, "ramp.obj", &error)) << error;
    EXPECT_EQ(mesh_collider().mesh_path, "ramp.obj");
    ASSERT_NE(mesh_collider().collider.mesh, nullptr);
    EXPECT_EQ(mesh_collider().collider.mesh->triangle_count(), 2u);
    const Aabb& bounds = mesh_collider().collider.mesh->bounds();
    EXPECT_EQ(bounds.min, (vec3{-1.0f, 0.5f, -1.0f}));
    EXPECT_EQ(bounds.max, (vec3{1.0f, 0.5f, 1.0f}));
    EXPECT_TRUE(editor_.collider_problems(index_).empty());
    EXPECT_EQ(editor_.simulation().world().colliders().size(), 1u);
    ASSERT_TRUE(editor_.undo());
    EXPECT_EQ(mesh_collider().collider.mesh, nullptr);
    EXPECT_TRUE(mesh_collider().mesh_path.empty());
}

TEST_F(MeshCollider, AFileThatDoesNotLoadIsRefusedWithItsReason) {
    ASSERT_TRUE(editor_.load_collider_mesh(index_, "ramp.obj"));
    const std::size_t steps = editor_.history().steps();
    std::string error;
    EXPECT_FALSE(editor_.load_collider_mesh(index_, "missing.obj", &error));
    EXPECT_EQ(error, "mesh: must be a mesh file that loads (No such file or directory), got \"missing.obj\"");
    EXPECT_TRUE(has_problem(editor_.collider_problems(index_), "mesh", "(No such file or directory)"));
    EXPECT_EQ(editor_.history().steps(), steps);
    EXPECT_EQ(mesh_collider().mesh_path, "ramp.obj") << "the mesh that loaded stays";

    test::write_text(folder_.path() / "junk.obj", "this is not a mesh\n");
    EXPECT_FALSE(editor_.load_collider_mesh(index_, "junk.obj", &error));
    EXPECT_EQ(error.rfind("mesh: must be a mesh file that loads (", 0), 0u) << error;
    EXPECT_NE(error.find("), got \"junk.obj\""), std::string::npos) << error;
    EXPECT_FALSE(editor_.load_collider_mesh(index_, "", &error));
    EXPECT_EQ(error, "mesh: must name a mesh file (OBJ, PLY, or another assimp reads), got \"\"");
    EXPECT_EQ(editor_.history().steps(), steps);
}

TEST_F(MeshCollider, ReadingTheSamePathAgainTakesInTheChangedFile) {
    ASSERT_TRUE(editor_.load_collider_mesh(index_, "ramp.obj"));
    const std::size_t steps = editor_.history().steps();
    ASSERT_TRUE(editor_.load_collider_mesh(index_, "ramp.obj"));
    EXPECT_EQ(editor_.history().steps(), steps) << "an unchanged file is no step";
    test::write_text(folder_.path() / "ramp.obj", quad_obj(0.5f, 3));
    ASSERT_TRUE(editor_.load_collider_mesh(index_, "ramp.obj"));
    EXPECT_EQ(editor_.history().steps(), steps + 1);
    EXPECT_EQ(mesh_collider().collider.mesh->triangle_count(), 8u);
    EXPECT_EQ(mesh_collider().collider.mesh->bounds().max.x, 4.0f);
    const World& world = editor_.simulation().world();
    EXPECT_EQ(world.collider_desc(world.colliders()[0]).mesh->triangle_count(), 8u);
}

TEST_F(MeshCollider, SavedItReopensWithItsMeshAndTheFileIsWatched) {
    ASSERT_TRUE(editor_.load_collider_mesh(index_, "ramp.obj"));
    std::string error;
    ASSERT_TRUE(editor_.save(&error)) << error;
    const nlohmann::json file = nlohmann::json::parse(test::read_text(folder_.path() / "level.scene.json"));
    EXPECT_EQ(file["colliders"][0]["mesh"], "ramp.obj");

    Editor reopened;
    ASSERT_TRUE(reopened.open(folder_.path() / "level.scene.json", &error)) << error;
    ASSERT_EQ(colliders(reopened).size(), 1u);
    EXPECT_EQ(colliders(reopened)[0].collider, mesh_collider().collider);
    const std::vector<std::filesystem::path>& watched = reopened.watched_files();
    EXPECT_NE(std::find(watched.begin(), watched.end(), folder_.path() / "ramp.obj"), watched.end());

    // Another tool rewrites the mesh: the clean document reloads with it.
    test::write_text(folder_.path() / "ramp.obj", quad_obj(0.5f, 1));
    std::filesystem::last_write_time(folder_.path() / "ramp.obj",
                                     std::filesystem::file_time_type::clock::now() + std::chrono::seconds(2));
    EXPECT_TRUE(reopened.poll_files());
    EXPECT_EQ(colliders(reopened)[0].collider.mesh->triangle_count(), 4u);
}

// The smoke test's way: the geometry fields as script commands.
TEST_F(MeshCollider, AScriptEditsTheGeometry) {
    const auto run = [&](const std::string& line, std::string& error) {
        const ParsedScript script = parse_script(line);
        EXPECT_TRUE(script.ok()) << script.error;
        for (const ScriptCommand& command : script.commands) {
            if (!run_command(editor_, command, error)) return false;
        }
        return true;
    };
    std::string error;
    ASSERT_TRUE(
        run("edit_collider mesh ramp.obj; edit_collider name roof; add_collider heightfield;"
            "edit_collider heightfield.cell_size 0.5 0.4; edit_collider heightfield.height_scale 2;"
            "edit_collider heightfield.cell_size 0.6 0.4; undo",
            error))
        << error;
    ASSERT_EQ(colliders(editor_).size(), 2u);
    EXPECT_EQ(colliders(editor_)[0].name, "roof");
    EXPECT_EQ(colliders(editor_)[0].collider.mesh->triangle_count(), 2u);
    EXPECT_EQ(grid(editor_, 1).cell_x(), 0.5f) << "the last respacing undone";
    EXPECT_EQ(grid(editor_, 1).cell_z(), 0.4f);

    const auto fails = [&](const std::string& line) {
        std::string message;
        EXPECT_FALSE(run(line, message)) << line;
        return message;
    };
    EXPECT_EQ(fails("edit_collider heightfield.cell_size 0 1"), "heightfield.cell_size.x: must be > 0, got 0");
    EXPECT_EQ(fails("edit_collider heightfield.cell_size 1"),
              "the value of heightfield.cell_size does not read: \"heightfield.cell_size 1\"");
    EXPECT_EQ(fails("edit_collider heightfield.height_scale inf"),
              "the value of heightfield.height_scale does not read: \"heightfield.height_scale inf\"");
    EXPECT_EQ(fails("select_collider roof; edit_collider heightfield.height_scale 2"),
              "heightfield.height_scale needs a heightfield collider");
    EXPECT_EQ(fails("edit_collider mesh gone.obj"),
              "mesh: must be a mesh file that loads (No such file or directory), got \"gone.obj\"");
    EXPECT_EQ(grid(editor_, 1).cell_x(), 0.5f);
}

}  // namespace
}  // namespace mote::editor
