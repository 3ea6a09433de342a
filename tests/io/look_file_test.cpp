// Look files (mote.look, version 6): exact round trips, every error with its
// message, "render" naming a look file in emitter files and scenes, the
// sharing through the resource cache, the path kept by every writer, and
// binary scenes storing identical resources once.

#include "mote/io/look_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "mote/io/emitter_file.hpp"
#include "mote/io/hash.hpp"
#include "mote/io/resource_cache.hpp"
#include "mote/io/scene_file.hpp"
#include "mote/version.hpp"

#include "random_render.hpp"
#include "temp_folder.hpp"

namespace mote::io {
namespace {

using nlohmann::json;
using testing::read_text;
using testing::TempFolder;
using testing::write_text;
using Lines = std::vector<std::string>;

ReadOptions unchecked() {
    ReadOptions options;
    options.validate = false;
    return options;
}

template <typename T>
Lines messages(const Loaded<T>& loaded) {
    EXPECT_EQ(loaded.ok(), !loaded.has_errors());
    Lines out;
    for (const Diagnostic& d : loaded.diagnostics) out.push_back(d.message());
    return out;
}

Lines look_messages(const std::string& text) { return messages(read_look_json(text, "spark.look.json")); }

render::RenderDesc spark() {
    render::RenderDesc look;
    look.shape = render::ParticleShape::cube;
    look.size.scale = vec3(0.25f);
    look.color.base = vec3{1.0f, 0.5f, 0.25f};
    look.blending = render::Blending::alpha;
    return look;
}

TEST(LookFile, JsonRoundTripsExactly) {
    testing::Random r(15);
    for (int k = 0; k < 50; ++k) {
        const render::RenderDesc look = testing::any_look(r);
        const std::string text = write_look_json(look);
        const Loaded<render::RenderDesc> read = read_look_json(text, "a.look.json", unchecked());
        ASSERT_TRUE(read.ok()) << read.report();
        EXPECT_EQ(*read.value, look);
        EXPECT_EQ(write_look_json(*read.value), text);
    }
}

TEST(LookFile, JsonHasTheHeaderThenTheRenderFields) {
    const json written = json::parse(write_look_json(spark()));
    EXPECT_EQ(written["format"], "mote.look");
    EXPECT_EQ(written["version"], kLookVersion);
    EXPECT_EQ(written["generator"], "mote " + std::string(kVersion));
    EXPECT_EQ(written["shape"], "cube");
    EXPECT_EQ(written["blending"], "alpha");
    // The same fields as an emitter's "render", no more and no fewer.
    EmitterFile emitter{std::make_shared<EmitterDesc>(), std::make_shared<render::RenderDesc>(spark())};
    json fields = written;
    for (const char* key : {"format", "version", "generator"}) fields.erase(key);
    EXPECT_EQ(fields, json::parse(write_emitter_json(emitter))["render"]);
}

TEST(LookFile, BinaryRoundTripsBitForBit) {
    testing::Random r(16);
    for (int k = 0; k < 50; ++k) {
        const render::RenderDesc look = testing::any_look(r);
        const std::string bytes = encode_look(look);
        EXPECT_EQ(bytes.substr(0, 8), "MOTELOOK");
        const Loaded<render::RenderDesc> read = decode_look(bytes, "a.look.bin", unchecked());
        ASSERT_TRUE(read.ok()) << read.report();
        EXPECT_EQ(*read.value, look);
        EXPECT_EQ(encode_look(*read.value), bytes);
        EXPECT_EQ(read.generator, "mote " + std::string(kVersion));
    }
}

TEST(LookFile, HeaderErrors) {
    EXPECT_EQ(look_messages(R"({"format": "mote.emitter", "version": 6})"),
              Lines{"spark.look.json:1:12: format: must be \"mote.look\", got \"mote.emitter\""});
    EXPECT_EQ(look_messages(R"({"format": "mote.look", "version": 5})"),
              Lines{"spark.look.json:1:36: version: must be at least 6, the first version of look files, got 5"});
    EXPECT_EQ(look_messages(R"({"format": "mote.look", "version": 8})"),
              Lines{"spark.look.json:1:36: version: must be at most 7, the newest version this build of Mote reads, "
                    "got 8"});
    EXPECT_EQ(look_messages("[]"), Lines{"spark.look.json:1:1: the file must hold a JSON object, got []"});
}

TEST(LookFile, FieldErrorsNameTheFieldTheValueAndTheRule) {
    EXPECT_EQ(look_messages("{\"format\": \"mote.look\", \"version\": 6,\n\"size\": {\"scale\": [-1, 1, 1]}}"),
              Lines{"spark.look.json:2:19: size.scale: each must be > 0, got [-1, 1, 1]"});
    EXPECT_EQ(
        look_messages("{\"format\": \"mote.look\", \"version\": 6,\n\"shape\": \"blob\"}"),
        Lines{"spark.look.json:2:10: shape: must be one of \"quad\", \"cube\", \"sphere\", \"mesh\", got \"blob\""});
    // Unknown fields warn (the look still reads), or fail when strict.
    const std::string extra = "{\"format\": \"mote.look\", \"version\": 6,\n\"glow\": 1}";
    const Loaded<render::RenderDesc> warned = read_look_json(extra, "spark.look.json");
    EXPECT_TRUE(warned.ok());
    EXPECT_EQ(messages(warned), Lines{"spark.look.json:2:1: warning: glow: unknown field, ignored, got 1"});
    ReadOptions strict;
    strict.strict = true;
    EXPECT_FALSE(read_look_json(extra, "spark.look.json", strict).ok());
}

TEST(LookFile, BinaryErrors) {
    const std::string bytes = encode_look(spark());
    EXPECT_EQ(messages(decode_look(encode_emitter(EmitterDesc{}), "a.look.bin")),
              Lines{"a.look.bin: must be a mote.look file, got a mote.emitter file"});
    std::string old = bytes;
    old[8] = 5;  // the header's version
    EXPECT_EQ(messages(decode_look(old, "a.look.bin")),
              Lines{"a.look.bin: version: must be at least 6, the first version of look files, got 5"});
    std::string damaged = bytes;
    damaged.back() ^= 1;
    EXPECT_EQ(messages(decode_look(damaged, "a.look.bin")).size(), 1u);
    EXPECT_NE(messages(decode_look(damaged, "a.look.bin")).front().find("CRC-32"), std::string::npos);
    render::RenderDesc bad = spark();
    bad.size.scale = vec3(-1.0f, 1.0f, 1.0f);
    EXPECT_EQ(messages(decode_look(encode_look(bad), "a.look.bin")),
              Lines{"a.look.bin: size.scale: each must be > 0, got [-1, 1, 1]"});
}

TEST(LookFile, SavesAndLoadsBothEncodings) {
    TempFolder dir;
    for (const Format format : {Format::json, Format::binary}) {
        const std::filesystem::path path = dir.path() / (format == Format::json ? "a.look.json" : "a.look.bin");
        ASSERT_TRUE(save_look(path, spark(), format).ok());
        const Loaded<render::RenderDesc> loaded = load_look(path);
        ASSERT_TRUE(loaded.ok()) << loaded.report();
        EXPECT_EQ(*loaded.value, spark());
    }
    const std::string missing = (dir.path() / "none.look.json").string();
    EXPECT_EQ(messages(load_look(missing)), Lines{missing + ": cannot read the file: No such file or directory"});
}

TEST(LookFile, ContentHashFollowsEquality) {
    render::RenderDesc a = spark(), b = spark();
    EXPECT_EQ(content_hash(a), content_hash(b));
    b.size.scale = vec3(0.5f);
    EXPECT_NE(content_hash(a), content_hash(b));
    b = a;
    b.light.subsample = 9;
    EXPECT_NE(content_hash(a), content_hash(b));
    const std::shared_ptr<const TriangleMesh> one =
        make_triangle_mesh({vec3(0.0f), vec3(1.0f, 0.0f, 0.0f), vec3(0.0f, 0.0f, 1.0f)}, {0, 1, 2});
    const std::shared_ptr<const TriangleMesh> same =
        make_triangle_mesh({vec3(0.0f), vec3(1.0f, 0.0f, 0.0f), vec3(0.0f, 0.0f, 1.0f)}, {0, 1, 2});
    const std::shared_ptr<const TriangleMesh> other =
        make_triangle_mesh({vec3(0.0f), vec3(1.0f, 0.0f, 0.0f), vec3(0.0f, 0.0f, 2.0f)}, {0, 1, 2});
    ASSERT_TRUE(one && same && other);
    EXPECT_EQ(content_hash(*one), content_hash(*same));
    EXPECT_NE(content_hash(*one), content_hash(*other));
}

// An emitter file whose "render" is `render` (as JSON text), at line 2.
std::string emitter_naming(const std::string& render) {
    return "{\"format\": \"mote.emitter\", \"version\": 6,\n\"render\": " + render + "}";
}

TEST(LookFile, AnEmitterFileNamesALookRelativeToItsFolder) {
    TempFolder dir;
    std::filesystem::create_directories(dir.path() / "fx" / "looks");
    ASSERT_TRUE(save_look(dir.path() / "fx" / "looks" / "spark.look.json", spark()).ok());
    write_text(dir.path() / "fx" / "sparks.emitter.json", emitter_naming("\"looks/spark.look.json\""));
    const Loaded<EmitterFile> loaded = load_emitter_file(dir.path() / "fx" / "sparks.emitter.json");
    ASSERT_TRUE(loaded.ok()) << loaded.report();
    ASSERT_NE(loaded.value->render, nullptr);
    EXPECT_EQ(*loaded.value->render, spark());
    EXPECT_EQ(loaded.value->look_path, "looks/spark.look.json");
    // JSON writes the path back, not the look; binary holds the look and the path.
    EXPECT_EQ(json::parse(write_emitter_json(*loaded.value))["render"], "looks/spark.look.json");
    const Loaded<EmitterFile> binary = decode_emitter_file(encode_emitter(*loaded.value), "a.emitter.bin");
    ASSERT_TRUE(binary.ok()) << binary.report();
    EXPECT_EQ(*binary.value->render, spark());
    EXPECT_EQ(binary.value->look_path, "looks/spark.look.json");
    // Inline looks still read, and write inline.
    const Loaded<EmitterFile> inline_look =
        read_emitter_file_json(emitter_naming(R"({"shape": "cube"})"), "a.emitter.json");
    ASSERT_TRUE(inline_look.ok());
    EXPECT_EQ(inline_look.value->look_path, "");
    EXPECT_EQ(json::parse(write_emitter_json(*inline_look.value))["render"]["shape"], "cube");
}

TEST(LookFile, AMissingOrBrokenLookFileNamesTheReferenceAndItsOwnProblem) {
    TempFolder dir;
    const std::string emitter = (dir.path() / "a.emitter.json").string();
    write_text(emitter, emitter_naming("\"none.look.json\""));
    EXPECT_EQ(messages(load_emitter_file(emitter)),
              Lines{emitter + ":2:11: render: cannot read \"none.look.json\": No such file or directory"});
    const std::string look = (dir.path() / "bad.look.json").string();
    write_text(look, "{\"format\": \"mote.look\", \"version\": 6,\n\"size\": {\"scale\": [-1, 1, 1]}}");
    write_text(emitter, emitter_naming("\"bad.look.json\""));
    EXPECT_EQ(messages(load_emitter_file(emitter)),
              (Lines{emitter + ":2:11: render: cannot use \"bad.look.json\": the look file has errors",
                     look + ":2:19: size.scale: each must be > 0, got [-1, 1, 1]"}));
    EXPECT_EQ(messages(read_emitter_file_json(emitter_naming("5"), "a.emitter.json")),
              Lines{"a.emitter.json:2:11: render: must be a look object or a path to a look file (a string), got 5"});
    EXPECT_EQ(messages(read_emitter_file_json(emitter_naming("\"\""), "a.emitter.json")),
              Lines{"a.emitter.json:2:11: render: must not be an empty path, got \"\""});
    EXPECT_EQ(messages(read_emitter_file_json(emitter_naming("\"x.look.json\""), "a.emitter.json")),
              Lines{"a.emitter.json:2:11: render: cannot read \"x.look.json\": this reader was given no way to open "
                    "look files"});
}

// A scene of two inline emitters naming spark.look.json and one inline look.
std::string scene_text() {
    return R"({"format": "mote.scene", "version": 6, "emitters": [
{"name": "a", "emitter": {"render": "spark.look.json"}},
{"name": "b", "emitter": {"seed": 2, "render": "spark.look.json"}},
{"name": "c", "emitter": {"render": {"shape": "sphere"}}}]})";
}

TEST(LookFile, ScenesShareALookFileThroughTheCache) {
    TempFolder dir;
    ASSERT_TRUE(save_look(dir.path() / "spark.look.json", spark()).ok());
    write_text(dir.path() / "one.scene.json", scene_text());
    write_text(dir.path() / "two.scene.json", scene_text());
    ResourceCache cache;
    const Loaded<SceneFile> one = load_scene_file(dir.path() / "one.scene.json", cache);
    const Loaded<SceneFile> two = load_scene_file(dir.path() / "two.scene.json", cache);
    ASSERT_TRUE(one.ok()) << one.report();
    ASSERT_TRUE(two.ok()) << two.report();
    EXPECT_EQ(cache.look_count(), 1u);
    ASSERT_NE(one.value->looks[0], nullptr);
    EXPECT_EQ(*one.value->looks[0], spark());
    EXPECT_EQ(one.value->looks[0], one.value->looks[1]);  // one file, one look
    EXPECT_EQ(one.value->looks[0], two.value->looks[0]);  // across scenes too
    EXPECT_EQ(one.value->looks[0], cache.look(dir.path() / "." / "spark.look.json").look);
    EXPECT_EQ(one.value->look_paths, (std::vector<std::string>{"spark.look.json", "spark.look.json", ""}));
    EXPECT_EQ(one.value->looks[2]->shape, render::ParticleShape::sphere);
    // An emitter file naming the same look file shares it too.
    write_text(dir.path() / "e.emitter.json", emitter_naming("\"spark.look.json\""));
    EXPECT_EQ(cache.emitter(dir.path() / "e.emitter.json").render, one.value->looks[0]);
    EXPECT_EQ(cache.emitter(dir.path() / "e.emitter.json").look_path, "spark.look.json");
}

TEST(LookFile, ACachedLookThatFailedIsReadAgain) {
    TempFolder dir;
    ResourceCache cache;
    const std::filesystem::path path = dir.path() / "late.look.json";
    EXPECT_EQ(cache.look(path).error, "No such file or directory");
    write_text(path, "{\"format\": \"mote.look\", \"version\": 6, \"size\": {\"scale\": [-1, 1, 1]}}");
    EXPECT_EQ(cache.look(path).look, nullptr);
    EXPECT_EQ(cache.look_count(), 0u);
    ASSERT_TRUE(save_look(path, spark()).ok());
    const ResolvedLook found = cache.look(path);
    ASSERT_NE(found.look, nullptr);
    EXPECT_EQ(cache.look(path).look, found.look);
}

TEST(LookFile, SceneWritersKeepTheLookPath) {
    TempFolder dir;
    ASSERT_TRUE(save_look(dir.path() / "spark.look.json", spark()).ok());
    write_text(dir.path() / "s.scene.json", scene_text());
    ResourceCache cache;
    const Loaded<SceneFile> loaded = load_scene_file(dir.path() / "s.scene.json", cache);
    ASSERT_TRUE(loaded.ok()) << loaded.report();
    const json written = json::parse(write_scene_json(*loaded.value));
    EXPECT_EQ(written["emitters"][0]["emitter"]["render"], "spark.look.json");
    EXPECT_EQ(written["emitters"][1]["emitter"]["render"], "spark.look.json");
    EXPECT_EQ(written["emitters"][2]["emitter"]["render"]["shape"], "sphere");
    // Binary scenes are self-contained: the look itself, its path beside it.
    const Loaded<SceneFile> binary = decode_scene_file(encode_scene(*loaded.value), "s.scene.bin");
    ASSERT_TRUE(binary.ok()) << binary.report();
    EXPECT_EQ(binary.value->look_paths, loaded.value->look_paths);
    ASSERT_NE(binary.value->looks[0], nullptr);
    EXPECT_EQ(*binary.value->looks[0], spark());
    EXPECT_EQ(binary.value->looks[0], binary.value->looks[1]);
    EXPECT_EQ(write_scene_json(*binary.value), write_scene_json(*loaded.value));
    // Host code that builds a SceneFile without paths still compiles and writes looks inline.
    const SceneFile plain{loaded.value->scene, {}, false, loaded.value->looks};
    EXPECT_EQ(json::parse(write_scene_json(plain))["emitters"][0]["emitter"]["render"]["shape"], "cube");
}

TEST(LookFile, AMissingLookInASceneNamesTheInstancesField) {
    TempFolder dir;
    write_text(dir.path() / "s.scene.json", scene_text());
    ResourceCache cache;
    const std::string scene = (dir.path() / "s.scene.json").string();
    EXPECT_EQ(messages(load_scene_file(scene, cache)),
              (Lines{scene + ":2:37: emitters[0].emitter.render: cannot read \"spark.look.json\": No such file or "
                             "directory"}));
}

// `count` instances, each with its own desc and look (distinct pointers):
// equal ones when `equal`, each different otherwise.
SceneFile copies(int count, bool equal) {
    SceneFile file;
    for (int k = 0; k < count; ++k) {
        SceneEmitter e;
        e.name = "copy" + std::to_string(k);
        e.emitter = std::make_shared<EmitterDesc>();
        auto look = std::make_shared<render::RenderDesc>(spark());
        if (!equal) {
            e.emitter->seed = static_cast<std::uint64_t>(k + 1);
            look->size.scale = vec3(0.1f * static_cast<float>(k + 1));
        }
        file.scene.emitters.push_back(std::move(e));
        file.looks.push_back(std::move(look));
    }
    return file;
}

TEST(LookFile, BinaryScenesStoreIdenticalResourcesOnce) {
    const int n = 8;
    const std::string same = encode_scene(copies(n, true));
    const std::string different = encode_scene(copies(n, false));
    // Seven emitter descs and seven looks fewer.
    const std::size_t one_desc = encode_emitter(EmitterDesc{}).size() - 32;
    // A look file's look, less its header and its (empty) table of user meshes.
    const std::size_t one_look = encode_look(spark()).size() - 32 - 4;
    EXPECT_EQ(different.size() - same.size(), (n - 1) * (one_desc + one_look));
    const Loaded<SceneFile> decoded = decode_scene_file(same, "same.scene.bin");
    ASSERT_TRUE(decoded.ok()) << decoded.report();
    for (int k = 1; k < n; ++k) {
        EXPECT_EQ(decoded.value->scene.emitters[k].emitter, decoded.value->scene.emitters[0].emitter);
        EXPECT_EQ(decoded.value->looks[k], decoded.value->looks[0]);
    }
    const Loaded<SceneFile> apart = decode_scene_file(different, "different.scene.bin");
    ASSERT_TRUE(apart.ok()) << apart.report();
    EXPECT_NE(apart.value->scene.emitters[1].emitter, apart.value->scene.emitters[0].emitter);
    EXPECT_EQ(apart.value->scene.emitters[3].emitter->seed, 4u);
    EXPECT_EQ(apart.value->looks[3]->size.scale, vec3(0.1f * 4.0f));
}

TEST(LookFile, EqualResourcesNamedByDifferentFilesStayApart) {
    // Two files with the same contents are two resources: an edit of one
    // must not reach the other's instances.
    SceneFile file = copies(2, true);
    file.scene.emitters[0].emitter_path = "a.emitter.json";
    file.scene.emitters[1].emitter_path = "b.emitter.json";
    file.look_paths = {"a.look.json", "b.look.json"};
    const Loaded<SceneFile> decoded = decode_scene_file(encode_scene(file), "s.scene.bin");
    ASSERT_TRUE(decoded.ok()) << decoded.report();
    EXPECT_NE(decoded.value->scene.emitters[0].emitter, decoded.value->scene.emitters[1].emitter);
    EXPECT_NE(decoded.value->looks[0], decoded.value->looks[1]);
    EXPECT_EQ(decoded.value->scene.emitters[1].emitter_path, "b.emitter.json");
    EXPECT_EQ(decoded.value->look_paths[1], "b.look.json");
}

}  // namespace
}  // namespace mote::io
