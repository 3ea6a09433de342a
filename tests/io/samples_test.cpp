// The sample files of every version under tests/data/ keep loading.

#include "samples.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "mote/io/angles.hpp"
#include "mote/io/emitter_file.hpp"
#include "mote/io/look_file.hpp"
#include "mote/io/resource_cache.hpp"
#include "mote/io/scene_file.hpp"
#include "mote/io/snapshot_file.hpp"

#include "temp_folder.hpp"

namespace mote::io {
namespace {

const std::filesystem::path kData = std::filesystem::path(MOTE_SOURCE_DIR) / "tests/data";

TEST(Samples, EveryVersionsFilesLoadWithoutAProblem) {
    int files = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(kData)) {
        const std::string name = entry.path().filename().string();
        if (!entry.is_regular_file() || entry.path().parent_path().filename().string().rfind('v', 0) != 0) continue;
        std::vector<Diagnostic> diagnostics;
        if (name.find(".emitter.") != std::string::npos) {
            diagnostics = load_emitter(entry.path()).diagnostics;
        } else if (name.find(".scene.") != std::string::npos) {
            ResourceCache cache;
            diagnostics = load_scene(entry.path(), cache).diagnostics;
        } else if (name.find(".look.") != std::string::npos) {
            diagnostics = load_look(entry.path()).diagnostics;
        } else if (name.find(".snapshot.") != std::string::npos) {
            const Loaded<Snapshot> snapshot = load_snapshot(entry.path());
            diagnostics = snapshot.diagnostics;
            if (snapshot.ok()) {
                EXPECT_TRUE(resume(*snapshot.value).problems.empty()) << name;
            }
        } else {
            continue;
        }
        EXPECT_TRUE(diagnostics.empty()) << entry.path() << ": "
                                         << (diagnostics.empty() ? "" : diagnostics[0].message());
        ++files;
    }
    EXPECT_GE(files, 6);
}

// The samples are compared with each other and with values they are known
// to hold, never with today's defaults: a default may change, a file may not.
TEST(Samples, Version1EmittersHoldWhatTheyWereWrittenWith) {
    const Loaded<EmitterDesc> json = load_emitter(kData / "v1/fountain.emitter.json");
    ASSERT_TRUE(json.ok()) << json.report();
    const Loaded<EmitterDesc> binary = load_emitter(kData / "v1/fountain.emitter.bin");
    ASSERT_TRUE(binary.ok()) << binary.report();
    EXPECT_EQ(*json.value, *binary.value);
    const EmitterDesc& d = *json.value;
    EXPECT_EQ(d.spawning.rate, 250.0f);
    EXPECT_EQ(d.spawning.interval.durations, (std::vector<float>{0.5f, 0.25f, 1.0f, 0.25f}));
    EXPECT_EQ(d.instantiation.shape.type, ShapeType::ring);
    EXPECT_EQ(d.instantiation.shape.orientation, quat_from_euler_degrees({15.0f, 30.0f, 0.0f}));
    EXPECT_EQ(d.physics.collider.radius, FloatValue::random(0.03f, 0.06f));
    EXPECT_EQ(d.seed, 2024u);
    const Loaded<EmitterDesc> sparks = load_emitter(kData / "v1/sparks.emitter.json");
    ASSERT_TRUE(sparks.ok()) << sparks.report();
    EXPECT_EQ(sparks.value->physics.forces.wind, (vec3{1.5f, 0.0f, -0.5f}));
}

TEST(Samples, Version1ScenesHoldWhatTheyWereWrittenWith) {
    ResourceCache cache;
    const Loaded<SceneDesc> json = load_scene(kData / "v1/showcase.scene.json", cache);
    ASSERT_TRUE(json.ok()) << json.report();
    const Loaded<SceneDesc> binary = load_scene(kData / "v1/showcase.scene.bin", cache);
    ASSERT_TRUE(binary.ok()) << binary.report();
    EXPECT_EQ(*json.value, *binary.value);
    const SceneDesc& s = *json.value;
    ASSERT_EQ(s.emitters.size(), 4u);
    EXPECT_EQ(s.emitters[0].emitter, s.emitters[1].emitter);  // one file, one desc
    EXPECT_EQ(*s.emitters[0].emitter, *load_emitter(kData / "v1/fountain.emitter.json").value);
    EXPECT_EQ(s.emitters[2].name, "sparks on a circle");
    EXPECT_EQ(s.emitters[2].motion.angular_speed, radians_from_degrees(90.0f));
    EXPECT_EQ(s.world.threads, 2u);
    EXPECT_EQ(binary.value->emitters[2].emitter, binary.value->emitters[3].emitter);  // binary keeps sharing
}

TEST(Samples, Version1SnapshotResumes) {
    const Loaded<Snapshot> snapshot = load_snapshot(kData / "v1/showcase.snapshot.bin");
    ASSERT_TRUE(snapshot.ok()) << snapshot.report();
    ResourceCache cache;
    EXPECT_EQ(snapshot.value->scene, *load_scene(kData / "v1/showcase.scene.json", cache).value);
    double time = 0.0;
    for (int f = 0; f < testing::kSampleSnapshotFrames; ++f) time += 1.0 / 60.0;  // as make_samples counted
    EXPECT_EQ(snapshot.value->time, time);
    BuiltWorld world = resume(*snapshot.value);
    ASSERT_TRUE(world.problems.empty());
    ASSERT_EQ(world.ids.size(), 4u);
    EXPECT_GT(world.world.particles(world.ids[0]).size(), 0u);
    world.world.step(1.0f / 60.0f);  // and runs on
}

// Version 1 files, written before the world colliders, read as meeting
// every layer with the default friction and no colliders in their scenes.
TEST(Samples, Version1FilesMigrateToVersion2) {
    const Loaded<EmitterDesc> v1 = load_emitter(kData / "v1/fountain.emitter.bin");
    ASSERT_TRUE(v1.ok()) << v1.report();
    const Collider& c = v1.value->physics.collider;
    EXPECT_EQ(c.layer_mask, kAllLayers);
    EXPECT_EQ(c.static_friction, Collider{}.static_friction);
    ResourceCache cache;
    EXPECT_TRUE(load_scene(kData / "v1/showcase.scene.bin", cache).value->colliders.empty());
}

TEST(Samples, Version2FilesHoldTheirColliders) {
    const Loaded<EmitterDesc> json = load_emitter(kData / "v2/fountain.emitter.json");
    const Loaded<EmitterDesc> binary = load_emitter(kData / "v2/fountain.emitter.bin");
    ASSERT_TRUE(json.ok() && binary.ok()) << json.report() << binary.report();
    EXPECT_EQ(*json.value, *binary.value);
    EXPECT_EQ(json.value->physics.collider.layer_mask, 0b101u);
    EXPECT_EQ(json.value->physics.collider.dynamic_friction, 0.7f);
    ResourceCache cache;
    const Loaded<SceneDesc> scene = load_scene(kData / "v2/showcase.scene.json", cache);
    const Loaded<SceneDesc> scene_binary = load_scene(kData / "v2/showcase.scene.bin", cache);
    ASSERT_TRUE(scene.ok() && scene_binary.ok()) << scene.report() << scene_binary.report();
    EXPECT_EQ(*scene.value, *scene_binary.value);
    ASSERT_EQ(scene.value->colliders.size(), 2u);
    EXPECT_EQ(scene.value->colliders[1].name, "post");
    EXPECT_EQ(scene.value->colliders[1].collider.shape, ColliderShape::capsule);
    EXPECT_EQ(scene.value->colliders[1].collider.half_height, 1.0f);
    EXPECT_EQ(scene.value->colliders[0].collider.layer, 2u);
    const Loaded<Snapshot> snapshot = load_snapshot(kData / "v2/showcase.snapshot.bin");
    ASSERT_TRUE(snapshot.ok()) << snapshot.report();
    EXPECT_EQ(snapshot.value->scene, *scene.value);
    BuiltWorld world = resume(*snapshot.value);
    ASSERT_TRUE(world.problems.empty());
    EXPECT_EQ(world.world.colliders().size(), 2u);
}

// Version 3 added friction between particles (on by default) and substeps
// for fast pairs: files of before read as they behaved, without either, in
// JSON (the migration) and binary alike.
TEST(Samples, OlderFilesReadWithoutTheFrictionBetweenParticlesOrExtraSubsteps) {
    ResourceCache cache;
    for (const char* version : {"v1", "v2"}) {
        const std::filesystem::path folder = kData / version;
        for (const char* name : {"fountain.emitter.json", "fountain.emitter.bin"}) {
            const Loaded<EmitterDesc> e = load_emitter(folder / name);
            ASSERT_TRUE(e.ok()) << e.report();
            EXPECT_FALSE(e.value->physics.collider.friction_between_particles) << version << "/" << name;
            EXPECT_EQ(e.value->physics.boundary.static_friction, 0.0f);
        }
        for (const char* name : {"showcase.scene.json", "showcase.scene.bin"}) {
            const Loaded<SceneDesc> scene = load_scene(folder / name, cache);
            ASSERT_TRUE(scene.ok()) << scene.report();
            EXPECT_EQ(scene.value->world.max_collision_substeps, 1u) << version << "/" << name;
            for (const SceneEmitter& e : scene.value->emitters) {
                EXPECT_FALSE(e.emitter->physics.collider.friction_between_particles) << version << "/" << name;
            }
        }
    }
    const Loaded<EmitterDesc> current = load_emitter(kData / "v3/fountain.emitter.json");
    ASSERT_TRUE(current.ok());
    EXPECT_TRUE(current.value->physics.collider.friction_between_particles);
}

TEST(Samples, Version3ScenesHoldTheirHeightfield) {
    ResourceCache cache;
    const Loaded<SceneDesc> scene = load_scene(kData / "v3/showcase.scene.json", cache);
    const Loaded<SceneDesc> scene_binary = load_scene(kData / "v3/showcase.scene.bin", cache);
    ASSERT_TRUE(scene.ok() && scene_binary.ok()) << scene.report() << scene_binary.report();
    EXPECT_EQ(*scene.value, *scene_binary.value);
    ASSERT_EQ(scene.value->colliders.size(), 4u);
    const ColliderDesc& mound = scene.value->colliders[3].collider;
    EXPECT_EQ(mound.shape, ColliderShape::heightfield);
    ASSERT_NE(mound.heightfield, nullptr);
    EXPECT_EQ(mound.heightfield->columns(), 4u);
    EXPECT_EQ(mound.heightfield->height(1, 1), 0.4f);
    const Loaded<Snapshot> snapshot = load_snapshot(kData / "v3/showcase.snapshot.bin");
    ASSERT_TRUE(snapshot.ok()) << snapshot.report();
    EXPECT_EQ(snapshot.value->scene, *scene.value);
    BuiltWorld world = resume(*snapshot.value);
    ASSERT_TRUE(world.problems.empty());
    EXPECT_EQ(world.world.colliders().size(), 4u);
}

// Version 4 snapshots keep where the host put the world colliders; version 3
// ones, written before, have no poses and resume with the scene's.
TEST(Samples, Version4SnapshotsKeepWhereTheHostPutTheColliders) {
    const Loaded<Snapshot> v3 = load_snapshot(kData / "v3/showcase.snapshot.bin");
    ASSERT_TRUE(v3.ok()) << v3.report();
    EXPECT_TRUE(v3.value->state.colliders.empty());
    const Loaded<Snapshot> snapshot = load_snapshot(kData / "v4/showcase.snapshot.bin");
    ASSERT_TRUE(snapshot.ok()) << snapshot.report();
    ASSERT_EQ(snapshot.value->state.colliders.size(), 4u);
    EXPECT_NE(snapshot.value->scene.colliders[1].transform, testing::kSampleMovedPost) << "not the scene's pose";
    BuiltWorld world = resume(*snapshot.value);
    ASSERT_TRUE(world.problems.empty());
    EXPECT_EQ(world.world.collider_transform(world.colliders[1]), testing::kSampleMovedPost);
    world.world.step(1.0f / 60.0f);  // and runs on
}

// Version 2 files, written before gameplay events, read with every kind off
// and no volumes; version 3 files hold both, the same in JSON and binary.
TEST(Samples, Version3FilesHoldTheirEventsAndVolumes) {
    const Loaded<EmitterDesc> v2 = load_emitter(kData / "v2/fountain.emitter.bin");
    ASSERT_TRUE(v2.ok()) << v2.report();
    EXPECT_EQ(v2.value->events, EventSettings{});
    ResourceCache cache;
    EXPECT_TRUE(load_scene(kData / "v2/showcase.scene.bin", cache).value->volumes.empty());

    const Loaded<EmitterDesc> json = load_emitter(kData / "v3/fountain.emitter.json");
    const Loaded<EmitterDesc> binary = load_emitter(kData / "v3/fountain.emitter.bin");
    ASSERT_TRUE(json.ok() && binary.ok()) << json.report() << binary.report();
    EXPECT_EQ(*json.value, *binary.value);
    EventSettings events = testing::sample_fountain().events;
    events.contacts = false;  // version 4
    EXPECT_EQ(json.value->events, events);
    EXPECT_TRUE(json.value->events.hits && json.value->events.deaths && !json.value->events.triggers);
    EXPECT_EQ(json.value->events.capacity, 256u);
    const Loaded<SceneDesc> scene = load_scene(kData / "v3/showcase.scene.json", cache);
    const Loaded<SceneDesc> scene_binary = load_scene(kData / "v3/showcase.scene.bin", cache);
    ASSERT_TRUE(scene.ok() && scene_binary.ok()) << scene.report() << scene_binary.report();
    EXPECT_EQ(*scene.value, *scene_binary.value);
    EXPECT_EQ(scene.value->volumes, testing::sample_scene().volumes);
    ASSERT_EQ(scene.value->volumes.size(), 2u);
    EXPECT_EQ(scene.value->volumes[1].volume.kind, VolumeKind::kill);
    const Loaded<Snapshot> snapshot = load_snapshot(kData / "v3/showcase.snapshot.bin");
    ASSERT_TRUE(snapshot.ok()) << snapshot.report();
    BuiltWorld world = resume(*snapshot.value);
    ASSERT_TRUE(world.problems.empty());
    EXPECT_EQ(world.world.volumes().size(), 2u);
    EXPECT_EQ(world.volumes.size(), 2u);
}

// Version 3 files, written before collision groups and contact events, read
// with neither; version 4 files hold both, the same in JSON and binary.
TEST(Samples, Version4FilesHoldTheirCollisionGroupAndContactEvents) {
    for (const char* name : {"v3/fountain.emitter.json", "v3/fountain.emitter.bin"}) {
        const Loaded<EmitterDesc> v3 = load_emitter(kData / name);
        ASSERT_TRUE(v3.ok()) << v3.report();
        EXPECT_EQ(v3.value->physics.collider.collision_group, 0u) << name;
        EXPECT_FALSE(v3.value->events.contacts) << name;
    }
    const Loaded<EmitterDesc> json = load_emitter(kData / "v4/fountain.emitter.json");
    const Loaded<EmitterDesc> binary = load_emitter(kData / "v4/fountain.emitter.bin");
    ASSERT_TRUE(json.ok() && binary.ok()) << json.report() << binary.report();
    EXPECT_EQ(*json.value, *binary.value);
    EXPECT_EQ(*json.value, testing::sample_fountain());
    EXPECT_EQ(json.value->physics.collider.collision_group, 3u);
    EXPECT_TRUE(json.value->events.contacts);
    ResourceCache cache;
    const Loaded<SceneDesc> scene = load_scene(kData / "v4/showcase.scene.json", cache);
    const Loaded<SceneDesc> scene_binary = load_scene(kData / "v4/showcase.scene.bin", cache);
    ASSERT_TRUE(scene.ok() && scene_binary.ok()) << scene.report() << scene_binary.report();
    EXPECT_EQ(*scene.value, *scene_binary.value);
    const Loaded<Snapshot> snapshot = load_snapshot(kData / "v4/showcase.snapshot.bin");
    ASSERT_TRUE(snapshot.ok()) << snapshot.report();
    EXPECT_EQ(snapshot.value->scene, *scene.value);
}

// Version 4 files, written before the generator, have none; version 5 files
// name the Mote that wrote them, in JSON and in the binary header alike.
TEST(Samples, Version5FilesSayWhatWroteThem) {
    EXPECT_TRUE(load_emitter(kData / "v4/fountain.emitter.bin").generator.empty());
    EXPECT_TRUE(load_snapshot(kData / "v4/showcase.snapshot.bin").generator.empty());
    // "mote X.Y.Z" (no std::regex: GCC 12 warns inside it under the sanitizers).
    auto mote = [](std::string_view g) {
        if (!g.starts_with("mote ") || g.size() < 10) return false;
        int dots = 0;
        for (const char c : g.substr(5)) {
            if (c == '.') {
                ++dots;
            } else if (c < '0' || c > '9') {
                return false;
            }
        }
        return dots == 2 && !g.ends_with('.');
    };
    ResourceCache cache;
    for (const char* name : {"v5/fountain.emitter.json", "v5/fountain.emitter.bin"}) {
        const Loaded<EmitterFile> file = load_emitter_file(kData / name);
        ASSERT_TRUE(file.ok()) << file.report();
        EXPECT_TRUE(mote(file.generator)) << name << ": " << file.generator;
    }
    for (const char* name : {"v5/showcase.scene.json", "v5/showcase.scene.bin"}) {
        const Loaded<SceneFile> file = load_scene_file(kData / name, cache);
        ASSERT_TRUE(file.ok()) << file.report();
        EXPECT_TRUE(mote(file.generator)) << name << ": " << file.generator;
    }
    EXPECT_TRUE(mote(load_snapshot(kData / "v5/showcase.snapshot.bin").generator));
}

// Version 7 added only fields whose defaults move and draw as version 6 did:
// the same samples read the same in either version.
TEST(Samples, Version6FilesReadAsVersion7WithItsDefaults) {
    ResourceCache cache;
    for (const char* name : {"fountain.emitter.json", "fountain.emitter.bin", "sparks.emitter.json"}) {
        const Loaded<EmitterDesc> v6 = load_emitter(kData / "v6" / name);
        ASSERT_TRUE(v6.ok()) << name << ": " << v6.report();
        EXPECT_EQ(*v6.value, *load_emitter(kData / "v7" / name).value) << name;
    }
    for (const char* name : {"showcase.scene.json", "showcase.scene.bin"}) {
        const Loaded<SceneDesc> v6 = load_scene(kData / "v6" / name, cache);
        ASSERT_TRUE(v6.ok()) << name << ": " << v6.report();
        EXPECT_EQ(*v6.value, *load_scene(kData / "v7" / name, cache).value) << name;
    }
    const Loaded<Snapshot> v6 = load_snapshot(kData / "v6/showcase.snapshot.bin");
    ASSERT_TRUE(v6.ok()) << v6.report();
    const Loaded<Snapshot> v7 = load_snapshot(kData / "v7/showcase.snapshot.bin");
    ASSERT_TRUE(v7.ok()) << v7.report();
    EXPECT_EQ(v6.value->scene, v7.value->scene);
    EXPECT_EQ(v6.value->state.emitters.size(), v7.value->state.emitters.size());
}

// The sample as this build would write it: its generator replaced by this
// build's (the JSON string, or the binary header's last word, outside the
// checksum), so that the test still holds after Mote's version moves.
std::string as_if_written_now(std::string bytes) {
    const std::string written = write_emitter_json(EmitterDesc{});
    const std::string key = "\"generator\": \"";
    const std::size_t now = written.find(key);
    const std::size_t at = bytes.find(key);
    if (bytes.starts_with("MOTE")) {
        bytes.replace(28, 4, encode_emitter(EmitterDesc{}).substr(28, 4));
    } else if (at != std::string::npos && now != std::string::npos) {
        const std::size_t end = bytes.find('"', at + key.size());
        bytes.replace(at, end - at, written.substr(now, written.find('"', now + key.size()) - now));
    }
    return bytes;
}

TEST(Samples, Version6LookFilesHoldTheirLookAndEmittersNameThem) {
    for (const char* name : {"v6/showcase.look.json", "v6/showcase.look.bin"}) {
        const Loaded<render::RenderDesc> look = load_look(kData / name);
        ASSERT_TRUE(look.ok()) << name << ": " << look.report();
        EXPECT_EQ(*look.value, testing::sample_look()) << name;
    }
    ResourceCache cache;
    for (const char* name : {"v6/look_sparks.emitter.json", "v6/look_sparks.emitter.bin"}) {
        const ResolvedEmitter e = cache.emitter(kData / name);
        ASSERT_NE(e.desc, nullptr) << name;
        EXPECT_EQ(*e.desc, testing::sample_sparks()) << name;
        ASSERT_NE(e.render, nullptr) << name;
        EXPECT_EQ(*e.render, testing::sample_look()) << name;
        EXPECT_EQ(e.look_path, testing::kSampleLookPath) << name;
    }
    // The JSON one shares the look file through the cache; the binary one holds its own copy.
    EXPECT_EQ(cache.emitter(kData / "v6/look_sparks.emitter.json").render,
              cache.look(kData / "v6/showcase.look.json").look);
}

// Writing the current version's samples again gives the same bytes: the
// writers are stable. (Older versions migrate instead.)
TEST(Samples, TheCurrentVersionIsWrittenAgainByteForByte) {
    ASSERT_EQ(kEmitterVersion, 7u);
    const std::filesystem::path current = kData / "v7";
    auto sample = [&](const char* name) { return as_if_written_now(testing::read_text(current / name)); };
    ResourceCache cache;
    for (const char* name : {"fountain.emitter.json", "sparks.emitter.json"}) {
        EXPECT_EQ(write_emitter_json(*load_emitter(current / name).value), sample(name)) << name;
    }
    EXPECT_EQ(encode_emitter(*load_emitter(current / "fountain.emitter.bin").value), sample("fountain.emitter.bin"));
    EXPECT_EQ(write_look_json(*load_look(current / "showcase.look.json").value), sample("showcase.look.json"));
    EXPECT_EQ(encode_look(*load_look(current / "showcase.look.bin").value), sample("showcase.look.bin"));
    EXPECT_EQ(write_emitter_json(*load_emitter_file(current / "look_sparks.emitter.json").value),
              sample("look_sparks.emitter.json"));
    EXPECT_EQ(encode_emitter(*load_emitter_file(current / "look_sparks.emitter.bin").value),
              sample("look_sparks.emitter.bin"));
    EXPECT_EQ(write_scene_json(*load_scene(current / "showcase.scene.json", cache).value),
              sample("showcase.scene.json"));
    EXPECT_EQ(encode_scene(*load_scene(current / "showcase.scene.bin", cache).value), sample("showcase.scene.bin"));
    const std::string snapshot = testing::read_text(current / "showcase.snapshot.bin");
    const Loaded<Snapshot> loaded = decode_snapshot(snapshot, "showcase.snapshot.bin");
    ASSERT_TRUE(loaded.ok());
    EXPECT_EQ(encode_snapshot(*loaded.value), sample("showcase.snapshot.bin"));
}

}  // namespace
}  // namespace mote::io
