// Every preset `mote new` writes and the editor offers is a file Mote reads
// without a problem, under a unique name, byte for byte the catalog's file.

#include "mote/presets/presets.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "mote/io/emitter_file.hpp"
#include "mote/io/scene_file.hpp"

namespace mote::presets {
namespace {

// Example scenes are self-contained: a preset that names an emitter file
// could not be written on its own by `mote new`.
io::ResolvedEmitter refuse(const std::string& path) {
    return io::ResolvedEmitter{nullptr, {}, "presets must not name emitter files (" + path + ")"};
}

std::string read(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

std::string messages(const std::vector<io::Diagnostic>& diagnostics) {
    std::string text;
    for (const io::Diagnostic& d : diagnostics) text += d.message() + "\n";
    return text;
}

TEST(Presets, TheCatalogHasTheQuickPresetsAndTheFountain) {
    for (const char* name : {"continuous", "burst", "fountain"}) {
        const Preset* p = find(name);
        ASSERT_NE(p, nullptr) << name;
        EXPECT_EQ(p->name, name);
    }
    EXPECT_EQ(find("continuous")->kind, Kind::emitter);
    EXPECT_EQ(find("burst")->kind, Kind::emitter);
    EXPECT_EQ(find("fountain")->kind, Kind::scene);
    EXPECT_EQ(find("fountain")->file_name, "fountain.scene.json");
    EXPECT_EQ(find("no-such-preset"), nullptr);
    EXPECT_EQ(find(""), nullptr);
}

TEST(Presets, NamesAreUniqueAndEveryFieldIsFilled) {
    std::set<std::string_view> names;
    for (const Preset& p : all()) {
        EXPECT_TRUE(names.insert(p.name).second) << "twice: " << p.name;
        EXPECT_FALSE(p.summary.empty()) << p.name;
        EXPECT_EQ(p.summary.find('\n'), std::string_view::npos) << p.name << ": the summary is one line";
        EXPECT_FALSE(p.text.empty()) << p.name;
        const std::string_view suffix = p.kind == Kind::emitter ? ".emitter.json" : ".scene.json";
        EXPECT_TRUE(p.file_name.ends_with(suffix)) << p.name << ": " << p.file_name;
        EXPECT_EQ(find(p.name), &p);
    }
    EXPECT_GE(names.size(), 3u);
}

TEST(Presets, EveryPresetParsesAndValidates) {
    io::ReadOptions strict;
    strict.strict = true;  // no unknown fields either
    for (const Preset& p : all()) {
        const std::string label(p.file_name);
        if (p.kind == Kind::emitter) {
            const io::Loaded<io::EmitterFile> loaded = io::read_emitter_file_json(p.text, label, strict);
            EXPECT_TRUE(loaded.ok()) << p.name << ":\n" << messages(loaded.diagnostics);
            EXPECT_TRUE(loaded.diagnostics.empty()) << p.name << ":\n" << messages(loaded.diagnostics);
            // The EmitterDesc-only reader agrees.
            EXPECT_TRUE(io::read_emitter_json(p.text, label, strict).ok()) << p.name;
        } else {
            const io::Loaded<io::SceneFile> loaded = io::read_scene_file_json(p.text, label, refuse, strict);
            EXPECT_TRUE(loaded.ok()) << p.name << ":\n" << messages(loaded.diagnostics);
            EXPECT_TRUE(loaded.diagnostics.empty()) << p.name << ":\n" << messages(loaded.diagnostics);
            if (loaded.ok()) {
                EXPECT_FALSE(loaded.value->scene.emitters.empty()) << p.name;
                for (const SceneEmitter& e : loaded.value->scene.emitters) {
                    EXPECT_TRUE(e.emitter_path.empty()) << p.name << ": " << e.name << " names a file";
                }
            }
        }
    }
}

// The compiled presets are presets/catalog.json's entries, in its order,
// each the text of its file as it is now: a stale build fails here instead
// of shipping an old preset.
TEST(Presets, TheCompiledCatalogIsTheCatalogFile) {
    const std::filesystem::path root(MOTE_SOURCE_DIR);
    const nlohmann::json catalog = nlohmann::json::parse(read(root / "presets/catalog.json"));
    ASSERT_TRUE(catalog.is_array());
    ASSERT_EQ(catalog.size(), all().size());
    for (std::size_t k = 0; k < catalog.size(); ++k) {
        const Preset& p = all()[k];
        const std::string file = catalog[k].at("file").get<std::string>();
        EXPECT_EQ(p.name, catalog[k].at("name").get<std::string>());
        EXPECT_EQ(p.summary, catalog[k].at("summary").get<std::string>());
        EXPECT_EQ(p.file_name, std::filesystem::path(file).filename().string());
        EXPECT_EQ(p.text, read(root / file)) << file;
    }
}

TEST(Presets, KindsHaveNames) {
    EXPECT_EQ(to_string(Kind::emitter), "emitter");
    EXPECT_EQ(to_string(Kind::scene), "scene");
}

}  // namespace
}  // namespace mote::presets
