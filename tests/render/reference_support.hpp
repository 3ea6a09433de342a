#pragma once
// Reference images: a rendered image compared with a PNG committed under
// tests/data/render/.
//
// Tolerance: the mean absolute difference per channel must stay within
// kMeanTolerance and no channel of any pixel may differ by more than
// kMaxTolerance (both out of 255). llvmpipe is deterministic for one Mesa
// build on one CPU, so these normally compare equal; the margins absorb what
// differs between machines: llvmpipe's SIMD width (LP_NATIVE_VECTOR_WIDTH
// 128 vs 256 rounds blending and interpolation differently by a level or
// two) and edge pixels of one-pixel lines that flip between neighbours. A
// missing or misplaced particle, a wrong colour or a lost debug line changes
// dozens of levels over many pixels and fails both. Each image test also
// asserts what its picture must show with pixel checks of its own, so that
// regenerating the images cannot hide a regression.
//
// To update after an intended change: MOTE_UPDATE_REFERENCES=1 ctest -R render,
// look at the new images, and say why they changed in the commit message.
// On failure the rendered image is written next to the system's temporary
// files (the message says where) for a look.

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "mote/render/image.hpp"

namespace mote::render::test {

inline constexpr double kMeanTolerance = 0.5;
inline constexpr int kMaxTolerance = 48;
inline constexpr int kShift = 1;

inline void expect_reference(const std::string& name, const Image& image) {
    const std::string path = std::string(MOTE_RENDER_REFERENCE_DIR) + "/" + name + ".png";
    const char* update = std::getenv("MOTE_UPDATE_REFERENCES");
    if (update != nullptr && std::string(update) == "1") {
        ASSERT_EQ(write_png(path, image), "");
        std::cout << "[ update   ] wrote " << path << "\n";
        return;
    }
    std::string error;
    const Image expected = read_png(path, &error);
    ASSERT_FALSE(expected.empty()) << error << " (MOTE_UPDATE_REFERENCES=1 writes it)";
    const ImageDifference d = compare(image, expected, kShift);
    ASSERT_TRUE(d.same_size);
    std::cout << "[ compare  ] " << name << ": mean " << d.mean << ", max " << d.max << ", " << d.differing
              << " pixels differ\n";
    if (d.mean <= kMeanTolerance && d.max <= kMaxTolerance) return;
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mote_render_failures";
    std::filesystem::create_directories(dir);
    const std::string actual = (dir / (name + ".png")).string();
    write_png(actual, image);
    ADD_FAILURE() << name << ": mean difference " << d.mean << " (at most " << kMeanTolerance << "), max " << d.max
                  << " (at most " << kMaxTolerance << "), " << d.differing << " pixels differ; rendered image in "
                  << actual;
}

}  // namespace mote::render::test
