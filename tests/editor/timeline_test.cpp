// Seeking re-simulates from the nearest keyframe and ends in exactly the
// state playing up to that time gave.
#include "editor_test_support.hpp"

namespace mote::editor {
namespace {

Document fountain() {
    Editor editor;
    EXPECT_TRUE(editor.open(test::source_path("scenes/fountain.scene.json")));
    return editor.document();
}

// Hashes of the world after each tick of an uninterrupted run from play.
std::vector<std::uint64_t> played_hashes(const Document& doc, std::uint32_t ticks) {
    Simulation sim;
    sim.rebuild(doc);
    sim.play();
    std::vector<std::uint64_t> hashes{sim.world().state_hash()};
    for (std::uint32_t k = 0; k < ticks; ++k) {
        sim.step_ticks(1);
        hashes.push_back(sim.world().state_hash());
    }
    return hashes;
}

TEST(Timeline, SeekGivesTheStatePlayingGave) {
    const Document doc = fountain();
    const std::vector<std::uint64_t> played = played_hashes(doc, 200);
    Simulation sim(1.0f / 60.0f, 30);
    sim.rebuild(doc);
    sim.play();
    sim.step_ticks(200);
    EXPECT_EQ(sim.furthest_tick(), 200u);
    EXPECT_GE(sim.keyframes(), 7u);
    for (const std::uint64_t tick : {0ull, 1ull, 29ull, 30ull, 31ull, 95ull, 200ull, 17ull, 150ull, 149ull, 151ull}) {
        sim.seek(tick);
        EXPECT_EQ(sim.tick(), tick);
        EXPECT_EQ(sim.world().state_hash(), played[tick]) << "after a seek to tick " << tick;
    }
    // And playing on from a seek continues the same run.
    sim.seek(40);
    sim.step_ticks(60);
    EXPECT_EQ(sim.world().state_hash(), played[100]);
}

// A collider's scripted motion is on the scene clock: a seek places it where
// playing had it, so the sparks it flings come out the same.
TEST(Timeline, SeekReplaysACollidersMotion) {
    Editor editor;
    ASSERT_TRUE(editor.open(test::source_path("scenes/capsule_sparks.scene.json")));
    const Document doc = editor.document();
    const std::vector<std::uint64_t> played = played_hashes(doc, 150);
    Simulation sim(1.0f / 60.0f, 30);
    sim.rebuild(doc);
    sim.play();
    std::uint64_t hits = 0;
    for (int k = 0; k < 150; ++k) {
        sim.step_ticks(1);
        hits += sim.world().stats(sim.id(doc.uids[0])).collider_hits;
    }
    EXPECT_GT(hits, 0u);
    for (const std::uint64_t tick : {45ull, 150ull, 31ull, 100ull}) {
        sim.seek(tick);
        EXPECT_EQ(sim.world().state_hash(), played[tick]) << "after a seek to tick " << tick;
        const ColliderId capsule = sim.world().colliders().at(1);
        EXPECT_EQ(sim.world().collider_transform(capsule).position,
                  collider_pose(doc.file.scene.colliders[1], sim.time()).position);
    }
}

TEST(Timeline, EditorSeekTakesSeconds) {
    Editor editor;
    ASSERT_TRUE(editor.open(test::source_path("scenes/fountain.scene.json")));
    editor.play();
    editor.step(120);
    const std::uint64_t at_120 = editor.simulation().world().state_hash();
    editor.seek(0.5);
    EXPECT_EQ(editor.simulation().tick(), 30u);
    editor.seek(2.0);
    EXPECT_EQ(editor.simulation().tick(), 120u);
    EXPECT_EQ(editor.simulation().world().state_hash(), at_120);
    editor.seek(-3.0);
    EXPECT_EQ(editor.simulation().tick(), 0u);
}

TEST(Timeline, KeyframesThinOutOnALongPlay) {
    Simulation sim(1.0f / 60.0f, 1);
    Document doc;
    doc.insert(make_instance("e", test::small_emitter(20.0f)), nullptr, 0);
    sim.rebuild(doc);
    sim.play();
    sim.step_ticks(1000);
    EXPECT_LE(sim.keyframes(), 129u);
    const std::vector<std::uint64_t> played = played_hashes(doc, 1000);
    for (const std::uint64_t tick : {999ull, 3ull, 500ull}) {
        sim.seek(tick);
        EXPECT_EQ(sim.world().state_hash(), played[tick]) << tick;
    }
}

TEST(Timeline, AnEditMovesTheOriginToNow) {
    Editor editor;
    ASSERT_TRUE(editor.open(test::source_path("scenes/fountain.scene.json")));
    editor.play();
    editor.step(60);
    const InstanceUid uid = editor.document().uids.front();
    EmitterDesc desc = *editor.document().instance(uid)->emitter;
    desc.spawning.rate = 100.0f;
    editor.edit_emitter(uid, desc);
    EXPECT_EQ(editor.simulation().origin_tick(), 60u);
    EXPECT_EQ(editor.simulation().furthest_tick(), 60u);
    editor.step(30);
    const std::uint64_t at_90 = editor.simulation().world().state_hash();
    editor.seek(0.0);
    EXPECT_EQ(editor.simulation().tick(), 60u) << "not before the origin";
    editor.seek(1.5);
    EXPECT_EQ(editor.simulation().world().state_hash(), at_90);

    // A change of the look only does not touch the simulation.
    render::RenderDesc look;
    look.blending = render::Blending::alpha;
    editor.edit_look(uid, look);
    EXPECT_EQ(editor.simulation().origin_tick(), 60u);
    EXPECT_EQ(editor.simulation().furthest_tick(), 90u);
}

}  // namespace
}  // namespace mote::editor
