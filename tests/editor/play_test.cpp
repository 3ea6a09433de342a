// The scene's play saves it; stop restores exactly what was saved (thesis
// 5.3.4), whatever was edited or simulated in between.
#include "editor_test_support.hpp"

namespace mote::editor {
namespace {

using test::two_instance_editor;

std::uint64_t fresh_world_hash(const Document& doc) {
    Simulation fresh;
    fresh.rebuild(doc);
    return fresh.world().state_hash();
}

TEST(Play, StopRestoresTheSceneAndTheWorld) {
    Editor editor = two_instance_editor();
    const Document before = copy(editor.document());
    const bool was_dirty = editor.dirty();
    const std::size_t steps = editor.history().steps();

    editor.play();
    EXPECT_EQ(editor.scene_play(), ScenePlay::playing);
    editor.step(60);
    const EmitterId a_id = editor.simulation().id(editor.find("a"));
    EXPECT_GT(editor.simulation().world().stats(a_id).alive, 0u);

    // Edits while playing take effect at once...
    EmitterDesc desc = *editor.document().instance(editor.find("a"))->emitter;
    desc.spawning.rate = 5.0f;
    editor.edit_emitter(editor.find("a"), desc);
    editor.rename(editor.find("b"), "renamed");
    editor.remove(editor.find("renamed"));
    editor.create("new", test::small_emitter(), {});
    editor.step(30);
    EXPECT_EQ(editor.document().size(), 2u);
    EXPECT_EQ(editor.find("b"), 0u);

    // ...and are gone when play stops.
    editor.stop();
    EXPECT_EQ(editor.scene_play(), ScenePlay::editing);
    EXPECT_TRUE(same_content(editor.document(), before));
    EXPECT_EQ(editor.dirty(), was_dirty);
    EXPECT_EQ(editor.history().steps(), steps) << "edits made while playing are not in the undo list";
    EXPECT_EQ(editor.simulation().world().state_hash(), fresh_world_hash(before));
    EXPECT_EQ(editor.simulation().tick(), 0u);
    for (const InstanceUid uid : editor.document().uids) {
        EXPECT_EQ(editor.simulation().state(uid), PlaybackState::stopped);
        EXPECT_EQ(editor.simulation().world().stats(editor.simulation().id(uid)).alive, 0u);
    }
}

TEST(Play, PlayingTwiceGivesTheSameRun) {
    Editor editor = two_instance_editor();
    editor.play();
    editor.step(90);
    const std::uint64_t first = editor.simulation().world().state_hash();
    editor.stop();
    editor.play();
    editor.step(90);
    EXPECT_EQ(editor.simulation().world().state_hash(), first);
}

TEST(Play, PauseFreezesTimeAndPlayResumes) {
    Editor editor = two_instance_editor();
    editor.play();
    editor.update(0.5);
    const std::uint64_t tick = editor.simulation().tick();
    EXPECT_GT(tick, 0u);
    editor.pause();
    EXPECT_EQ(editor.scene_play(), ScenePlay::paused);
    editor.update(0.5);
    EXPECT_EQ(editor.simulation().tick(), tick);
    editor.play();
    EXPECT_EQ(editor.scene_play(), ScenePlay::playing);
    editor.update(0.1);
    EXPECT_GT(editor.simulation().tick(), tick);
}

TEST(Play, UpdateStepsWholeTicksOfWallTimeTimesSpeed) {
    Editor editor = two_instance_editor();
    editor.play();
    editor.set_speed(2.0);
    for (int k = 0; k < 10; ++k) editor.update(1.0 / 60.0);
    EXPECT_EQ(editor.simulation().tick(), 20u);
    editor.set_speed(100.0);
    EXPECT_EQ(editor.speed(), 16.0);
    editor.set_speed(0.0);
    editor.update(1.0);
    EXPECT_EQ(editor.simulation().tick(), 20u);
}

TEST(Play, AnInstanceCanBePreviewedWhileEditing) {
    Editor editor = two_instance_editor();
    const InstanceUid a = editor.find("a");
    const InstanceUid b = editor.find("b");
    editor.play(a);
    editor.update(0.25);
    EXPECT_EQ(editor.scene_play(), ScenePlay::editing);
    EXPECT_GT(editor.simulation().world().stats(editor.simulation().id(a)).alive, 0u);
    EXPECT_EQ(editor.simulation().world().stats(editor.simulation().id(b)).alive, 0u);
    editor.pause(a);
    const std::uint32_t alive = editor.simulation().world().stats(editor.simulation().id(a)).alive;
    editor.update(0.25);
    EXPECT_EQ(editor.simulation().world().stats(editor.simulation().id(a)).alive, alive) << "nothing is playing";
    editor.restart(a);
    EXPECT_EQ(editor.simulation().state(a), PlaybackState::playing);
    editor.stop(a);
    EXPECT_EQ(editor.simulation().world().stats(editor.simulation().id(a)).alive, 0u);
}

TEST(Play, OpeningAFileWhilePlayingEndsPlay) {
    Editor editor = two_instance_editor();
    editor.play();
    ASSERT_TRUE(editor.open(test::source_path("scenes/fountain.scene.json")));
    EXPECT_EQ(editor.scene_play(), ScenePlay::editing);
    EXPECT_FALSE(editor.dirty());
    editor.stop();  // nothing to restore: harmless
    EXPECT_EQ(editor.document().size(), 1u);
}

}  // namespace
}  // namespace mote::editor

namespace mote::editor {
namespace {

TEST(Play, InstancesThatJoinAPlayingSceneStart) {
    Editor editor = test::two_instance_editor();
    editor.play();
    editor.step(5);
    const InstanceUid created = editor.create("late", test::small_emitter(), {});
    EXPECT_EQ(editor.simulation().state(created), PlaybackState::playing);
    EmitterDesc manual = test::small_emitter();
    manual.playback.start_on_play = false;
    const InstanceUid waiting = editor.create("manual", manual, {});
    EXPECT_EQ(editor.simulation().state(waiting), PlaybackState::stopped) << "it does not start on play";
    const InstanceUid a = editor.find("a");
    editor.remove(a);
    editor.undo();
    EXPECT_EQ(editor.simulation().state(a), PlaybackState::playing) << "a delete undone while playing";
    editor.stop();
    // While editing, new instances wait for play.
    EXPECT_EQ(editor.simulation().state(editor.create("idle", test::small_emitter(), {})), PlaybackState::stopped);
}

}  // namespace
}  // namespace mote::editor

namespace mote::editor {
namespace {

TEST(Play, RestartPlaysAgainAndStopStillRestoresTheFirstPlay) {
    Editor editor = test::two_instance_editor();
    const Document before = copy(editor.document());
    editor.play();
    editor.step(40);
    const std::uint64_t at_40 = editor.simulation().world().state_hash();
    editor.restart();
    EXPECT_EQ(editor.simulation().tick(), 0u);
    editor.step(40);
    EXPECT_EQ(editor.simulation().world().state_hash(), at_40) << "the same run again";
    editor.rename(editor.find("a"), "tuned");
    editor.restart();
    editor.stop();
    EXPECT_TRUE(same_content(editor.document(), before));
}

TEST(Play, SeeksStayInTheTimeline) {
    Editor editor = test::two_instance_editor();
    editor.play();
    editor.step(30);
    editor.seek(1e30);  // must not overflow the tick count, nor simulate ages
    EXPECT_EQ(editor.simulation().tick(), 30u);
    editor.seek(0.25);
    EXPECT_EQ(editor.simulation().tick(), 15u);
    editor.seek(std::nan(""));
    EXPECT_EQ(editor.simulation().tick(), 0u);
}

}  // namespace
}  // namespace mote::editor
