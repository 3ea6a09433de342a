// Flipbooks: the frame each particle shows, on the CPU (flipbook_frame) and
// in pixels, for every mode, with and without blending between frames.

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "mote/render/particle_look.hpp"

#include "reference_support.hpp"
#include "render_support.hpp"

namespace mote::render {
namespace {

using test::channel;
using test::draw;
using test::empty_view;
using test::Particles;
using test::pixel_at;

FlipbookDesc grid(std::uint32_t columns, std::uint32_t rows, FlipbookMode mode) {
    FlipbookDesc f;
    f.columns = columns;
    f.rows = rows;
    f.mode = mode;
    return f;
}

TEST(Flipbook, LifetimeRunsThroughTheFramesCyclesTimes) {
    FlipbookDesc f = grid(4, 2, FlipbookMode::lifetime);
    EXPECT_EQ(flipbook_frames(f), 8u);
    EXPECT_EQ(flipbook_frame(f, 0.0f, 0, 0, 0).first, 0u);
    EXPECT_EQ(flipbook_frame(f, 0.13f, 0, 0, 0).first, 1u);  // 0.13 x 8 = 1.04
    EXPECT_EQ(flipbook_frame(f, 0.99f, 0, 0, 0).first, 7u);
    f.cycles = 2.0f;
    EXPECT_EQ(flipbook_frame(f, 0.55f, 0, 0, 0).first, 0u);  // 8.8: the second cycle's first frame
    f.frame_count = 6;                                       // the last two tiles unused
    f.cycles = 1.0f;
    EXPECT_EQ(flipbook_frames(f), 6u);
    EXPECT_EQ(flipbook_frame(f, 0.99f, 0, 0, 0).first, 5u);
    f.start_frame = 4;
    EXPECT_EQ(flipbook_frame(f, 0.5f, 0, 0, 0).first, 1u);  // 3 + 4 wraps to 1
}

TEST(Flipbook, FpsCountsFramesOfAgeAndLoops) {
    FlipbookDesc f = grid(2, 2, FlipbookMode::fps);
    f.fps = 10.0f;
    EXPECT_EQ(flipbook_frame(f, 0, 0.05f, 0, 0).first, 0u);
    EXPECT_EQ(flipbook_frame(f, 0, 0.25f, 0, 0).first, 2u);
    EXPECT_EQ(flipbook_frame(f, 0, 0.45f, 0, 0).first, 0u);  // 4.5 frames: looped
}

TEST(Flipbook, SpeedMapsTheRangeOntoFirstToLast) {
    FlipbookDesc f = grid(3, 1, FlipbookMode::speed);
    f.range = {1.0f, 3.0f};
    EXPECT_EQ(flipbook_frame(f, 0, 0, 0.0f, 0).first, 0u);
    EXPECT_EQ(flipbook_frame(f, 0, 0, 2.1f, 0).first, 1u);
    EXPECT_EQ(flipbook_frame(f, 0, 0, 9.0f, 0).first, 2u);
    f.blend = true;
    const FlipbookFrame last = flipbook_frame(f, 0, 0, 9.0f, 0);
    EXPECT_EQ(last.second, 2u);  // no wrap past the last frame
    const FlipbookFrame between = flipbook_frame(f, 0, 0, 1.5f, 0);
    EXPECT_EQ(between.first, 0u);
    EXPECT_EQ(between.second, 1u);
    EXPECT_NEAR(between.blend, 0.5f, 1e-6f);
}

TEST(Flipbook, RandomFramesAreStablePerParticleAndCoverTheSheet) {
    const FlipbookDesc f = grid(4, 4, FlipbookMode::random);
    std::uint32_t seen[16] = {};
    for (std::uint32_t id = 0; id < 1600; ++id) {
        const FlipbookFrame a = flipbook_frame(f, 0.1f, 0.3f, 1.0f, id);
        EXPECT_EQ(a, flipbook_frame(f, 0.9f, 7.0f, 4.0f, id));  // the same all its life
        EXPECT_EQ(a.blend, 0.0f);
        ++seen[a.first];
    }
    for (std::uint32_t n : seen) EXPECT_NEAR(n, 100.0, 40.0);  // roughly even
}

// A 2 x 2 sheet: red, green (top row), blue, white (bottom row).
const std::string& sheet_png() {
    static const std::string path = [] {
        Image sheet(64, 64);
        for (int y = 0; y < 64; ++y) {
            for (int x = 0; x < 64; ++x) {
                const int frame = (y / 32) * 2 + x / 32;
                const Rgba8 colors[4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 255, 255}};
                std::uint8_t* p = &sheet.pixels[(static_cast<std::size_t>(y) * 64 + static_cast<std::size_t>(x)) * 4];
                p[0] = colors[frame].r, p[1] = colors[frame].g, p[2] = colors[frame].b, p[3] = 255;
            }
        }
        const std::string file = (std::filesystem::temp_directory_path() / "mote_test_sheet.png").string();
        EXPECT_EQ(write_png(file, sheet), "");
        return file;
    }();
    return path;
}

RenderDesc sheet_look(FlipbookMode mode) {
    RenderDesc look = test::opaque_look(vec3{1.0f}, Blending::alpha, 0.7f);
    look.texture.path = sheet_png();
    look.texture.flipbook = grid(2, 2, mode);
    return look;
}

const vec3 kFrameColor[4] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};

::testing::AssertionResult shows(Rgba8 c, vec3 color) {
    if (std::abs(c.r - channel(color.x)) <= 3 && std::abs(c.g - channel(color.y)) <= 3 &&
        std::abs(c.b - channel(color.z)) <= 3)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got (" << int(c.r) << ", " << int(c.g) << ", " << int(c.b) << ")";
}

// Three particles of a 1 s life at ages 0.1, 0.4 and 0.85: frames 0, 1 and 3.
TEST(Flipbook, ThreeAgesShowTheirFrames) {
    Particles p;
    p.lifetime = 1.0f;
    p.time = 1.0;
    const float ages[3] = {0.1f, 0.4f, 0.85f};
    const vec3 at[3] = {{-1.2f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {1.2f, 0.0f, 0.0f}};
    for (int k = 0; k < 3; ++k) p.add(at[k], vec3{0.0f}, 1.0f - ages[k]);
    const RenderDesc look = sheet_look(FlipbookMode::lifetime);
    const ViewDesc view = empty_view();
    const Image image = draw(view, {{p.view(), &look}});
    const ParticleView v = p.view();
    const std::uint32_t expected[3] = {0u, 1u, 3u};
    for (std::size_t i = 0; i < 3; ++i) {
        const std::uint32_t frame = flipbook_frame(look, v, i).first;
        EXPECT_EQ(frame, expected[i]);
        EXPECT_TRUE(shows(pixel_at(image, view.camera, at[i]), kFrameColor[frame])) << "age " << ages[i];
    }
    test::expect_reference("flipbook_ages", image);
}

TEST(Flipbook, BlendingCrossFadesIntoTheNextFrame) {
    Particles p;
    p.lifetime = 1.0f;
    p.time = 1.0;
    p.add({0.0f, 0.0f, 0.0f}, vec3{0.0f}, 1.0f - 0.375f);  // 1.5 frames: halfway from green to blue
    RenderDesc look = sheet_look(FlipbookMode::lifetime);
    look.texture.flipbook.blend = true;
    const ViewDesc view = empty_view();
    const FlipbookFrame f = flipbook_frame(look, p.view(), 0);
    ASSERT_EQ(f.first, 1u);
    ASSERT_NEAR(f.blend, 0.5f, 1e-3f);
    EXPECT_TRUE(shows(pixel_at(draw(view, {{p.view(), &look}}), view.camera, {0, 0, 0}), {0.0f, 0.5f, 0.5f}));
}

TEST(Flipbook, RandomFramesInPixelsMatchTheCpu) {
    Particles p;
    for (int k = 0; k < 6; ++k) p.add({-1.5f + 0.6f * static_cast<float>(k), 0.0f, 0.0f});
    for (auto& id : p.id) id = id * 7919u + 13u;  // spawn ids need not be indices
    RenderDesc look = sheet_look(FlipbookMode::random);
    look.size.scale = vec3{0.4f};
    const ViewDesc view = empty_view();
    const Image image = draw(view, {{p.view(), &look}});
    const ParticleView v = p.view();
    for (std::size_t i = 0; i < v.size(); ++i) {
        const std::uint32_t frame = flipbook_frame(look, v, i).first;
        EXPECT_TRUE(shows(pixel_at(image, view.camera, v.position(i)), kFrameColor[frame])) << "particle " << i;
    }
}

}  // namespace
}  // namespace mote::render
