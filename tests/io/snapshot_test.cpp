// Snapshots resume a run bit for bit.

#include <cmath>

#include <gtest/gtest.h>

#include "mote/io/snapshot_file.hpp"

#include "temp_folder.hpp"

namespace mote::io {
namespace {

// Two emitters sharing one desc and a third, colliding, with random
// lifetimes and radii (the optional particle columns), one moving in a
// circle, and a moving world collider.
SceneDesc busy_scene() {
    auto fountain = std::make_shared<EmitterDesc>();
    fountain->spawning.rate = 400.0f;
    fountain->instantiation.lifetime = {Lifetime::Mode::random, 1.5f, 0.5f, 2.0f};
    fountain->instantiation.velocity.mode = InitialVelocity::Mode::per_axis;
    fountain->physics.collider.type = ColliderType::sphere;
    fountain->physics.collider.radius = FloatValue::random(0.02f, 0.05f);
    fountain->physics.collider.inter_collisions = true;
    fountain->physics.boundary.type = BoundaryType::plane;
    auto local = std::make_shared<EmitterDesc>();
    local->space = {SimulationSpace::local, true, 0.5f};
    local->spawning.mode = SpawnMode::burst;
    local->spawning.count = 25;
    local->spawning.burst_period = 0.3f;
    SceneDesc scene;
    scene.world.update_mode = UpdateMode::fixed_time_step;
    scene.emitters = {{"a", {}, {}, {}, fountain, ""},
                      {"b", {{2, 0, 0}, {1, 0, 0, 0}}, {}, {}, fountain, ""},
                      {"c", {}, {}, {}, local, ""}};
    scene.emitters[2].motion.type = ParentMotion::Type::circle;
    scene.emitters[2].motion.radius = 3.0f;
    // A kinematic paddle sweeping through the fountain: a resumed run places
    // it where its motion has it at the snapshot's time.
    SceneCollider paddle;
    paddle.collider.half_extents = {0.4f, 0.05f, 0.4f};
    paddle.collider.kinematic = true;
    paddle.motion.type = ParentMotion::Type::line;
    paddle.motion.from = {-1.0f, 0.6f, 0.0f};
    paddle.motion.to = {1.0f, 0.6f, 0.0f};
    paddle.motion.period = 0.7f;
    scene.colliders.push_back(paddle);
    return scene;
}

// Returns how many times particles met a world collider.
std::uint64_t run(BuiltWorld& built, const SceneDesc& scene, double& time, int frames) {
    std::uint64_t hits = 0;
    for (int f = 0; f < frames; ++f) {
        apply_motion(built.world, scene, built.ids, time);
        apply_collider_motion(built.world, scene, built.colliders, time + 1.0 / 60.0);
        built.world.step(1.0f / 60.0f);
        time += 1.0 / 60.0;
        for (const EmitterId id : built.ids) hits += built.world.stats(id).collider_hits;
    }
    return hits;
}

TEST(Snapshot, AResumedRunIsBitIdenticalToAnUninterruptedOne) {
    const SceneDesc scene = busy_scene();
    BuiltWorld original = build_world(scene);
    ASSERT_TRUE(original.problems.empty());
    original.world.play();
    double time = 0.0;
    run(original, scene, time, 90);

    const testing::TempFolder folder;
    const std::filesystem::path file = folder.path() / "run.snapshot.bin";
    ASSERT_TRUE(save_snapshot(file, take_snapshot(scene, original.world, time)).ok());
    const std::uint64_t hash_at_save = original.world.state_hash();

    const Loaded<Snapshot> loaded = load_snapshot(file);
    ASSERT_TRUE(loaded.ok()) << loaded.report();
    BuiltWorld resumed = resume(*loaded.value);
    ASSERT_TRUE(resumed.problems.empty()) << resumed.problems[0].message();
    EXPECT_EQ(resumed.world.state_hash(), hash_at_save);

    double resumed_time = loaded.value->time;
    EXPECT_EQ(resumed_time, time);
    run(original, scene, time, 120);
    EXPECT_GT(run(resumed, loaded.value->scene, resumed_time, 120), 0u) << "the paddle met no particle";
    EXPECT_EQ(resumed.world.state_hash(), original.world.state_hash());
    ASSERT_EQ(resumed.ids.size(), original.ids.size());
    std::size_t particles = 0;
    for (std::size_t k = 0; k < original.ids.size(); ++k) {
        const ParticleView a = original.world.particles(original.ids[k]);
        const ParticleView b = resumed.world.particles(resumed.ids[k]);
        ASSERT_EQ(a.size(), b.size());
        particles += a.size();
        for (std::size_t i = 0; i < a.size(); ++i) {
            ASSERT_EQ(a.position(i), b.position(i));
            ASSERT_EQ(a.velocity(i), b.velocity(i));
            ASSERT_EQ(a.id[i], b.id[i]);
            ASSERT_EQ(a.lifetime[i], b.lifetime[i]);
            ASSERT_EQ(a.radius[i], b.radius[i]);
        }
    }
    EXPECT_GT(particles, 500u);  // the test means something only with a busy world
}

// A lid the host sweeps over the fountain (no scripted motion: only the
// snapshot knows where it is), and the host's next move already set.
TEST(Snapshot, CollidersTheHostMovedResumeWhereItPutThem) {
    SceneDesc scene = busy_scene();
    SceneCollider lid;
    lid.name = "lid";
    lid.collider.half_extents = {0.5f, 0.05f, 0.5f};
    lid.collider.kinematic = true;
    lid.transform.position = {0.0f, 3.0f, 0.0f};
    scene.colliders.push_back(lid);
    const auto host = [](BuiltWorld& b, int f) {
        b.world.set_collider_transform(b.colliders[1], {{0.8f * std::sin(float(f) / 15.0f), 0.4f, 0.0f}, {1, 0, 0, 0}});
    };
    BuiltWorld original = build_world(scene);
    ASSERT_TRUE(original.problems.empty());
    original.world.play();
    double time = 0.0;
    std::uint64_t hits = 0;
    for (int f = 0; f < 90; ++f) host(original, f), hits += run(original, scene, time, 1);
    host(original, 90);
    const Snapshot taken = take_snapshot(scene, original.world, time);
    ASSERT_EQ(taken.state.colliders.size(), 2u);

    const Loaded<Snapshot> loaded = decode_snapshot(encode_snapshot(taken), "s.bin");
    ASSERT_TRUE(loaded.ok()) << loaded.report();
    EXPECT_EQ(loaded.value->state.colliders, taken.state.colliders);
    BuiltWorld resumed = resume(*loaded.value);
    ASSERT_TRUE(resumed.problems.empty()) << resumed.problems[0].message();
    EXPECT_EQ(resumed.world.collider_transform(resumed.colliders[1]),
              original.world.collider_transform(original.colliders[1]));
    EXPECT_EQ(resumed.world.capture_state().colliders, taken.state.colliders);
    double resumed_time = loaded.value->time;
    for (int f = 90; f < 150; ++f) {
        hits += run(original, scene, time, 1);
        run(resumed, loaded.value->scene, resumed_time, 1);
        host(original, f + 1), host(resumed, f + 1);
    }
    EXPECT_GT(hits, 0u) << "the particles met no collider";
    EXPECT_EQ(resumed.world.state_hash(), original.world.state_hash());
}

TEST(Snapshot, KeepsDescsSharedBetweenTheSceneAndTheInstances) {
    const SceneDesc scene = busy_scene();
    BuiltWorld built = build_world(scene);
    built.world.play();
    built.world.step(0.1f);
    const Loaded<Snapshot> back = decode_snapshot(encode_snapshot(take_snapshot(scene, built.world, 0.1)), "s.bin");
    ASSERT_TRUE(back.ok()) << back.report();
    const Snapshot& s = *back.value;
    EXPECT_EQ(s.scene, scene);
    ASSERT_EQ(s.state.emitters.size(), 3u);
    EXPECT_EQ(s.state.emitters[0].desc, s.scene.emitters[0].emitter);
    EXPECT_EQ(s.state.emitters[1].desc, s.scene.emitters[0].emitter);
    EXPECT_EQ(s.state.emitters[2].desc, s.scene.emitters[2].emitter);
    // The resumed world follows the scene's descs: an edit reaches both.
    BuiltWorld resumed = resume(s);
    EXPECT_EQ(resumed.world.emitter_desc(resumed.ids[0]), s.scene.emitters[0].emitter);
}

TEST(Snapshot, TheDescsBeingSimulatedAreValidatedToo) {
    const SceneDesc scene = busy_scene();
    BuiltWorld built = build_world(scene);
    built.world.play();
    built.world.step(0.1f);
    Snapshot snapshot = take_snapshot(scene, built.world, 0.1);
    ASSERT_TRUE(snapshot.state.emitters[1].has_active);
    snapshot.state.emitters[1].active.spawning.max_particles = 0;
    const Loaded<Snapshot> back = decode_snapshot(encode_snapshot(snapshot), "s.bin");
    EXPECT_FALSE(back.ok());
    ASSERT_EQ(back.diagnostics.size(), 1u);
    EXPECT_EQ(back.diagnostics[0].message(),
              "s.bin: state.emitters[1].active.spawning.max_particles: must be in [1, 100000000], got 0");
}

TEST(Snapshot, DamagedSnapshotsAreRefused) {
    const SceneDesc scene = busy_scene();
    BuiltWorld built = build_world(scene);
    built.world.play();
    built.world.step(0.5f);
    const std::string bytes = encode_snapshot(take_snapshot(scene, built.world, 0.5));
    for (std::size_t n = 0; n < bytes.size(); n += 97) {
        const Loaded<Snapshot> back = decode_snapshot(std::string_view(bytes).substr(0, n), "s.bin");
        ASSERT_FALSE(back.ok()) << n;
    }
    std::string flipped = bytes;
    flipped[bytes.size() / 2] = static_cast<char>(flipped[bytes.size() / 2] ^ 4);
    EXPECT_FALSE(decode_snapshot(flipped, "s.bin").ok());
}

}  // namespace
}  // namespace mote::io
