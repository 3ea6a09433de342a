#include "editor_test_support.hpp"

namespace mote::editor {
namespace {

Document with_rate(float rate) {
    Document doc;
    doc.insert(make_instance("e", test::small_emitter(rate)), nullptr, 0);
    return doc;
}

float rate_of(const History& h) { return h.current().file.scene.emitters[0].emitter->spawning.rate; }

TEST(History, UndoAndRedoWalkTheStates) {
    History h(with_rate(1.0f));
    h.record("one", with_rate(2.0f));
    h.record("two", with_rate(3.0f));
    EXPECT_EQ(h.undo_label(), "two");
    ASSERT_TRUE(h.undo());
    EXPECT_EQ(rate_of(h), 2.0f);
    EXPECT_EQ(h.redo_label(), "two");
    ASSERT_TRUE(h.undo());
    EXPECT_EQ(rate_of(h), 1.0f);
    EXPECT_FALSE(h.undo());
    ASSERT_TRUE(h.redo());
    ASSERT_TRUE(h.redo());
    EXPECT_EQ(rate_of(h), 3.0f);
    EXPECT_FALSE(h.redo());
}

TEST(History, AnEditAfterUndoDropsTheRedo) {
    History h(with_rate(1.0f));
    h.record("one", with_rate(2.0f));
    h.undo();
    h.record("other", with_rate(5.0f));
    EXPECT_FALSE(h.can_redo());
    h.undo();
    EXPECT_EQ(rate_of(h), 1.0f);
}

TEST(History, EditsWithOneKeyMergeUntilSealed) {
    History h(with_rate(1.0f));
    for (float r = 2.0f; r <= 10.0f; r += 1.0f) h.record("rate", with_rate(r), "spawning.rate");
    EXPECT_EQ(h.steps(), 2u);
    EXPECT_EQ(rate_of(h), 10.0f);
    h.seal();
    h.record("rate", with_rate(11.0f), "spawning.rate");
    EXPECT_EQ(h.steps(), 3u);
    h.record("lifetime", with_rate(12.0f), "instantiation.lifetime");
    EXPECT_EQ(h.steps(), 4u);
    h.undo();
    h.undo();
    EXPECT_EQ(rate_of(h), 10.0f);
    h.undo();
    EXPECT_EQ(rate_of(h), 1.0f);  // the whole drag was one step
}

TEST(History, DirtyFollowsTheSavedState) {
    History h(with_rate(1.0f));
    EXPECT_FALSE(h.dirty());
    h.record("one", with_rate(2.0f));
    EXPECT_TRUE(h.dirty());
    h.undo();
    EXPECT_FALSE(h.dirty());  // back where the file is
    h.redo();
    h.mark_saved();
    EXPECT_FALSE(h.dirty());
    h.undo();
    EXPECT_TRUE(h.dirty());
    h.redo();
    h.record("merge", with_rate(3.0f), "k");
    h.record("merge", with_rate(4.0f), "k");
    EXPECT_TRUE(h.dirty());
    h.mark_unsaved();
    h.undo();
    h.redo();
    EXPECT_TRUE(h.dirty());
}

TEST(History, CapacityDropsTheOldest) {
    History h(with_rate(0.0f), 4);
    for (int k = 1; k <= 10; ++k) h.record("edit", with_rate(static_cast<float>(k)));
    EXPECT_EQ(h.steps(), 4u);
    while (h.undo()) {
    }
    EXPECT_EQ(rate_of(h), 7.0f);
    EXPECT_TRUE(h.dirty());  // the saved state is gone
}

TEST(History, RewindForgetsWhatCameAfterTheMark) {
    History h(with_rate(1.0f));
    h.record("one", with_rate(2.0f));
    const History::Mark mark = h.mark();
    h.record("two", with_rate(3.0f));
    h.record("three", with_rate(4.0f));
    ASSERT_TRUE(h.rewind_to(mark));
    EXPECT_EQ(rate_of(h), 2.0f);
    EXPECT_FALSE(h.can_redo());
    h.undo();
    EXPECT_EQ(rate_of(h), 1.0f);
    EXPECT_FALSE(h.rewind_to(History::Mark{999999}));
}

}  // namespace
}  // namespace mote::editor
