// Live reload: a file changed on disk by someone else comes back into the
// editor, keeping the camera and the selection; unsaved work is never
// overwritten without asking.
#include <thread>

#include "mote/io/emitter_file.hpp"

#include "editor_test_support.hpp"

namespace mote::editor {
namespace {

using test::ScratchFolder;

// Rewrites the scene file as another tool would, with one emitter's rate changed.
void edit_on_disk(const std::filesystem::path& path, float rate) {
    Editor other;
    ASSERT_TRUE(other.open(path));
    const InstanceUid uid = other.document().uids.front();
    EmitterDesc desc = *other.document().instance(uid)->emitter;
    desc.spawning.rate = rate;
    other.edit_emitter(uid, desc);
    // Make sure the modification time moves even on coarse file systems.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_TRUE(other.save());
    std::filesystem::last_write_time(path, std::filesystem::file_time_type::clock::now() + std::chrono::seconds(2));
}

class Reload : public ::testing::Test {
protected:
    void SetUp() override {
        path_ = folder_.path() / "fountain.scene.json";
        std::filesystem::copy_file(test::source_path("scenes/fountain.scene.json"), path_);
        ASSERT_TRUE(editor_.open(path_));
    }
    float rate() const { return editor_.document().file.scene.emitters.front().emitter->spawning.rate; }

    ScratchFolder folder_;
    std::filesystem::path path_;
    Editor editor_;
};

TEST_F(Reload, ACleanDocumentReloadsKeepingCameraAndSelection) {
    editor_.camera.distance = 4.25f;
    const InstanceUid selected = editor_.selected();
    ASSERT_NE(selected, 0u);
    EXPECT_FALSE(editor_.poll_files()) << "nothing changed yet";
    edit_on_disk(path_, 42.0f);
    EXPECT_TRUE(editor_.poll_files());
    EXPECT_EQ(rate(), 42.0f);
    EXPECT_EQ(editor_.camera.distance, 4.25f);
    EXPECT_EQ(editor_.selected(), selected);
    EXPECT_FALSE(editor_.dirty());
    EXPECT_EQ(editor_.simulation().world().emitter_desc(editor_.simulation().id(selected))->spawning.rate, 42.0f);
    // The reload is an undo step.
    ASSERT_TRUE(editor_.undo());
    EXPECT_EQ(rate(), 600.0f);
    EXPECT_TRUE(editor_.dirty());
}

TEST_F(Reload, UpdatePollsTheFiles) {
    edit_on_disk(path_, 43.0f);
    editor_.poll_interval = 0.1;
    editor_.update(0.05);
    EXPECT_EQ(rate(), 600.0f);
    editor_.update(0.06);
    EXPECT_EQ(rate(), 43.0f);
}

TEST_F(Reload, UnsavedChangesWaitForTheUser) {
    editor_.rename(editor_.selected(), "mine");
    edit_on_disk(path_, 44.0f);
    EXPECT_FALSE(editor_.poll_files());
    EXPECT_EQ(editor_.external_change(), "fountain.scene.json");
    EXPECT_EQ(editor_.document().file.scene.emitters.front().name, "mine") << "not overwritten";
    editor_.keep_mine();
    EXPECT_EQ(editor_.external_change(), "");
    EXPECT_TRUE(editor_.dirty());

    edit_on_disk(path_, 45.0f);
    EXPECT_FALSE(editor_.poll_files());
    ASSERT_TRUE(editor_.reload());
    EXPECT_EQ(rate(), 45.0f);
    EXPECT_EQ(editor_.external_change(), "");
    ASSERT_TRUE(editor_.undo());
    EXPECT_EQ(editor_.document().file.scene.emitters.front().name, "mine") << "undo gives the work back";
}

TEST_F(Reload, OwnSavesAreNotChanges) {
    editor_.rename(editor_.selected(), "renamed");
    ASSERT_TRUE(editor_.save());
    EXPECT_FALSE(editor_.poll_files());
    EXPECT_EQ(editor_.external_change(), "");
}

TEST_F(Reload, AHalfWrittenFileIsReportedAndTheDocumentKept) {
    test::write_text(path_, "{\"format\": \"mote.scene\", \"version\": 1, \"emitters\": [");
    std::filesystem::last_write_time(path_, std::filesystem::file_time_type::clock::now() + std::chrono::seconds(3));
    EXPECT_FALSE(editor_.poll_files());
    EXPECT_EQ(editor_.document().size(), 1u);
    EXPECT_NE(editor_.status().find("cannot reload"), std::string::npos) << editor_.status();
}

TEST(ReloadEmitterFile, AChangedEmitterFileOfASceneReloads) {
    ScratchFolder folder;
    std::filesystem::copy_file(test::source_path("tests/cli/data/moving.scene.json"),
                               folder.path() / "moving.scene.json");
    std::filesystem::copy_file(test::source_path("tests/cli/data/lit.emitter.json"),
                               folder.path() / "lit.emitter.json");
    Editor editor;
    ASSERT_TRUE(editor.open(folder.path() / "moving.scene.json"));
    io::Loaded<io::EmitterFile> file = io::load_emitter_file(folder.path() / "lit.emitter.json");
    ASSERT_TRUE(file.ok());
    file.value->emitter->spawning.rate = 31.0f;
    ASSERT_TRUE(io::save_emitter(folder.path() / "lit.emitter.json", *file.value).ok());
    std::filesystem::last_write_time(folder.path() / "lit.emitter.json",
                                     std::filesystem::file_time_type::clock::now() + std::chrono::seconds(2));
    EXPECT_TRUE(editor.poll_files());
    EXPECT_EQ(editor.document().file.scene.emitters[0].emitter->spawning.rate, 31.0f);
    EXPECT_EQ(editor.document().file.scene.emitters[1].emitter->spawning.rate, 31.0f);
}

}  // namespace
}  // namespace mote::editor

namespace mote::editor {
namespace {

TEST(ReloadWhilePlaying, WaitsForStop) {
    test::ScratchFolder folder;
    const std::filesystem::path path = folder.path() / "fountain.scene.json";
    std::filesystem::copy_file(test::source_path("scenes/fountain.scene.json"), path);
    Editor editor;
    ASSERT_TRUE(editor.open(path));
    editor.play();
    edit_on_disk(path, 46.0f);
    EXPECT_FALSE(editor.poll_files());
    EXPECT_EQ(editor.external_change(), "fountain.scene.json");
    std::string error;
    EXPECT_FALSE(editor.reload(&error));
    EXPECT_NE(error.find("stop first"), std::string::npos) << error;
    editor.stop();
    ASSERT_TRUE(editor.reload(&error)) << error;
    EXPECT_EQ(editor.document().file.scene.emitters.front().emitter->spawning.rate, 46.0f);
    EXPECT_FALSE(editor.dirty());
}

}  // namespace
}  // namespace mote::editor
