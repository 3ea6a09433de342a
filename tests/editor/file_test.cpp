// Open and save through the real file formats; the title marks unsaved
// changes; a document with problems is not saved.
#include "mote/io/emitter_file.hpp"
#include "mote/io/resource_cache.hpp"

#include "editor_test_support.hpp"

namespace mote::editor {
namespace {

using test::ScratchFolder;

TEST(File, OpenSaveAndOpenAgainGivesTheSameDocument) {
    ScratchFolder folder;
    Editor editor;
    ASSERT_TRUE(editor.open(test::source_path("scenes/fountain.scene.json")));
    EXPECT_EQ(editor.title(), "fountain.scene.json - mote-editor");
    EXPECT_EQ(editor.camera, editor.document().file.view.camera) << "the viewport starts at the file's camera";
    EXPECT_EQ(editor.selected(), editor.document().uids.front());

    const InstanceUid uid = editor.document().uids.front();
    EmitterDesc desc = *editor.document().instance(uid)->emitter;
    desc.spawning.rate = 123.5f;
    editor.edit_emitter(uid, desc);
    EXPECT_EQ(editor.title(), "fountain.scene.json* - mote-editor");

    for (const char* name : {"copy.scene.json", "copy.scene.bin"}) {
        std::string error;
        ASSERT_TRUE(editor.save_as(folder.path() / name, &error)) << error;
        EXPECT_FALSE(editor.dirty());
        EXPECT_EQ(editor.file().path, folder.path() / name);
        Editor reopened;
        ASSERT_TRUE(reopened.open(folder.path() / name, &error)) << error;
        EXPECT_TRUE(reopened.document().file.scene == editor.document().file.scene) << name;
        EXPECT_TRUE(reopened.document().file.view == editor.document().file.view) << name;
        ASSERT_NE(reopened.document().file.looks.front(), nullptr);
        EXPECT_TRUE(*reopened.document().file.looks.front() == *editor.document().file.looks.front()) << name;
    }
    EXPECT_EQ(editor.file().format, io::Format::binary);
}

TEST(File, SaveNeedsAPathAndRefusesProblems) {
    ScratchFolder folder;
    Editor editor = test::two_instance_editor();
    std::string error;
    EXPECT_FALSE(editor.save(&error));
    EXPECT_NE(error.find("Save As"), std::string::npos);

    ASSERT_TRUE(editor.save_as(folder.path() / "scene.scene.json", &error)) << error;
    const std::string saved = test::read_text(folder.path() / "scene.scene.json");
    EmitterDesc desc = *editor.document().instance(editor.find("a"))->emitter;
    desc.spawning.rate = -5.0f;
    editor.edit_emitter(editor.find("a"), desc);
    EXPECT_FALSE(editor.save(&error));
    EXPECT_NE(error.find("emitters[0].emitter.spawning.rate: must be"), std::string::npos) << error;
    EXPECT_EQ(test::read_text(folder.path() / "scene.scene.json"), saved) << "the file on disk is untouched";
    EXPECT_TRUE(editor.dirty());
}

TEST(File, UnsavedChangesFollowUndoToTheSavedState) {
    ScratchFolder folder;
    Editor editor = test::two_instance_editor();
    ASSERT_TRUE(editor.save_as(folder.path() / "s.scene.json"));
    EXPECT_FALSE(editor.dirty());
    editor.rename(editor.find("a"), "x");
    EXPECT_TRUE(editor.dirty());
    editor.undo();
    EXPECT_FALSE(editor.dirty());
    editor.redo();
    ASSERT_TRUE(editor.save());
    EXPECT_FALSE(editor.dirty());
    editor.undo();
    EXPECT_TRUE(editor.dirty());
    // Play and stop leave the unsaved state as it was.
    editor.play();
    editor.step(10);
    editor.stop();
    EXPECT_TRUE(editor.dirty());
}

TEST(File, EmitterFilesOpenAsOneInstanceAndSaveAsEmitterFiles) {
    ScratchFolder folder;
    Editor editor;
    std::string error;
    ASSERT_TRUE(editor.open(test::source_path("tests/cli/data/lit.emitter.json"), &error)) << error;
    EXPECT_EQ(editor.file().kind, FileKind::emitter);
    ASSERT_EQ(editor.document().size(), 1u);
    EXPECT_EQ(editor.document().file.scene.emitters.front().name, "lit");

    const InstanceUid uid = editor.document().uids.front();
    EmitterDesc desc = *editor.document().instance(uid)->emitter;
    desc.instantiation.lifetime.value = 2.5f;
    editor.edit_emitter(uid, desc);
    ASSERT_TRUE(editor.save_as(folder.path() / "lit.emitter.json", &error)) << error;
    io::Loaded<io::EmitterFile> loaded = io::load_emitter_file(folder.path() / "lit.emitter.json");
    ASSERT_TRUE(loaded.ok()) << loaded.report();
    EXPECT_TRUE(*loaded.value->emitter == desc);

    editor.create("second", test::small_emitter(), {});
    EXPECT_FALSE(editor.save_as(folder.path() / "two.emitter.json", &error));
    EXPECT_NE(error.find("one emitter"), std::string::npos) << error;
}

TEST(File, AScenesEmitterFilesAreSavedBesideItWhenChanged) {
    ScratchFolder folder;
    std::filesystem::copy_file(test::source_path("tests/cli/data/moving.scene.json"),
                               folder.path() / "moving.scene.json");
    std::filesystem::copy_file(test::source_path("tests/cli/data/lit.emitter.json"),
                               folder.path() / "lit.emitter.json");
    const std::string emitter_text = test::read_text(folder.path() / "lit.emitter.json");
    Editor editor;
    ASSERT_TRUE(editor.open(folder.path() / "moving.scene.json"));
    ASSERT_EQ(editor.watched_files().size(), 2u) << "the scene and the emitter file it names";

    editor.rename(editor.find("circling"), "orbiting");
    ASSERT_TRUE(editor.save());
    EXPECT_EQ(test::read_text(folder.path() / "lit.emitter.json"), emitter_text) << "unchanged: not rewritten";

    EmitterDesc desc = *editor.document().instance(editor.find("orbiting"))->emitter;
    desc.spawning.rate = 77.0f;
    editor.edit_emitter(editor.find("orbiting"), desc);
    ASSERT_TRUE(editor.save());
    io::Loaded<io::EmitterFile> emitter = io::load_emitter_file(folder.path() / "lit.emitter.json");
    ASSERT_TRUE(emitter.ok());
    EXPECT_EQ(emitter.value->emitter->spawning.rate, 77.0f);
    EXPECT_NE(emitter.value->render, nullptr) << "the file's look is kept";
    io::ResourceCache cache;
    io::Loaded<io::SceneFile> scene = io::load_scene_file(folder.path() / "moving.scene.json", cache);
    ASSERT_TRUE(scene.ok()) << scene.report();
    EXPECT_EQ(scene.value->scene.emitters[0].name, "orbiting");
    EXPECT_EQ(scene.value->scene.emitters[0].emitter_path, "lit.emitter.json");
    EXPECT_EQ(scene.value->scene.emitters[1].emitter->spawning.rate, 77.0f);
}

TEST(File, ABrokenFileIsNotOpenedAndTheDocumentStays) {
    Editor editor = test::two_instance_editor();
    std::string error;
    EXPECT_FALSE(editor.open(test::source_path("tests/cli/data/no_such.scene.json"), &error));
    EXPECT_FALSE(error.empty());
    EXPECT_FALSE(editor.open(test::source_path("tests/cli/data/broken.scene.json"), &error));
    EXPECT_NE(error.find("missing.emitter.json"), std::string::npos) << error;
    EXPECT_EQ(editor.document().size(), 2u);
}

TEST(File, NewSceneIsEmptyAndClean) {
    Editor editor = test::two_instance_editor();
    editor.new_scene();
    EXPECT_EQ(editor.document().size(), 0u);
    EXPECT_FALSE(editor.dirty());
    EXPECT_FALSE(editor.history().can_undo());
    EXPECT_EQ(editor.title(), "untitled - mote-editor");
}

}  // namespace
}  // namespace mote::editor

namespace mote::editor {
namespace {

TEST(File, AnEmitterFileIsNotSavedWithOtherThanOneInstance) {
    test::ScratchFolder folder;
    std::filesystem::copy_file(test::source_path("tests/cli/data/lit.emitter.json"),
                               folder.path() / "lit.emitter.json");
    const std::string original = test::read_text(folder.path() / "lit.emitter.json");
    Editor editor;
    ASSERT_TRUE(editor.open(folder.path() / "lit.emitter.json"));
    editor.create("second", test::small_emitter(), {});
    std::string error;
    EXPECT_FALSE(editor.save(&error));
    EXPECT_NE(error.find("one emitter; the scene has 2"), std::string::npos) << error;
    EXPECT_TRUE(editor.dirty()) << "nothing was saved: the second instance is not lost on quit";
    editor.undo();
    editor.remove(editor.document().uids.front());
    EXPECT_FALSE(editor.save(&error));
    EXPECT_NE(error.find("the scene has 0"), std::string::npos) << error;
    EXPECT_EQ(test::read_text(folder.path() / "lit.emitter.json"), original);
    ASSERT_TRUE(editor.save_as(folder.path() / "empty.scene.json", &error)) << error;
}

TEST(File, NothingIsSavedWhileTheScenePlays) {
    test::ScratchFolder folder;
    Editor editor = test::two_instance_editor();
    ASSERT_TRUE(editor.save_as(folder.path() / "s.scene.json"));
    const std::string saved = test::read_text(folder.path() / "s.scene.json");
    editor.play();
    editor.rename(editor.find("a"), "tuned");
    std::string error;
    EXPECT_FALSE(editor.save(&error));
    EXPECT_NE(error.find("stop first"), std::string::npos) << error;
    EXPECT_FALSE(editor.save_as(folder.path() / "other.scene.json", &error));
    EXPECT_FALSE(std::filesystem::exists(folder.path() / "other.scene.json"));
    EXPECT_EQ(test::read_text(folder.path() / "s.scene.json"), saved);
    editor.stop();
    EXPECT_FALSE(editor.dirty());
}

#ifdef MOTE_EDITOR_PRESETS
TEST(File, AScenePresetAddsAllItsInstancesAsOneStep) {
    Editor editor;
    std::string error;
    const InstanceUid first = editor.create_from_preset("moving_parent", &error);
    ASSERT_NE(first, 0u) << error;
    ASSERT_GE(editor.document().size(), 2u);
    EXPECT_EQ(editor.selected(), first);
    bool moving = false;
    for (const SceneEmitter& e : editor.document().file.scene.emitters) {
        moving = moving || e.motion.type != ParentMotion::Type::none;
        EXPECT_TRUE(validate_placement(e).empty());
    }
    EXPECT_TRUE(moving) << "the preset's parent motion comes with its instances";
    for (const auto& look : editor.document().file.looks) EXPECT_NE(look, nullptr);
    editor.undo();
    EXPECT_EQ(editor.document().size(), 0u) << "one undo step";
}
#endif

}  // namespace
}  // namespace mote::editor
