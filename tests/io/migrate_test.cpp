// The migration runner, with steps made up for the test: the real formats
// have none yet (version 1 is the first).

#include "migrate.hpp"

#include <gtest/gtest.h>

#include "mote/io/emitter_file.hpp"
#include "mote/io/scene_file.hpp"

namespace mote::io::detail {
namespace {

void rename_lifespan(Json& root) {  // "version 1" called it lifespan
    if (root.contains("lifespan")) {
        root["lifetime"] = root["lifespan"];
        root.erase("lifespan");
    }
}
void double_lifetime(Json& root) {  // "version 2" stored half the value
    if (root.contains("lifetime")) root["lifetime"] = root["lifetime"].get<float>() * 2.0f;
}

constexpr JsonMigration kSteps[] = {{1, rename_lifespan}, {2, double_lifetime}};

TEST(Migrate, AppliesEveryStepFromTheFilesVersionOn) {
    Json v1 = Json::parse(R"({"lifespan": 1.5})");
    migrate(v1, 1, kSteps);
    EXPECT_EQ(v1.dump(), R"({"lifetime":3.0})");
    Json v2 = Json::parse(R"({"lifetime": 1.5})");
    migrate(v2, 2, kSteps);
    EXPECT_EQ(v2.dump(), R"({"lifetime":3.0})");
    Json v3 = Json::parse(R"({"lifetime": 1.5})");
    migrate(v3, 3, kSteps);
    EXPECT_EQ(v3.dump(), R"({"lifetime":1.5})");
}

TEST(Migrate, EachFormatHasOneStepPerOlderVersion) {
    EXPECT_EQ(emitter_migrations().size(), kEmitterVersion - 1);
    EXPECT_EQ(scene_migrations().size(), kSceneVersion - 1);
}

}  // namespace
}  // namespace mote::io::detail
