// Look files in the editor: instances naming one share its look, an edit of
// it is saved to the look file (the scene keeps naming it), a changed look
// file reloads into every instance, and live reload skips a file whose
// contents did not change.
#include <nlohmann/json.hpp>

#include "mote/io/look_file.hpp"

#include "editor_test_support.hpp"

namespace mote::editor {
namespace {

using nlohmann::json;
using test::ScratchFolder;

// Moves the file's modification time on, as a later write would.
void touch(const std::filesystem::path& path, int seconds = 2) {
    std::filesystem::last_write_time(path,
                                     std::filesystem::file_time_type::clock::now() + std::chrono::seconds(seconds));
}

render::RenderDesc ember() {
    render::RenderDesc look;
    look.shape = render::ParticleShape::cube;
    look.blending = render::Blending::alpha;
    return look;
}

class LookFiles : public ::testing::Test {
protected:
    void SetUp() override {
        look_ = folder_.path() / "ember.look.json";
        scene_ = folder_.path() / "embers.scene.json";
        ASSERT_TRUE(io::save_look(look_, ember()).ok());
        test::write_text(scene_, R"({"format": "mote.scene", "version": 6, "emitters": [
{"name": "left", "emitter": {"seed": 1, "render": "ember.look.json"}},
{"name": "right", "emitter": {"seed": 2, "render": "ember.look.json"}},
{"name": "own", "emitter": {"seed": 3, "render": {"shape": "sphere"}}}]})");
        ASSERT_TRUE(editor_.open(scene_));
    }
    const Document& doc() const { return editor_.document(); }
    InstanceUid uid(std::size_t k) const { return doc().uids[k]; }

    ScratchFolder folder_;
    std::filesystem::path look_, scene_;
    Editor editor_;
};

TEST_F(LookFiles, InstancesNamingOneLookFileShareItAndItIsWatched) {
    EXPECT_EQ(doc().look(uid(0)), doc().look(uid(1)));
    EXPECT_EQ(*doc().look(uid(0)), ember());
    EXPECT_EQ(doc().look_path(uid(0)), "ember.look.json");
    EXPECT_EQ(doc().look_path(uid(2)), "");
    const auto& watched = editor_.watched_files();
    EXPECT_NE(std::find(watched.begin(), watched.end(), look_), watched.end());
}

TEST_F(LookFiles, AnEditedLookIsSavedToItsFileAndTheSceneKeepsNamingIt) {
    render::RenderDesc look = *doc().look(uid(0));
    look.size.scale = vec3(0.3f);
    editor_.edit_look(uid(0), look);
    EXPECT_EQ(*doc().look(uid(1)), look) << "the instance sharing the file sees the edit";
    ASSERT_TRUE(editor_.save());
    const json scene = json::parse(test::read_text(scene_));
    EXPECT_EQ(scene["emitters"][0]["emitter"]["render"], "ember.look.json");
    EXPECT_EQ(scene["emitters"][1]["emitter"]["render"], "ember.look.json");
    EXPECT_EQ(scene["emitters"][2]["emitter"]["render"]["shape"], "sphere");
    const io::Loaded<render::RenderDesc> saved = io::load_look(look_);
    ASSERT_TRUE(saved.ok()) << saved.report();
    EXPECT_EQ(*saved.value, look);
    EXPECT_FALSE(editor_.poll_files()) << "the editor's own saves are no change";
}

TEST_F(LookFiles, AnUneditedLookFileIsNotRewritten) {
    const std::string before = test::read_text(look_);
    const auto time = std::filesystem::last_write_time(look_);
    editor_.rename(uid(2), "mine");
    ASSERT_TRUE(editor_.save());
    EXPECT_EQ(std::filesystem::last_write_time(look_), time);
    EXPECT_EQ(test::read_text(look_), before);
}

TEST_F(LookFiles, SavingABinarySceneStoresTheLooksInIt) {
    const std::filesystem::path binary = folder_.path() / "embers.scene.bin";
    ASSERT_TRUE(editor_.save_as(binary));
    EXPECT_EQ(doc().look_path(uid(0)), "") << "stored in the file, an undo step";
    Editor other;
    ASSERT_TRUE(other.open(binary));
    EXPECT_EQ(*other.document().look(other.document().uids[0]), ember());
}

TEST_F(LookFiles, AChangedLookFileReloadsIntoEveryInstanceSharingIt) {
    render::RenderDesc changed = ember();
    changed.shape = render::ParticleShape::sphere;
    ASSERT_TRUE(io::save_look(look_, changed).ok());
    touch(look_);
    EXPECT_TRUE(editor_.poll_files());
    EXPECT_EQ(*doc().look(uid(0)), changed);
    EXPECT_EQ(doc().look(uid(0)), doc().look(uid(1)));
    EXPECT_EQ(doc().look(uid(2))->shape, render::ParticleShape::sphere);
    EXPECT_FALSE(editor_.dirty());
}

TEST_F(LookFiles, ATouchedFileWithTheSameContentsIsNoChange) {
    touch(look_);
    touch(scene_);
    EXPECT_FALSE(editor_.poll_files());
    EXPECT_EQ(editor_.external_change(), "");
    EXPECT_EQ(editor_.history().steps(), 1u) << "no reload step";
    // The same bytes saved again by another tool: no change either.
    test::write_text(scene_, test::read_text(scene_));
    touch(scene_, 4);
    EXPECT_FALSE(editor_.poll_files());
    // A real change still reloads.
    std::string text = test::read_text(scene_);
    text.replace(text.find("\"seed\": 3"), 9, "\"seed\": 9");
    test::write_text(scene_, text);
    touch(scene_, 6);
    EXPECT_TRUE(editor_.poll_files());
    EXPECT_EQ(doc().instance(uid(2))->emitter->seed, 9u);
}

TEST_F(LookFiles, DuplicateGivesTheCopyItsOwnLook) {
    const InstanceUid copy = editor_.duplicate(uid(0));
    EXPECT_EQ(doc().look_path(copy), "");
    EXPECT_NE(doc().look(copy), doc().look(uid(0)));
    EXPECT_EQ(*doc().look(copy), ember());
}

TEST(LookFilesOfEmitterFiles, AnEmitterFileKeepsNamingItsLook) {
    ScratchFolder folder;
    std::filesystem::create_directories(folder.path() / "looks");
    ASSERT_TRUE(io::save_look(folder.path() / "looks" / "ember.look.json", ember()).ok());
    const std::filesystem::path emitter = folder.path() / "ember.emitter.json";
    test::write_text(emitter, R"({"format": "mote.emitter", "version": 6, "render": "looks/ember.look.json"})");
    Editor editor;
    ASSERT_TRUE(editor.open(emitter));
    const InstanceUid uid = editor.document().uids.front();
    EXPECT_EQ(editor.document().look_path(uid), "looks/ember.look.json");
    render::RenderDesc look = ember();
    look.visible = false;
    editor.edit_look(uid, look);
    ASSERT_TRUE(editor.save());
    EXPECT_EQ(json::parse(test::read_text(emitter))["render"], "looks/ember.look.json");
    EXPECT_EQ(*io::load_look(folder.path() / "looks" / "ember.look.json").value, look);
    // Saved elsewhere, the file holds the look itself.
    const std::filesystem::path moved = folder.path() / "looks" / "moved.emitter.json";
    ASSERT_TRUE(editor.save_as(moved));
    EXPECT_FALSE(json::parse(test::read_text(moved))["render"]["visible"].get<bool>());
}

TEST(FileWatcher, ReportsOnlyChangedContents) {
    ScratchFolder folder;
    const std::filesystem::path file = folder.path() / "a.txt";
    test::write_text(file, "one");
    FileWatcher watcher;
    watcher.watch({file});
    touch(file);
    EXPECT_TRUE(watcher.poll().empty()) << "touched, same bytes";
    test::write_text(file, "two");
    touch(file, 4);
    EXPECT_EQ(watcher.poll(), std::vector<std::filesystem::path>{file});
    EXPECT_TRUE(watcher.poll().empty()) << "reported once";
    std::filesystem::remove(file);
    EXPECT_EQ(watcher.poll(), std::vector<std::filesystem::path>{file}) << "a file that disappears changed";
    test::write_text(file, "two");
    EXPECT_EQ(watcher.poll(), std::vector<std::filesystem::path>{file}) << "so does one that appears";
}

}  // namespace
}  // namespace mote::editor
