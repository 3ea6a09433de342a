// Replays every fuzz corpus input and every crash the fuzzers ever found
// (tests/fuzz/) through the parsers, so the normal build and test run keep
// them fixed without clang or libFuzzer.

#include <filesystem>

#include <gtest/gtest.h>

#include "fuzz_targets.hpp"
#include "temp_folder.hpp"

namespace mote::io {
namespace {

const std::filesystem::path kFuzz = std::filesystem::path(MOTE_SOURCE_DIR) / "tests/fuzz";

TEST(FuzzCorpus, EveryInputIsReadCleanly) {
    int inputs = 0;
    for (const fuzz::Target& target : fuzz::targets()) {
        for (const char* kind : {"corpus", "crashes"}) {
            const std::filesystem::path folder = kFuzz / kind / target.name;
            if (!std::filesystem::is_directory(folder)) continue;
            for (const auto& entry : std::filesystem::directory_iterator(folder)) {
                if (!entry.is_regular_file() || entry.path().filename().string().starts_with(".")) continue;
                const std::string bytes = testing::read_text(entry.path());
                SCOPED_TRACE(entry.path().string());
                target.run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
                ++inputs;
            }
        }
    }
    EXPECT_GE(inputs, 10);  // the folders were found
}

}  // namespace
}  // namespace mote::io
