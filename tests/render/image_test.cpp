#include "mote/render/image.hpp"

#include <filesystem>

#include <gtest/gtest.h>

namespace mote::render {
namespace {

TEST(Image, PngRoundTripKeepsRgbAndMakesAlphaOpaque) {
    Image a(3, 2);
    for (std::size_t i = 0; i < a.pixels.size(); ++i) a.pixels[i] = static_cast<std::uint8_t>(i * 11);
    const std::string path = (std::filesystem::temp_directory_path() / "mote_image_test.png").string();
    ASSERT_EQ(write_png(path, a), "");
    std::string error;
    const Image b = read_png(path, &error);
    std::filesystem::remove(path);
    ASSERT_EQ(error, "");
    ASSERT_EQ(b.width, 3);
    ASSERT_EQ(b.height, 2);
    const ImageDifference d = compare(a, b);
    EXPECT_TRUE(d.same_size);
    EXPECT_EQ(d.max, 0);
    EXPECT_EQ(b.at(2, 1).a, 255);
}

// The bytes the apps save atomically (io::save_file) are the file write_png writes.
TEST(Image, EncodedBytesAreThePngFile) {
    Image a(4, 3);
    for (std::size_t i = 0; i < a.pixels.size(); ++i) a.pixels[i] = static_cast<std::uint8_t>(i * 7);
    const std::string bytes = encode_png(a);
    ASSERT_GT(bytes.size(), 8u);
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    const std::string path = (std::filesystem::temp_directory_path() / "mote_image_encode_test.png").string();
    ASSERT_EQ(write_png(path, a), "");
    EXPECT_EQ(std::filesystem::file_size(path), bytes.size());
    std::filesystem::remove(path);
    EXPECT_TRUE(encode_png(Image{}).empty());
}

TEST(Image, ReadingAMissingFileSaysWhich) {
    std::string error;
    EXPECT_TRUE(read_png("/nonexistent/x.png", &error).empty());
    EXPECT_NE(error.find("/nonexistent/x.png"), std::string::npos);
}

TEST(Image, CompareMeasuresMeanAndMax) {
    Image a(2, 1), b(2, 1);
    b.pixels = a.pixels;
    b.pixels[0] = 30;  // one channel of one pixel
    const ImageDifference d = compare(a, b);
    EXPECT_EQ(d.max, 30);
    EXPECT_DOUBLE_EQ(d.mean, 30.0 / 6.0);
    EXPECT_EQ(d.differing, 1u);
    EXPECT_FALSE(compare(a, Image(1, 1)).same_size);
}

}  // namespace
}  // namespace mote::render

namespace mote::render {
namespace {

TEST(Image, ShiftToleranceForgivesALineMovedOnePixelButNotAMissingOne) {
    Image a(8, 8), b(8, 8), c(8, 8);
    for (int y = 0; y < 8; ++y) {
        a.pixels[static_cast<std::size_t>((y * 8 + 3) * 4)] = 200;  // a red vertical line at x = 3
        b.pixels[static_cast<std::size_t>((y * 8 + 4) * 4)] = 200;  // the same at x = 4
    }
    EXPECT_EQ(compare(a, b).max, 200);
    EXPECT_EQ(compare(a, b, 1).max, 0);
    EXPECT_EQ(compare(a, c, 1).max, 200);  // c has no line: both directions are checked
    EXPECT_EQ(compare(c, a, 1).max, 200);
}

}  // namespace
}  // namespace mote::render
