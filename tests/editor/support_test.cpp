// The profiler's ring and event counts, recent files and the file watcher.
#include <thread>

#include "editor_test_support.hpp"
#include "recent_files.hpp"

namespace mote::editor {
namespace {

TEST(Profiler, KeepsTheLastSamplesOldestFirst) {
    Profiler profiler(4);
    for (int k = 1; k <= 6; ++k) {
        FrameSample s;
        s.alive = static_cast<std::uint32_t>(k);
        profiler.record(s);
    }
    ASSERT_EQ(profiler.size(), 4u);
    EXPECT_EQ(profiler.at(0).alive, 3u);
    EXPECT_EQ(profiler.latest().alive, 6u);
    const std::vector<float> alive = profiler.series([](const FrameSample& s) { return s.alive; });
    EXPECT_EQ(alive, (std::vector<float>{3.0f, 4.0f, 5.0f, 6.0f}));
}

TEST(Profiler, TheEditorRecordsEveryStep) {
    Editor editor = test::two_instance_editor();
    editor.play();
    editor.step(20);
    ASSERT_EQ(editor.profiler().size(), 20u);
    const World& world = editor.simulation().world();
    std::uint32_t alive = 0;
    for (const EmitterId id : world.emitters()) alive += world.stats(id).alive;
    EXPECT_EQ(editor.profiler().latest().alive, alive);
    EXPECT_GT(editor.profiler().latest().alive, 0u);
}

// The last step's events per instance, as World::events gives them.
TEST(Profiler, CountsTheLastStepsEventsPerInstance) {
    World world;
    EmitterDesc d;
    d.spawning.mode = SpawnMode::flow;
    d.spawning.rate = 600.0f;
    d.instantiation.lifetime = {Lifetime::Mode::fixed, 0.1f, 0.1f, 0.1f};
    d.events.deaths = true;
    d.events.capacity = 3;
    world.play(world.create_emitter(std::make_shared<EmitterDesc>(d)));
    d.events.deaths = false;
    world.play(world.create_emitter(std::make_shared<EmitterDesc>(d)));
    Profiler profiler;
    for (int k = 0; k < 30; ++k) world.step(1.0f / 60.0f);
    profiler.record(world, 1.0);
    ASSERT_EQ(profiler.last_events().size(), 2u);
    const EventCounts& on = profiler.last_events()[0];
    EXPECT_EQ(on.deaths, 3u);
    EXPECT_EQ(on.deaths + on.dropped, world.stats(world.emitters()[0]).killed);
    EXPECT_EQ(profiler.last_events()[1].deaths, 0u);
    profiler.clear();
    EXPECT_TRUE(profiler.last_events().empty());
}

TEST(RecentFiles, NewestFirstWithoutDuplicatesAndKeptOnDisk) {
    test::ScratchFolder folder;
    RecentFiles recent(folder.path() / "config" / "recent.json", 3);
    EXPECT_EQ(recent.add(folder.path() / "a.scene.json"), "");
    recent.add(folder.path() / "b.scene.json");
    recent.add(folder.path() / "a.scene.json");
    recent.add(folder.path() / "c.scene.json");
    recent.add(folder.path() / "d.scene.json");
    ASSERT_EQ(recent.files().size(), 3u);
    EXPECT_EQ(recent.files()[0].filename(), "d.scene.json");
    EXPECT_EQ(recent.files()[2].filename(), "a.scene.json");
    RecentFiles again(folder.path() / "config" / "recent.json", 3);
    again.load();
    EXPECT_EQ(again.files(), recent.files());
    test::write_text(folder.path() / "config" / "recent.json", "{ not json");
    again.load();
    EXPECT_TRUE(again.files().empty());
}

TEST(FileWatcher, ReportsEachChangeOnce) {
    test::ScratchFolder folder;
    const std::filesystem::path file = folder.path() / "x.json";
    test::write_text(file, "1");
    FileWatcher watcher;
    watcher.watch({file, folder.path() / "absent.json"});
    EXPECT_TRUE(watcher.poll().empty());
    test::write_text(file, "22");
    EXPECT_EQ(watcher.poll(), std::vector<std::filesystem::path>{file});
    EXPECT_TRUE(watcher.poll().empty());
    test::write_text(folder.path() / "absent.json", "{}");
    EXPECT_EQ(watcher.poll().size(), 1u) << "a file that appears counts";
    test::write_text(file, "333");
    watcher.acknowledge(file);
    EXPECT_TRUE(watcher.poll().empty()) << "acknowledged: the editor's own save";
    std::filesystem::remove(file);
    EXPECT_EQ(watcher.poll().size(), 1u);
}

}  // namespace
}  // namespace mote::editor
