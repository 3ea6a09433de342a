// Every kind of edit: it changes the document and the running world, undo
// gives back exactly the state before it, redo the state after it.
#include <functional>

#include "editor_test_support.hpp"

namespace mote::editor {
namespace {

using test::two_instance_editor;

// Applies `edit`, then checks undo and redo restore the states around it.
void expect_undoable(Editor& editor, const std::function<void(Editor&)>& edit) {
    const Document before = copy(editor.document());
    const std::size_t steps = editor.history().steps();
    edit(editor);
    const Document after = copy(editor.document());
    ASSERT_FALSE(same_content(before, after)) << "the edit changed nothing";
    EXPECT_EQ(editor.history().steps(), steps + 1) << "one edit, one undo step";
    EXPECT_TRUE(editor.dirty());
    ASSERT_TRUE(editor.undo());
    EXPECT_TRUE(same_content(editor.document(), before));
    ASSERT_TRUE(editor.redo());
    EXPECT_TRUE(same_content(editor.document(), after));
}

TEST(Edit, EmitterFieldIsUndoableAndReachesTheWorld) {
    Editor editor = two_instance_editor();
    const InstanceUid a = editor.find("a");
    expect_undoable(editor, [&](Editor& e) {
        EmitterDesc desc = *e.document().instance(a)->emitter;
        desc.spawning.rate = 999.0f;
        e.edit_emitter(a, desc, "spawning.rate");
    });
    const EmitterId id = editor.simulation().id(a);
    EXPECT_EQ(editor.simulation().world().emitter_desc(id)->spawning.rate, 999.0f);
    editor.undo();
    EXPECT_EQ(editor.simulation().world().emitter_desc(id)->spawning.rate, 200.0f);
}

TEST(Edit, LookIsUndoable) {
    Editor editor = two_instance_editor();
    const InstanceUid b = editor.find("b");
    expect_undoable(editor, [&](Editor& e) {
        render::RenderDesc look = *e.document().look(b);
        look.blending = render::Blending::alpha;
        look.color.gradient.keys.push_back({0.5f, vec3(0.1f, 0.2f, 0.3f)});
        e.edit_look(b, look, "render.color.gradient");
    });
}

TEST(Edit, PlacementIsUndoable) {
    Editor editor = two_instance_editor();
    const InstanceUid a = editor.find("a");
    expect_undoable(editor, [&](Editor& e) {
        ParentMotion motion;
        motion.type = ParentMotion::Type::circle;
        motion.radius = 2.0f;
        e.edit_placement(a, Transform{vec3(1.0f, 2.0f, 3.0f), quat(1.0f, 0.0f, 0.0f, 0.0f)}, vec3(0.5f), motion);
    });
    EXPECT_EQ(editor.simulation().world().transform(editor.simulation().id(a)).position.x, 2.0f)
        << "a circle of radius 2 about the origin starts on +x (phase 0 at time 0)";
}

TEST(Edit, RenameWorldAndViewAreUndoable) {
    Editor editor = two_instance_editor();
    expect_undoable(editor, [&](Editor& e) { e.rename(e.find("a"), "sparks"); });
    EXPECT_NE(editor.find("sparks"), 0u);
    expect_undoable(editor, [&](Editor& e) {
        SceneWorld world = e.document().file.scene.world;
        world.collision_iterations = 5;
        world.solver = SolverKind::reference;
        e.edit_world(world, "world.collision_iterations");
    });
    EXPECT_EQ(editor.simulation().world().desc().collision_iterations, 5u);
    expect_undoable(editor, [&](Editor& e) {
        render::ViewDesc view = e.document().file.view;
        view.background = vec3(1.0f, 0.0f, 0.0f);
        view.debug.bounds = true;
        e.edit_view(view, "view.background");
    });
    expect_undoable(editor, [&](Editor& e) {
        e.camera.distance = 3.0f;
        e.store_camera();
    });
    EXPECT_EQ(editor.document().file.view.camera.distance, 3.0f);
}

TEST(Edit, CreateDuplicateAndDeleteAreUndoable) {
    Editor editor = two_instance_editor();
    InstanceUid created = 0;
    expect_undoable(editor, [&](Editor& e) {
        created = e.create("c", test::small_emitter(10.0f), {});
        EXPECT_EQ(e.selected(), created);
    });
    EXPECT_FALSE(editor.simulation().id(created).is_null());
    editor.undo();
    EXPECT_TRUE(editor.simulation().id(created).is_null()) << "undoing a create removes the instance from the world";
    EXPECT_EQ(editor.selected(), 0u);
    editor.redo();

    const InstanceUid a = editor.find("a");
    InstanceUid copy_uid = 0;
    expect_undoable(editor, [&](Editor& e) { copy_uid = e.duplicate(a); });
    ASSERT_NE(copy_uid, 0u);
    EXPECT_EQ(editor.document().index_of(copy_uid), *editor.document().index_of(a) + 1);
    EXPECT_EQ(editor.document().instance(copy_uid)->name, "a copy");
    EXPECT_NE(editor.document().instance(copy_uid)->emitter, editor.document().instance(a)->emitter)
        << "a duplicate has its own desc";

    expect_undoable(editor, [&](Editor& e) { e.remove(a); });
    EXPECT_EQ(editor.document().instance(a), nullptr);
    editor.undo();
    EXPECT_NE(editor.document().instance(a), nullptr);
    EXPECT_FALSE(editor.simulation().id(a).is_null());
}

#ifdef MOTE_EDITOR_PRESETS
TEST(Edit, CreateFromPresetIsUndoable) {
    Editor editor;
    InstanceUid uid = 0;
    expect_undoable(editor, [&](Editor& e) {
        std::string error;
        uid = e.create_from_preset("burst", &error);
        EXPECT_EQ(error, "");
    });
    ASSERT_NE(uid, 0u);
    EXPECT_EQ(editor.document().instance(uid)->emitter->spawning.mode, SpawnMode::burst);
    EXPECT_TRUE(validate(*editor.document().instance(uid)->emitter).empty());
    std::string error;
    EXPECT_EQ(editor.create_from_preset("no-such-preset", &error), 0u);
    EXPECT_NE(error.find("no preset named \"no-such-preset\""), std::string::npos) << error;
    EXPECT_NE(error.find("continuous"), std::string::npos) << "lists the presets there are: " << error;
}
#endif

TEST(Edit, ASliderDragIsOneUndoStep) {
    Editor editor = two_instance_editor();
    const InstanceUid a = editor.find("a");
    const std::size_t steps = editor.history().steps();
    EmitterDesc desc = *editor.document().instance(a)->emitter;
    for (int k = 0; k < 50; ++k) {
        desc.spawning.rate = 200.0f + static_cast<float>(k);
        editor.edit_emitter(a, desc, "spawning.rate");
    }
    editor.seal();
    EXPECT_EQ(editor.history().steps(), steps + 1);
    editor.undo();
    EXPECT_EQ(editor.document().instance(a)->emitter->spawning.rate, 200.0f);
}

TEST(Edit, AnEditThatChangesNothingIsNoStep) {
    Editor editor = two_instance_editor();
    const InstanceUid a = editor.find("a");
    const std::size_t steps = editor.history().steps();
    editor.edit_emitter(a, *editor.document().instance(a)->emitter);
    editor.rename(a, "a");
    editor.edit_world(editor.document().file.scene.world);
    EXPECT_EQ(editor.history().steps(), steps);
}

TEST(Edit, SharedDescsChangeTogether) {
    Editor editor;
    ASSERT_TRUE(editor.open(test::source_path("tests/cli/data/moving.scene.json")));
    const InstanceUid circling = editor.find("circling");
    const InstanceUid sliding = editor.find("sliding");
    ASSERT_EQ(editor.document().instance(circling)->emitter, editor.document().instance(sliding)->emitter);
    EmitterDesc desc = *editor.document().instance(circling)->emitter;
    desc.spawning.rate = 12.0f;
    editor.edit_emitter(circling, desc);
    EXPECT_EQ(editor.document().instance(sliding)->emitter->spawning.rate, 12.0f)
        << "both instances name one emitter file";
    const World& world = editor.simulation().world();
    EXPECT_EQ(world.emitter_desc(editor.simulation().id(sliding))->spawning.rate, 12.0f);
}

TEST(Edit, InvalidValuesAreKeptAndReportedByPath) {
    Editor editor = two_instance_editor();
    const InstanceUid a = editor.find("a");
    EmitterDesc desc = *editor.document().instance(a)->emitter;
    desc.physics.collider.radius = FloatValue::fixed(-1.0f);
    editor.edit_emitter(a, desc, "physics.collider.radius");
    const std::vector<Problem> problems = editor.problems(a);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].path, "physics.collider.radius.value");
    EXPECT_EQ(problems[0].message(), "physics.collider.radius.value: must be > 0, got -1");

    render::RenderDesc look;
    look.size.scale = vec3(0.0f);
    editor.edit_look(a, look);
    bool found = false;
    for (const Problem& p : editor.problems(a)) found = found || p.path.rfind("render.size.scale", 0) == 0;
    EXPECT_TRUE(found);

    // The world keeps simulating the last valid desc meanwhile.
    editor.play(a);
    editor.step(30);
    EXPECT_GT(editor.simulation().world().stats(editor.simulation().id(a)).alive, 0u);
}

}  // namespace
}  // namespace mote::editor

namespace mote::editor {
namespace {

TEST(Edit, UndoingADeleteSelectsTheInstanceAgain) {
    Editor editor = test::two_instance_editor();
    const InstanceUid a = editor.find("a");
    editor.select(a);
    editor.remove(a);
    EXPECT_EQ(editor.selected(), 0u);
    editor.undo();
    EXPECT_EQ(editor.selected(), a);
}

TEST(Edit, UndoLabelsNameTheField) {
    Editor editor = test::two_instance_editor();
    const InstanceUid a = editor.find("a");
    EmitterDesc desc = *editor.document().instance(a)->emitter;
    desc.physics.collider.radius = FloatValue::fixed(0.2f);
    editor.edit_emitter(a, desc, "physics.collider.radius.value");
    EXPECT_EQ(editor.history().undo_label(), "Edit collider radius");
    SceneWorld world = editor.document().file.scene.world;
    world.max_substeps = 3;
    editor.edit_world(world);
    EXPECT_EQ(editor.history().undo_label(), "Edit physics settings");
    editor.rename(a, "sparks");
    EXPECT_EQ(editor.history().undo_label(), "Rename a to sparks");
}

}  // namespace
}  // namespace mote::editor
