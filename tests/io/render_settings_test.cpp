// Render settings in files: an emitter file's "render" (RenderDesc), a
// scene's "view" (ViewDesc) and its inline emitters' "render", in JSON and
// binary; their validation messages; files without them as before.

#include <gtest/gtest.h>

#include "mote/io/angles.hpp"
#include "mote/io/emitter_file.hpp"
#include "mote/io/resource_cache.hpp"
#include "mote/io/scene_file.hpp"

#include "binary_header.hpp"
#include "random_render.hpp"
#include "temp_folder.hpp"

namespace mote::io {
namespace {

ReadOptions unchecked() {
    ReadOptions o;
    o.validate = false;
    return o;
}

std::string messages(const std::vector<Diagnostic>& diagnostics) {
    std::string text;
    for (const Diagnostic& d : diagnostics) text += d.message() + "\n";
    return text;
}

EmitterFile with_look(const EmitterDesc& desc, const render::RenderDesc& look) {
    return {std::make_shared<EmitterDesc>(desc), std::make_shared<render::RenderDesc>(look)};
}

TEST(RenderSettings, AnyLookSurvivesJsonThenBinaryThenJson) {
    testing::Random r(61);
    for (int k = 0; k < 300; ++k) {
        const EmitterFile file = with_look(testing::any_emitter(r), testing::any_look(r));
        const std::string text = write_emitter_json(file);
        const Loaded<EmitterFile> read = read_emitter_file_json(text, "e.json", unchecked());
        ASSERT_TRUE(read.ok()) << read.report();
        ASSERT_NE(read.value->render, nullptr);
        ASSERT_EQ(*read.value->render, *file.render) << text;
        ASSERT_EQ(*read.value->emitter, *file.emitter);

        const Loaded<EmitterFile> decoded = decode_emitter_file(encode_emitter(*read.value), "e.bin", unchecked());
        ASSERT_TRUE(decoded.ok()) << decoded.report();
        ASSERT_NE(decoded.value->render, nullptr);
        ASSERT_EQ(*decoded.value->render, *file.render);
        ASSERT_EQ(write_emitter_json(*decoded.value), text);
    }
}

TEST(RenderSettings, EveryModeOfEveryRenderEnumSurvives) {
    for (std::uint8_t k = 0; k < 4; ++k) {
        render::RenderDesc look;
        look.shape = static_cast<render::ParticleShape>(std::min<std::uint8_t>(k, 2));
        look.orientation.mode = static_cast<render::Orientation>(k);
        look.color.driver = static_cast<render::Driver>(k);
        look.color.source = static_cast<render::ColorSource>(k % 2);
        look.opacity.driver = static_cast<render::Driver>(3 - k);
        look.texture.kind = static_cast<render::TextureDesc::Kind>(k % 2);
        look.blending = static_cast<render::Blending>(k % 2);
        look.light.mode = static_cast<render::LightMode>(std::min<std::uint8_t>(k, 2));
        look.trail.mode = static_cast<render::TrailMode>(std::min<std::uint8_t>(k, 2));
        const EmitterFile file = with_look(EmitterDesc{}, look);
        const Loaded<EmitterFile> json = read_emitter_file_json(write_emitter_json(file), "e.json", unchecked());
        ASSERT_TRUE(json.ok()) << json.report();
        EXPECT_EQ(*json.value->render, look);
        const Loaded<EmitterFile> binary = decode_emitter_file(encode_emitter(file), "e.bin", unchecked());
        ASSERT_TRUE(binary.ok()) << binary.report();
        EXPECT_EQ(*binary.value->render, look);
    }
}

TEST(RenderSettings, WritesNamesAndCameraAnglesInDegrees) {
    SceneFile file;
    file.has_view = true;
    file.view.camera.yaw = radians_from_degrees(30.0f);
    const std::string text = write_scene_json(file);
    EXPECT_NE(text.find("\"yaw\": 30"), std::string::npos) << text;
    EXPECT_NE(text.find("\"fov_y\": 44.999992"), std::string::npos) << text;  // 0.785398 rad, the default

    render::RenderDesc look;
    look.shape = render::ParticleShape::sphere;
    look.opacity.curve.keys = {{0.0f, 1.0f}, {1.0f, 0.0f}};
    const std::string emitter = write_emitter_json(with_look(EmitterDesc{}, look));
    EXPECT_NE(emitter.find("\"shape\": \"sphere\""), std::string::npos) << emitter;
    EXPECT_NE(emitter.find("\"t\": 1"), std::string::npos) << emitter;
}

TEST(RenderSettings, MissingRenderAndViewTakeTheDefaults) {
    const Loaded<EmitterFile> none = read_emitter_file_json(R"({"format": "mote.emitter", "version": 1})", "e.json");
    ASSERT_TRUE(none.ok());
    EXPECT_EQ(none.value->render, nullptr);
    const Loaded<EmitterFile> empty =
        read_emitter_file_json(R"({"format": "mote.emitter", "version": 1, "render": {"size": {}}})", "e.json");
    ASSERT_TRUE(empty.ok()) << empty.report();
    ASSERT_NE(empty.value->render, nullptr);
    EXPECT_EQ(*empty.value->render, render::RenderDesc{});

    const Loaded<SceneFile> scene = read_scene_file_json(
        R"({"format": "mote.scene", "version": 1, "view": {"camera": {"distance": 4}}})", "s.json", nullptr);
    ASSERT_TRUE(scene.ok()) << scene.report();
    EXPECT_TRUE(scene.value->has_view);
    // Before version 6 the output was linear, with the colours of then.
    render::ViewDesc expected = render::version5_view();
    expected.camera.distance = 4.0f;
    EXPECT_EQ(scene.value->view, expected);

    const Loaded<SceneFile> now = read_scene_file_json(
        R"({"format": "mote.scene", "version": 6, "view": {"camera": {"distance": 4}}})", "s.json", nullptr);
    ASSERT_TRUE(now.ok()) << now.report();
    expected = render::ViewDesc{};
    expected.camera.distance = 4.0f;
    EXPECT_EQ(now.value->view, expected);
    const Loaded<SceneFile> no_view =
        read_scene_file_json(R"({"format": "mote.scene", "version": 6})", "s.json", nullptr);
    ASSERT_TRUE(no_view.ok()) << no_view.report();
    EXPECT_FALSE(no_view.value->has_view);
}

// A version 5 scene keeps the colours it was drawn with: the linear output,
// and the defaults of then where it gave none; what it gave stays.
TEST(RenderSettings, Version5ScenesKeepTheirLinearOutput) {
    const Loaded<SceneFile> given = read_scene_file_json(
        R"({"format": "mote.scene", "version": 5, "view": {"background": [0.5, 0.5, 0.5], "ground": {"ambient": 0.2}}})",
        "s.json", nullptr);
    ASSERT_TRUE(given.ok()) << given.report();
    render::ViewDesc expected = render::version5_view();
    expected.background = vec3{0.5f};
    expected.ground.ambient = 0.2f;
    EXPECT_EQ(given.value->view, expected);
    // The binary sample of version 5 reads the same way.
    ResourceCache cache;
    const std::filesystem::path v5 = std::filesystem::path(MOTE_SOURCE_DIR) / "tests/data/v5";
    const Loaded<SceneFile> json = load_scene_file(v5 / "showcase.scene.json", cache);
    const Loaded<SceneFile> binary = load_scene_file(v5 / "showcase.scene.bin", cache);
    ASSERT_TRUE(json.ok() && binary.ok()) << json.report() << binary.report();
    EXPECT_FALSE(json.value->view.output.srgb);
    EXPECT_EQ(json.value->view, binary.value->view);
    // Written again, it is a version 6 file that says so.
    const Loaded<SceneFile> again = decode_scene_file(encode_scene(*json.value), "s.bin");
    ASSERT_TRUE(again.ok()) << again.report();
    EXPECT_EQ(again.value->view, json.value->view);
}

TEST(RenderSettings, AnySceneWithViewAndLooksSurvivesJsonThenBinaryThenJson) {
    testing::Random r(62);
    for (int k = 0; k < 60; ++k) {
        SceneFile file;
        file.has_view = r.coin();
        if (file.has_view) file.view = testing::any_view(r);
        const auto shared = std::make_shared<render::RenderDesc>(testing::any_look(r));
        for (int i = 0; i < 4; ++i) {
            SceneEmitter e;
            e.name = "e" + std::to_string(i);
            e.emitter = std::make_shared<EmitterDesc>(testing::any_emitter(r));
            file.scene.emitters.push_back(e);
            file.looks.push_back(i == 3  ? nullptr
                                 : i < 2 ? shared
                                         : std::make_shared<render::RenderDesc>(testing::any_look(r)));
        }
        const std::string text = write_scene_json(file);
        const Loaded<SceneFile> read = read_scene_file_json(text, "s.json", nullptr, unchecked());
        ASSERT_TRUE(read.ok()) << read.report();
        ASSERT_EQ(read.value->has_view, file.has_view);
        ASSERT_EQ(read.value->view, file.view);
        ASSERT_EQ(read.value->looks.size(), 4u);
        for (int i = 0; i < 3; ++i) ASSERT_EQ(*read.value->looks[i], *file.looks[i]);
        EXPECT_EQ(read.value->looks[3], nullptr);

        const Loaded<SceneFile> decoded = decode_scene_file(encode_scene(file), "s.bin", unchecked());
        ASSERT_TRUE(decoded.ok()) << decoded.report();
        EXPECT_EQ(decoded.value->looks[0], decoded.value->looks[1]) << "binary keeps a shared look shared";
        ASSERT_EQ(write_scene_json(*decoded.value), text);
    }
}

TEST(RenderSettings, EmitterFilesGiveTheirLookToEveryInstanceNamingThem) {
    testing::TempFolder folder;
    render::RenderDesc look;
    look.blending = render::Blending::alpha;
    ASSERT_TRUE(save_emitter(folder.path() / "fx.emitter.json", with_look(EmitterDesc{}, look)).ok());
    testing::write_text(folder.path() / "s.scene.json", R"({"format": "mote.scene", "version": 6, "emitters": [
        {"emitter": "fx.emitter.json"}, {"emitter": "fx.emitter.json"}, {"emitter": {}}]})");
    ResourceCache cache;
    const Loaded<SceneFile> scene = load_scene_file(folder.path() / "s.scene.json", cache);
    ASSERT_TRUE(scene.ok()) << scene.report();
    ASSERT_NE(scene.value->looks[0], nullptr);
    EXPECT_EQ(*scene.value->looks[0], look);
    EXPECT_EQ(scene.value->looks[0], scene.value->looks[1]);
    EXPECT_EQ(scene.value->looks[2], nullptr);
    EXPECT_FALSE(scene.value->has_view);
    // The path is kept, so a JSON save does not copy the look into the scene.
    EXPECT_EQ(write_scene_json(*scene.value).find("blending"), std::string::npos);
}

TEST(RenderSettings, InvalidRenderFieldsAreReportedWithTheirPaths) {
    const std::string text = R"({"format": "mote.scene", "version": 1,
 "view": {"camera": {"distance": -2, "pitch": 90}},
 "emitters": [{"emitter": {"render": {
   "shape": "cone",
   "size": {"scale": [0.1, -1, 0.1]},
   "opacity": {"driver": "lifetime", "curve": {"keys": [{"t": 0, "value": 1}, {"t": 0.5, "value": 0.5}, {"t": 0.25, "value": 0}]}},
   "colr": 1}}}]})";
    const Loaded<SceneFile> read = read_scene_file_json(text, "scene.json", nullptr);
    EXPECT_FALSE(read.ok());
    const std::string all = messages(read.diagnostics);
    EXPECT_NE(all.find("scene.json:2:34: view.camera.distance: must be > 0, got -2\n"), std::string::npos) << all;
    EXPECT_NE(all.find("view.camera.pitch: "), std::string::npos) << all;
    EXPECT_NE(all.find("scene.json:4:13: emitters[0].emitter.render.shape: must be one of \"quad\", \"cube\", "
                       "\"sphere\", \"mesh\", got \"cone\"\n"),
              std::string::npos)
        << all;
    EXPECT_NE(
        all.find("scene.json:5:22: emitters[0].emitter.render.size.scale: each must be > 0, got [0.1, -1, 0.1]\n"),
        std::string::npos)
        << all;
    EXPECT_NE(
        all.find(
            "emitters[0].emitter.render.opacity.curve.keys[2].t: must be >= the previous key's t (0.5), got 0.25\n"),
        std::string::npos)
        << all;
    EXPECT_NE(all.find("scene.json:7:4: warning: emitters[0].emitter.render.colr: unknown field, ignored, got 1\n"),
              std::string::npos)
        << all;
}

TEST(RenderSettings, TrailsReadByNameAndAreValidated) {
    const Loaded<EmitterFile> ribbon = read_emitter_file_json(R"({"format": "mote.emitter", "version": 6,
 "render": {"trail": {"mode": "ribbon", "width": 0.2, "ribbon_split": 4, "draw_particles": false,
   "color_over_trail": {"keys": [{"t": 0, "color": [1, 0, 0]}]}}}})",
                                                              "e.json");
    ASSERT_TRUE(ribbon.ok()) << ribbon.report();
    render::TrailDesc expected;
    expected.mode = render::TrailMode::ribbon;
    expected.width = 0.2f;
    expected.ribbon_split = 4;
    expected.draw_particles = false;
    expected.color_over_trail = {{{0.0f, {1.0f, 0.0f, 0.0f}}}};
    EXPECT_EQ(ribbon.value->render->trail, expected);
    EXPECT_NE(write_emitter_json(*ribbon.value).find("\"mode\": \"ribbon\""), std::string::npos);

    const Loaded<EmitterFile> bad = read_emitter_file_json(R"({"format": "mote.emitter", "version": 6,
 "render": {"trail": {"mode": "trail", "max_points": 1, "max_time": 0}}})",
                                                           "e.json");
    EXPECT_FALSE(bad.ok());
    const std::string all = messages(bad.diagnostics);
    EXPECT_NE(all.find("render.trail.max_points: must be in [2, 256], got 1\n"), std::string::npos) << all;
    EXPECT_NE(all.find("render.trail.max_time: must be > 0, got 0\n"), std::string::npos) << all;
}

TEST(RenderSettings, BinaryValidationNamesTheRenderField) {
    render::RenderDesc look;
    look.opacity.base = 2.0f;
    const Loaded<EmitterFile> back = decode_emitter_file(encode_emitter(with_look(EmitterDesc{}, look)), "e.bin");
    EXPECT_FALSE(back.ok());
    EXPECT_NE(messages(back.diagnostics).find("e.bin: render.opacity.base: "), std::string::npos)
        << messages(back.diagnostics);
}

TEST(RenderSettings, BinaryLooksAreCheckedLikeTheRest) {
    std::string payload = encode_emitter(EmitterDesc{}).substr(detail::kHeaderSize);
    const std::string look = encode_emitter(with_look(EmitterDesc{}, render::RenderDesc{})).substr(detail::kHeaderSize);
    // The byte before a look is 1; writers never write a 0 there: it is no look.
    const std::string zero = payload + std::string(1, '\0');
    EXPECT_EQ(messages(decode_emitter_file(detail::wrap_payload(detail::emitter_kind(), zero), "e.bin").diagnostics),
              "e.bin: trailing bytes: the payload ends 1 bytes early (at byte " +
                  std::to_string(detail::kHeaderSize + payload.size()) + ")\n");
    // Cut inside the look: truncated, named by field.
    const std::string cut = look.substr(0, payload.size() + 3);
    EXPECT_NE(messages(decode_emitter_file(detail::wrap_payload(detail::emitter_kind(), cut), "e.bin").diagnostics)
                  .find("e.bin: render.orientation.mode: truncated: needs 1 more bytes, 0 left"),
              std::string::npos);
    // A hostile key count is refused before anything is allocated.
    render::RenderDesc one_key;
    one_key.size.over_lifetime.keys = {{0.0f, 1.0f}};
    std::string keyed = encode_emitter(with_look(EmitterDesc{}, one_key)).substr(detail::kHeaderSize);
    const std::size_t count_at = keyed.find(std::string("\x01\0\0\0\0\0\0\0\0\0\x80\x3f", 12));
    ASSERT_NE(count_at, std::string::npos);
    keyed[count_at + 3] = '\x7f';
    EXPECT_NE(messages(decode_emitter_file(detail::wrap_payload(detail::emitter_kind(), keyed), "e.bin").diagnostics)
                  .find("render.size.over_lifetime.keys: must hold at most 1024 values"),
              std::string::npos);
}

TEST(RenderSettings, FilesWithoutRenderSettingsAreVersionOnesBytes) {
    const EmitterDesc desc;
    EXPECT_EQ(encode_emitter(EmitterFile{std::make_shared<EmitterDesc>(desc), nullptr}), encode_emitter(desc));
    SceneFile file;
    file.scene.emitters.push_back({"a", {}, {}, {}, std::make_shared<EmitterDesc>(), ""});
    file.looks.push_back(nullptr);
    EXPECT_EQ(encode_scene(file), encode_scene(file.scene));
    EXPECT_EQ(write_scene_json(file), write_scene_json(file.scene));
}

TEST(RenderSettings, Version1SamplesLoadWithoutRenderSettings) {
    const std::filesystem::path v1 = std::filesystem::path(MOTE_SOURCE_DIR) / "tests/data/v1";
    for (const char* name : {"fountain.emitter.json", "fountain.emitter.bin", "sparks.emitter.json"}) {
        const Loaded<EmitterFile> loaded = load_emitter_file(v1 / name);
        ASSERT_TRUE(loaded.ok()) << name << "\n" << loaded.report();
        EXPECT_EQ(loaded.value->render, nullptr) << name;
    }
    for (const char* name : {"showcase.scene.json", "showcase.scene.bin"}) {
        ResourceCache cache;
        const Loaded<SceneFile> loaded = load_scene_file(v1 / name, cache);
        ASSERT_TRUE(loaded.ok()) << name << "\n" << loaded.report();
        EXPECT_TRUE(loaded.value->has_view);  // the view of version 5 and before
        EXPECT_EQ(loaded.value->view, render::version5_view());
        ASSERT_EQ(loaded.value->looks.size(), loaded.value->scene.emitters.size());
        for (const auto& look : loaded.value->looks) EXPECT_EQ(look, nullptr) << name;
    }
}

}  // namespace
}  // namespace mote::io
