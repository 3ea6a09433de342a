// World force fields in the editor: added, edited and deleted as undo steps,
// their problems at their own paths, and followed by the running world.

#include "editor_test_support.hpp"

namespace mote::editor {
namespace {

const std::vector<SceneForceField>& fields(const Editor& editor) { return editor.document().file.scene.force_fields; }

TEST(ForceFields, AddEditUndoAndTheWorldFollows) {
    Editor editor = test::two_instance_editor();
    const std::size_t k = editor.add_force_field(ForceFieldKind::vortex);
    ASSERT_EQ(k, 0u);
    EXPECT_EQ(fields(editor)[0].name, "vortex");
    const World& world = editor.simulation().world();
    ASSERT_EQ(world.force_fields().size(), 1u);
    EXPECT_EQ(world.force_field_desc(world.force_fields()[0]).kind, ForceFieldKind::vortex);

    SceneForceField draft = fields(editor)[0];
    for (const float s : {2.0f, 2.5f, 3.0f}) {  // a drag: one step
        draft.field.strength = s;
        editor.edit_force_field(0, draft, "strength");
    }
    editor.seal();
    EXPECT_EQ(world.force_field_desc(world.force_fields()[0]).strength, 3.0f);

    // An invalid edit is kept in the document with its problem; the world has only valid fields.
    draft.field.volume = FieldVolume::sphere;
    draft.field.radius = -1.0f;
    editor.edit_force_field(0, draft, "radius");
    editor.seal();
    const std::vector<Problem> problems = editor.force_field_problems(0);
    ASSERT_FALSE(problems.empty());
    EXPECT_EQ(problems[0].path, "radius");
    EXPECT_TRUE(world.force_fields().empty());

    ASSERT_TRUE(editor.undo());  // the radius
    EXPECT_EQ(world.force_fields().size(), 1u);
    ASSERT_TRUE(editor.undo());  // the strength drag
    EXPECT_EQ(fields(editor)[0].field.strength, 1.0f);
    editor.remove_force_field(0);
    EXPECT_TRUE(fields(editor).empty());
    EXPECT_TRUE(world.force_fields().empty());
    ASSERT_TRUE(editor.undo());
    EXPECT_EQ(fields(editor).size(), 1u);
}

}  // namespace
}  // namespace mote::editor
