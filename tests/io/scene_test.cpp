// Scene files: JSON and binary round trips, emitter files shared by path.

#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "mote/io/emitter_file.hpp"
#include "mote/io/resource_cache.hpp"
#include "mote/io/scene_file.hpp"

#include "random_desc.hpp"
#include "temp_folder.hpp"

namespace mote::io {
namespace {

ReadOptions unchecked() {
    ReadOptions o;
    o.validate = false;
    return o;
}

// Resolves the paths of `scene` to its own descs, as if read from files.
EmitterResolver resolver_for(const SceneDesc& scene) {
    std::map<std::string, std::shared_ptr<EmitterDesc>> files;
    for (const SceneEmitter& e : scene.emitters) {
        if (!e.emitter_path.empty()) files[e.emitter_path] = e.emitter;
    }
    return [files](const std::string& path) {
        const auto found = files.find(path);
        if (found == files.end()) return ResolvedEmitter{nullptr, {}, "No such file or directory"};
        return ResolvedEmitter{std::make_shared<EmitterDesc>(*found->second), {}, {}};
    };
}

TEST(SceneJson, AnySceneSurvivesJsonThenBinaryThenJson) {
    testing::Random r(21);
    for (int k = 0; k < 60; ++k) {
        const SceneDesc scene = testing::any_scene(r, false, 1 + static_cast<int>(r.below(6)), 3, true);
        const std::string text = write_scene_json(scene);
        const Loaded<SceneDesc> read = read_scene_json(text, "s.json", resolver_for(scene), unchecked());
        ASSERT_TRUE(read.ok()) << read.report();
        ASSERT_EQ(*read.value, scene) << text;

        const Loaded<SceneDesc> decoded = decode_scene(encode_scene(*read.value), "s.bin", unchecked());
        ASSERT_TRUE(decoded.ok()) << decoded.report();
        ASSERT_EQ(*decoded.value, *read.value);
        ASSERT_EQ(write_scene_json(*decoded.value), text);
    }
}

TEST(SceneJson, ValidScenesLoadWithValidationOn) {
    testing::Random r(22);
    for (int k = 0; k < 40; ++k) {
        const SceneDesc scene = testing::any_scene(r, true, 4, 2, false);
        ASSERT_TRUE(validate(scene).empty()) << validate(scene)[0].message();
        const Loaded<SceneDesc> read = read_scene_json(write_scene_json(scene), "s.json", nullptr);
        ASSERT_TRUE(read.ok()) << read.report();
        ASSERT_EQ(*read.value, scene);
    }
}

TEST(SceneBinary, SharedEmittersStaySharedAndPathsAreKept) {
    auto smoke = std::make_shared<EmitterDesc>();
    auto sparks = std::make_shared<EmitterDesc>();
    sparks->spawning.rate = 500.0f;
    SceneDesc scene;
    scene.emitters = {{"a", {}, {}, {}, smoke, "fx/smoke.emitter.json"},
                      {"b", {}, {}, {}, sparks, ""},
                      {"c", {}, {}, {}, smoke, "fx/smoke.emitter.json"}};
    const Loaded<SceneDesc> back = decode_scene(encode_scene(scene), "s.bin");
    ASSERT_TRUE(back.ok()) << back.report();
    EXPECT_EQ(*back.value, scene);
    EXPECT_EQ(back.value->emitters[0].emitter, back.value->emitters[2].emitter);
    EXPECT_NE(back.value->emitters[0].emitter, back.value->emitters[1].emitter);
    EXPECT_EQ(back.value->emitters[2].emitter_path, "fx/smoke.emitter.json");
}

TEST(SceneFiles, InstancesNamingTheSameFileShareOneDesc) {
    const testing::TempFolder folder;
    std::filesystem::create_directories(folder.path() / "fx");
    EmitterDesc smoke;
    smoke.spawning.rate = 42.0f;
    ASSERT_TRUE(save_emitter(folder.path() / "fx/smoke.emitter.json", smoke).ok());
    testing::write_text(folder.path() / "a.scene.json", R"({
  "format": "mote.scene", "version": 3,
  "emitters": [
    {"name": "left", "emitter": "fx/smoke.emitter.json"},
    {"name": "right", "emitter": "fx/../fx/smoke.emitter.json"},
    {"name": "inline", "emitter": {"spawning": {"rate": 42}}}
  ]
})");
    ResourceCache cache;
    const Loaded<SceneDesc> scene = load_scene(folder.path() / "a.scene.json", cache);
    ASSERT_TRUE(scene.ok()) << scene.report();
    const auto& e = scene.value->emitters;
    ASSERT_EQ(e.size(), 3u);
    EXPECT_EQ(e[0].emitter, e[1].emitter);  // one file, however it is spelled
    EXPECT_EQ(*e[0].emitter, smoke);
    EXPECT_NE(e[2].emitter, e[0].emitter);                         // inline: its own desc...
    EXPECT_EQ(cache.find_identical(*e[2].emitter), e[0].emitter);  // ...recognised as identical by content
    EXPECT_EQ(cache.size(), 1u);

    // A second scene naming the file gets the very same resource.
    testing::write_text(folder.path() / "fx/b.scene.json",
                        R"({"format": "mote.scene", "version": 1, "emitters": [{"emitter": "smoke.emitter.json"}]})");
    const Loaded<SceneDesc> other = load_scene(folder.path() / "fx/b.scene.json", cache);
    ASSERT_TRUE(other.ok()) << other.report();
    EXPECT_EQ(other.value->emitters[0].emitter, e[0].emitter);
    EXPECT_EQ(e[0].emitter.use_count(), 4);  // the cache, two instances, the other scene
}

TEST(SceneFiles, ProblemsInReferencedFilesAreReportedInThoseFiles) {
    const testing::TempFolder folder;
    testing::write_text(folder.path() / "bad.emitter.json",
                        "{\"format\": \"mote.emitter\", \"version\": 1,\n \"playback\": {\"duration\": 0}}");
    testing::write_text(folder.path() / "s.scene.json",
                        "{\"format\": \"mote.scene\", \"version\": 1, \"emitters\": [\n"
                        "  {\"emitter\": \"bad.emitter.json\"},\n"
                        "  {\"emitter\": \"missing.emitter.json\"},\n"
                        "  {\"emitter\": 5},\n"
                        "  {\"name\": \"no emitter\"}]}");
    ResourceCache cache;
    const Loaded<SceneDesc> scene = load_scene(folder.path() / "s.scene.json", cache);
    EXPECT_FALSE(scene.ok());
    const std::string s = (folder.path() / "s.scene.json").string();
    const std::string bad = (folder.path() / "bad.emitter.json").string();
    std::vector<std::string> found;
    for (const Diagnostic& d : scene.diagnostics) found.push_back(d.message());
    EXPECT_EQ(found,
              (std::vector<std::string>{
                  s + ":3:15: emitters[1].emitter: cannot read \"missing.emitter.json\": No such file or directory",
                  s + ":4:15: emitters[2].emitter: must be a path to an emitter file (a string) or an emitter "
                      "object, got 5",
                  s + ":5:3: emitters[3].emitter: is missing; it must be a path to an emitter file or an emitter "
                      "object",
                  bad + ":2:27: playback.duration: must be > 0, got 0"}));
}

TEST(SceneJson, WorldProblemsAndPlacementProblems) {
    const std::string text =
        "{\"format\": \"mote.scene\", \"version\": 1,\n"
        " \"world\": {\"fixed_dt\": 0, \"solver\": \"fast\", \"threads\": 300},\n"
        " \"emitters\": [{\"motion\": {\"type\": \"circle\", \"radius\": -1}, \"emitter\": {}}]}";
    const Loaded<SceneDesc> scene = read_scene_json(text, "s.json", nullptr);
    std::vector<std::string> found;
    for (const Diagnostic& d : scene.diagnostics) found.push_back(d.message());
    EXPECT_EQ(found, (std::vector<std::string>{
                         "s.json:2:24: world.fixed_dt: must be > 0, got 0",
                         "s.json:2:37: world.solver: must be one of \"reference\", \"grid\", got \"fast\"",
                         "s.json:2:56: world.threads: must be in [0, 256], got 300",
                         "s.json:3:55: emitters[0].motion.radius: must be > 0, got -1"}));
}

TEST(SceneJson, ColliderProblemsPointAtTheirValues) {
    const std::string text =
        "{\"format\": \"mote.scene\", \"version\": 2, \"emitters\": [],\n"
        " \"colliders\": [{\"shape\": \"sphere\", \"radius\": -1, \"layer\": 32},\n"
        "               {\"shape\": \"wedge\"}, {\"bounce\": 1}]}";
    const Loaded<SceneDesc> scene = read_scene_json(text, "s.json", nullptr);
    std::vector<std::string> found;
    for (const Diagnostic& d : scene.diagnostics) found.push_back(d.message());
    EXPECT_EQ(found, (std::vector<std::string>{
                         "s.json:2:46: colliders[0].radius: must be > 0, got -1",
                         "s.json:2:59: colliders[0].layer: must be in [0, 31], got 32",
                         "s.json:3:26: colliders[1].shape: must be one of \"plane\", \"sphere\", \"box\", "
                         "\"capsule\", \"heightfield\", \"mesh\", got \"wedge\"",
                         "s.json:3:37: warning: colliders[2].bounce: unknown field, ignored, got 1"}));
}

TEST(SceneJson, OnlyKinematicCollidersMayMove) {
    const std::string text =
        "{\"format\": \"mote.scene\", \"version\": 3, \"emitters\": [],\n"
        " \"colliders\": [{\"motion\": {\"type\": \"line\", \"period\": 0}},\n"
        "               {\"kinematic\": true, \"motion\": {\"type\": \"circle\", \"radius\": -2}},\n"
        "               {\"kinematic\": true, \"motion\": {\"type\": \"line\"}}]}";
    const Loaded<SceneDesc> scene = read_scene_json(text, "s.json", nullptr);
    std::vector<std::string> found;
    for (const Diagnostic& d : scene.diagnostics) found.push_back(d.message());
    EXPECT_EQ(found, (std::vector<std::string>{
                         "s.json:2:36: colliders[0].motion.type: needs kinematic: true (a static collider would "
                         "jump, not push or carry particles), got line",
                         "s.json:2:54: colliders[0].motion.period: must be > 0, got 0",
                         "s.json:3:75: colliders[1].motion.radius: must be > 0, got -2"}));
}

TEST(SceneJson, AColliderMotionRoundTripsThroughBothEncodings) {
    SceneDesc scene;
    SceneCollider c;
    c.collider.shape = ColliderShape::capsule;
    c.collider.kinematic = true;
    c.motion.type = ParentMotion::Type::circle;
    c.motion.center = {1.0f, 2.0f, 3.0f};
    c.motion.radius = 0.75f;
    c.motion.angular_speed = -1.25f;
    c.motion.axis = {0.0f, 0.0f, 1.0f};
    c.motion.phase = 0.5f;
    c.motion.period = 3.0f;  // unused by a circle, kept all the same
    c.motion.ping_pong = false;
    scene.colliders.push_back(c);
    const std::string json = write_scene_json(scene);
    EXPECT_NE(json.find("\"motion\""), std::string::npos);
    const Loaded<SceneDesc> from_json = read_scene_json(json, "s.json", nullptr);
    ASSERT_TRUE(from_json.ok()) << from_json.report();
    EXPECT_EQ(from_json.value->colliders.at(0).motion.type, ParentMotion::Type::circle);
    EXPECT_NEAR(from_json.value->colliders.at(0).motion.angular_speed, -1.25f, 1e-6f);  // via degrees
    const Loaded<SceneDesc> binary = decode_scene(encode_scene(scene), "s.bin");
    ASSERT_TRUE(binary.ok()) << binary.report();
    EXPECT_EQ(*binary.value, scene);  // binary keeps the radians exactly
}

// A version 1 scene has no colliders; the list reads from version 2 on.
TEST(SceneJson, CollidersRoundTripThroughBothEncodings) {
    testing::Random r(23);
    SceneDesc scene;
    for (int k = 0; k < 5; ++k) scene.colliders.push_back(testing::any_collider(r, true));
    ASSERT_TRUE(validate(scene).empty()) << validate(scene)[0].message();
    const Loaded<SceneDesc> json = read_scene_json(write_scene_json(scene), "s.json", nullptr);
    ASSERT_TRUE(json.ok()) << json.report();
    EXPECT_EQ(*json.value, scene);
    const Loaded<SceneDesc> binary = decode_scene(encode_scene(scene), "s.bin");
    ASSERT_TRUE(binary.ok()) << binary.report();
    EXPECT_EQ(*binary.value, scene);
    const BuiltWorld built = build_world(scene);
    EXPECT_EQ(built.colliders.size(), 5u);
    EXPECT_EQ(built.world.colliders().size(), 5u);
}

TEST(SceneJson, ThreadsMayBeLeftToTheHost) {
    SceneDesc scene;
    EXPECT_NE(write_scene_json(scene).find("\"threads\": null"), std::string::npos);
    scene.world.threads = 4;
    const Loaded<SceneDesc> back = read_scene_json(write_scene_json(scene), "s.json", nullptr);
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back.value->world.threads, 4u);
    EXPECT_EQ(to_world_desc(back.value->world).threads, 4u);
}

}  // namespace
}  // namespace mote::io
