// World colliders in the editor: added, edited, duplicated and deleted as
// undo steps, followed by the running world, saved into the scene file, and
// driven headless by the script's collider commands.

#include <nlohmann/json.hpp>

#include "editor_test_support.hpp"
#include "script_commands.hpp"

namespace mote::editor {
namespace {

using test::ScratchFolder;

const std::vector<SceneCollider>& colliders(const Editor& editor) { return editor.document().file.scene.colliders; }

TEST(Colliders, AddEditUndoRedoAndTheWorldFollows) {
    Editor editor = test::two_instance_editor();
    const std::size_t k = editor.add_collider(ColliderShape::capsule);
    ASSERT_EQ(k, 0u);
    EXPECT_EQ(editor.selected_collider(), 0u);
    EXPECT_EQ(editor.selected(), 0u) << "a collider's selection replaces an instance's";
    EXPECT_EQ(colliders(editor)[0].name, "capsule");
    EXPECT_EQ(colliders(editor)[0].collider.shape, ColliderShape::capsule);
    EXPECT_EQ(editor.simulation().world().colliders().size(), 1u);

    // A drag is one step: edits of one field with no seal between them merge.
    SceneCollider draft = colliders(editor)[0];
    for (const float r : {0.3f, 0.35f, 0.4f}) {
        draft.collider.radius = r;
        editor.edit_collider(0, draft, "radius");
    }
    editor.seal();
    const std::size_t steps = editor.history().steps();
    draft.collider.kinematic = true;
    editor.edit_collider(0, draft, "kinematic");
    editor.seal();
    EXPECT_EQ(editor.history().steps(), steps + 1);
    const World& world = editor.simulation().world();
    ASSERT_EQ(world.colliders().size(), 1u);
    EXPECT_EQ(world.collider_desc(world.colliders()[0]).radius, 0.4f);
    EXPECT_TRUE(world.collider_desc(world.colliders()[0]).kinematic);

    ASSERT_TRUE(editor.undo());  // kinematic
    EXPECT_FALSE(colliders(editor)[0].collider.kinematic);
    ASSERT_TRUE(editor.undo());  // the whole drag
    EXPECT_EQ(colliders(editor)[0].collider.radius, 0.5f);
    EXPECT_EQ(world.collider_desc(world.colliders()[0]).radius, 0.5f);
    ASSERT_TRUE(editor.undo());  // the add
    EXPECT_TRUE(colliders(editor).empty());
    EXPECT_FALSE(editor.selected_collider()) << "the selection went with it";
    EXPECT_TRUE(editor.simulation().world().colliders().empty());
    ASSERT_TRUE(editor.redo());
    ASSERT_TRUE(editor.redo());
    EXPECT_EQ(colliders(editor)[0].collider.radius, 0.4f);
    EXPECT_EQ(editor.simulation().world().colliders().size(), 1u);
}

TEST(Colliders, DuplicateRenameDeleteAndProblems) {
    Editor editor;
    editor.add_collider(ColliderShape::plane);
    editor.add_collider(ColliderShape::box);
    editor.rename_collider(1, "crate");
    ASSERT_EQ(editor.duplicate_collider(1), std::optional<std::size_t>{2});
    EXPECT_EQ(colliders(editor)[2].name, "crate copy");
    EXPECT_EQ(editor.selected_collider(), 2u);
    EXPECT_FALSE(editor.duplicate_collider(7));
    editor.remove_collider(0);
    ASSERT_EQ(colliders(editor).size(), 2u);
    EXPECT_EQ(colliders(editor)[0].name, "crate");
    EXPECT_EQ(editor.selected_collider(), 1u) << "the selection follows its collider up the list";
    ASSERT_TRUE(editor.undo());
    EXPECT_EQ(colliders(editor)[0].name, "plane");

    // A motion on a static collider is a problem shown beside the field; the
    // world leaves an invalid collider out until it is fixed.
    SceneCollider draft = colliders(editor)[1];
    draft.motion.type = ParentMotion::Type::line;
    editor.edit_collider(1, draft, "motion.type");
    const std::vector<Problem> problems = editor.collider_problems(1);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].path, "motion.type");
    EXPECT_EQ(editor.simulation().world().colliders().size(), 2u);
    std::string error;
    ScratchFolder folder;
    EXPECT_FALSE(editor.save_as(folder.path() / "bad.scene.json", &error));
    EXPECT_NE(error.find("colliders[1].motion.type"), std::string::npos) << error;
}

// The smoke test's way: a script of commands, here run without a window.
TEST(Colliders, AScriptAddsEditsUndoesRedoesAndSavesThem) {
    ScratchFolder folder;
    const std::string saved = (folder.path() / "colliders.scene.json").string();
    Editor editor = test::two_instance_editor();
    const ParsedScript script = parse_script(
        "add_collider capsule; edit_collider name paddle; edit_collider radius 0.25; edit_collider kinematic true;"
        "edit_collider motion line; edit_collider motion.from -1 0.5 0; edit_collider motion.to 1 0.5 0;"
        "edit_collider restitution 0.9; undo; undo; redo; add_collider plane; edit_collider layer 3;"
        "select_collider paddle; frames 30; save " +
        saved);
    ASSERT_TRUE(script.ok()) << script.error;
    for (const ScriptCommand& command : script.commands) {
        std::string error;
        ASSERT_TRUE(run_command(editor, command, error)) << describe(command) << ": " << error;
    }
    // The capsule moved with its motion while the scene ran.
    const World& world = editor.simulation().world();
    ASSERT_EQ(world.colliders().size(), 2u);
    EXPECT_NE(world.collider_transform(world.colliders()[0]).position.x, -1.0f);

    const nlohmann::json file = nlohmann::json::parse(test::read_text(saved));
    ASSERT_EQ(file["colliders"].size(), 2u);
    const nlohmann::json& paddle = file["colliders"][0];
    EXPECT_EQ(paddle["name"], "paddle");
    EXPECT_EQ(paddle["shape"], "capsule");
    EXPECT_EQ(paddle["radius"], 0.25);
    EXPECT_EQ(paddle["kinematic"], true);
    EXPECT_EQ(paddle["motion"]["type"], "line");
    EXPECT_EQ(paddle["motion"]["from"], nlohmann::json::array({-1.0, 0.5, 0.0}));
    EXPECT_EQ(paddle["motion"]["to"], nlohmann::json::array({1.0, 0.5, 0.0})) << "redone";
    EXPECT_EQ(paddle["restitution"], 0.3) << "undone: the default";
    EXPECT_EQ(file["colliders"][1]["shape"], "plane");
    EXPECT_EQ(file["colliders"][1]["layer"], 3);

    const auto fails = [&](const std::string& line) {
        std::string error;
        EXPECT_FALSE(run_command(editor, parse_script(line).commands.at(0), error)) << line;
        return error;
    };
    EXPECT_EQ(fails("edit_collider bounce 1"), "\"bounce\" is not a collider field");
    EXPECT_EQ(fails("edit_collider radius wide"), "the value of radius does not read: \"radius wide\"");
    EXPECT_EQ(fails("add_collider wedge"), "expects a shape: plane, sphere, box, capsule, heightfield or mesh");
    EXPECT_EQ(fails("select_collider nobody"), "no collider is named \"nobody\"");
    EXPECT_EQ(fails("delete_collider"), "no collider is selected (select_collider NAME or add_collider SHAPE)");
}

}  // namespace
}  // namespace mote::editor
