// Saves replace a file atomically; a failed save leaves the old file as it was.

#include "mote/io/save.hpp"

#include <sys/resource.h>
#include <sys/stat.h>

#include <csignal>

#include <gtest/gtest.h>

#include "mote/io/emitter_file.hpp"

#include "temp_folder.hpp"

namespace mote::io {
namespace {

std::vector<std::string> entries(const std::filesystem::path& folder) {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(folder)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

TEST(Save, ReplacesTheFileAndLeavesNothingElse) {
    const testing::TempFolder folder;
    const auto file = folder.path() / "a.json";
    ASSERT_TRUE(save_file(file, "first").ok());
    ASSERT_TRUE(save_file(file, "second").ok());
    EXPECT_EQ(testing::read_text(file), "second");
    EXPECT_EQ(entries(folder.path()), std::vector<std::string>{"a.json"});
}

TEST(Save, KeepsTheReplacedFilesPermissions) {
    const testing::TempFolder folder;
    const auto file = folder.path() / "a.json";
    ASSERT_TRUE(save_file(file, "first").ok());
    ::chmod(file.c_str(), 0640);
    ASSERT_TRUE(save_file(file, "second").ok());
    struct stat info {};
    ASSERT_EQ(::stat(file.c_str(), &info), 0);
    EXPECT_EQ(info.st_mode & 0777, 0640u);
}

TEST(Save, ThroughASymbolicLinkReplacesItsTargetAndKeepsTheLink) {
    const testing::TempFolder folder;
    std::filesystem::create_directories(folder.path() / "real");
    const auto target = folder.path() / "real" / "a.json";
    const auto link = folder.path() / "a.json";
    ASSERT_TRUE(save_file(target, "first").ok());
    std::filesystem::create_symlink(target, link);
    ASSERT_TRUE(save_file(link, "second").ok());
    EXPECT_TRUE(std::filesystem::is_symlink(link));
    EXPECT_EQ(testing::read_text(target), "second");
    EXPECT_EQ(entries(folder.path() / "real"), std::vector<std::string>{"a.json"});
}

TEST(Save, FailsWhenTheFolderCannotHoldFiles) {
    // A path under a regular file: refused for root too.
    const testing::TempFolder folder;
    testing::write_text(folder.path() / "plain", "x");
    const SaveResult result = save_file(folder.path() / "plain" / "a.json", "data");
    EXPECT_FALSE(result.ok());
    EXPECT_EQ(result.error, "cannot save " + (folder.path() / "plain" / "a.json").string() +
                                ": cannot create a temporary file in " + (folder.path() / "plain").string() +
                                ": Not a directory");
}

TEST(Save, AFailedWriteLeavesTheOldFileUntouched) {
    // A file size limit makes the write fail as a full disk would, for root too.
    const testing::TempFolder folder;
    const auto file = folder.path() / "scene.json";
    ASSERT_TRUE(save_file(file, "the old version").ok());

    const auto previous_handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit previous{};
    ::getrlimit(RLIMIT_FSIZE, &previous);
    rlimit small = previous;
    small.rlim_cur = 1024;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    const SaveResult result = save_file(file, std::string(1 << 20, 'x'));
    ::setrlimit(RLIMIT_FSIZE, &previous);
    std::signal(SIGXFSZ, previous_handler);

    EXPECT_FALSE(result.ok());
    EXPECT_EQ(result.error, "cannot save " + file.string() + ": write: File too large");
    EXPECT_EQ(testing::read_text(file), "the old version");
    EXPECT_EQ(entries(folder.path()), std::vector<std::string>{"scene.json"});  // no temporary file left
}

TEST(Save, AFolderInTheWayIsRefusedAndLeftUntouched) {
    const testing::TempFolder folder;
    const auto target = folder.path() / "taken";
    std::filesystem::create_directories(target / "inside");
    const SaveResult result = save_emitter(target, EmitterDesc{});
    EXPECT_EQ(result.error, "cannot save " + target.string() +
                                ": it is a folder, not a regular file; Mote replaces only regular files");
    EXPECT_TRUE(std::filesystem::is_directory(target / "inside"));
    EXPECT_EQ(entries(folder.path()), std::vector<std::string>{"taken"});
}

// A rename over a FIFO (or, for root, over /dev/null) would succeed and put a
// plain file where the special one was; a save must refuse it instead. FIFOs
// stand in for devices here: any user can make one, and no test touches /dev.
TEST(Save, RefusesAFifoAndLeavesItInPlace) {
    const testing::TempFolder folder;
    const auto fifo = folder.path() / "pipe.snapshot.bin";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const SaveResult result = save_file(fifo, "data");
    EXPECT_EQ(result.error, "cannot save " + fifo.string() +
                                ": it is a FIFO (named pipe), not a regular file; Mote replaces only regular files");
    EXPECT_TRUE(std::filesystem::is_fifo(fifo));
    EXPECT_EQ(entries(folder.path()), std::vector<std::string>{"pipe.snapshot.bin"});  // no temporary file left
}

TEST(Save, RefusesALinkToAFifoAndKeepsBoth) {
    const testing::TempFolder folder;
    const auto fifo = folder.path() / "pipe";
    const auto link = folder.path() / "a.scene.json";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::filesystem::create_symlink(fifo, link);
    EXPECT_FALSE(save_file(link, "data").ok());
    EXPECT_TRUE(std::filesystem::is_symlink(link));
    EXPECT_TRUE(std::filesystem::is_fifo(fifo));
    EXPECT_EQ(entries(folder.path()), (std::vector<std::string>{"a.scene.json", "pipe"}));
}

TEST(Save, ReadFileRefusesFilesOverTheLimit) {
    const testing::TempFolder folder;
    testing::write_text(folder.path() / "big", std::string(100, 'x'));
    const FileContents big = read_file(folder.path() / "big", 99);
    EXPECT_FALSE(big.ok());
    EXPECT_EQ(big.error, "too large: 100 bytes, the limit is 99");
    EXPECT_EQ(read_file(folder.path() / "big", 100).bytes.size(), 100u);
    EXPECT_EQ(read_file(folder.path(), 100).error, "is a directory");
}

}  // namespace
}  // namespace mote::io
