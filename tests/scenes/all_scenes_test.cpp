// Every example scene: a self-contained file that loads without a warning,
// frames itself with a view, gives each emitter a look and is in the README.

#include <algorithm>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

const std::set<std::string> kExpected = {
    "fountain.scene.json",         "explosion.scene.json", "rain.scene.json",         "snow_globe.scene.json",
    "sand_box.scene.json",         "ring.scene.json",      "intermittent.scene.json", "moving_parent.scene.json",
    "mixed_colliders.scene.json",  "stress.scene.json",    "obstacles.scene.json",    "capsule_sparks.scene.json",
    "sand_heightfield.scene.json", "rain_roof.scene.json", "two_hoppers.scene.json",  "trails.scene.json",
    "falling_crates.scene.json",   "campfire.scene.json",  "moving_torch.scene.json", "firework.scene.json",
    "smoke_vortex.scene.json",     "leaves.scene.json",
};

TEST(AllScenes, TheLibraryHoldsTheExpectedScenesAndOnlyThose) {
    std::set<std::string> found;
    for (const auto& entry : std::filesystem::directory_iterator(kScenes)) {
        const std::string name = entry.path().filename().string();
        if (name.ends_with(".scene.json")) found.insert(name);
    }
    EXPECT_EQ(found, kExpected) << "a new scene needs its test here and in its own file";
}

TEST(AllScenes, EachIsSelfContainedWithAViewAndALookPerEmitter) {
    for (const std::string& name : kExpected) {
        SCOPED_TRACE(name);
        const std::unique_ptr<SceneRun> run = SceneRun::load(name);
        ASSERT_TRUE(run);
        EXPECT_TRUE(run->file().has_view);
        ASSERT_FALSE(run->scene().emitters.empty());
        ASSERT_EQ(run->file().looks.size(), run->scene().emitters.size());
        for (std::size_t k = 0; k < run->scene().emitters.size(); ++k) {
            const SceneEmitter& e = run->scene().emitters[k];
            EXPECT_FALSE(e.name.empty());
            EXPECT_TRUE(e.emitter_path.empty()) << e.name << " names an emitter file";
            EXPECT_NE(run->file().looks[k], nullptr) << e.name << " has no render look";
        }
    }
}

TEST(AllScenes, TheReadmeDescribesEachScene) {
    std::ifstream in(kScenes / "README.md");
    ASSERT_TRUE(in);
    const std::string readme{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    for (const std::string& name : kExpected) {
        EXPECT_NE(readme.find("`" + name + "`"), std::string::npos) << name;
    }
}

}  // namespace
}  // namespace mote::scenes_test
