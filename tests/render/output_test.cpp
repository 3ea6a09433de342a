// The frame's output: lit and blended in linear light, written with the sRGB
// transfer curve (or linear, as before version 6), and HDR frames tone-mapped.

#include <cmath>
#include <vector>

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include "reference_support.hpp"
#include "render_support.hpp"

namespace mote::render {
namespace {

using test::channel;
using test::draw;
using test::empty_view;
using test::linear_channel;
using test::opaque_look;
using test::Particles;
using test::pixel_at;

// Sixteen opaque quads in a row, linear grey 0 to 1: a known gradient.
struct Gradient {
    static constexpr int kSteps = 16;
    std::vector<Particles> particles{kSteps};
    std::vector<RenderDesc> looks;
    std::vector<float> levels;

    Gradient() {
        for (int k = 0; k < kSteps; ++k) {
            const float v = static_cast<float>(k) / static_cast<float>(kSteps - 1);
            particles[k].add(position(k));
            looks.push_back(opaque_look(vec3{v}, Blending::alpha, 0.24f));
            levels.push_back(v);
        }
    }
    static vec3 position(int k) { return {-1.8f + 0.24f * static_cast<float>(k), 0.0f, 0.0f}; }
    std::vector<EmitterDraw> draws() const {
        std::vector<EmitterDraw> d;
        for (int k = 0; k < kSteps; ++k) d.push_back({particles[k].view(), &looks[k]});
        return d;
    }
};

TEST(Output, AGradientIsWrittenWithTheSrgbCurve) {
    const Gradient g;
    const ViewDesc view = empty_view();
    const Image image = draw(view, g.draws());
    for (int k = 0; k < Gradient::kSteps; ++k) {
        const Rgba8 c = pixel_at(image, view.camera, Gradient::position(k));
        // The curve itself, not a gamma of 2.2: 0.0031308 and below is linear.
        const int expected = channel(g.levels[k]);
        EXPECT_NEAR(c.r, expected, 1) << "level " << g.levels[k];
        EXPECT_NEAR(c.g, expected, 1) << "level " << g.levels[k];
        EXPECT_NEAR(c.b, expected, 1) << "level " << g.levels[k];
    }
    // Middle grey in linear light is 188 of 255, not 128.
    EXPECT_NEAR(channel(0.5f), 188, 0);
    test::expect_reference("srgb_gradient", image);
}

TEST(Output, LinearOutputWritesTheValuesAsTheyAre) {
    const Gradient g;
    ViewDesc view = empty_view();
    view.output.srgb = false;
    const Image image = draw(view, g.draws());
    for (int k = 0; k < Gradient::kSteps; ++k) {
        const Rgba8 c = pixel_at(image, view.camera, Gradient::position(k));
        EXPECT_NEAR(c.r, linear_channel(g.levels[k]), 1) << "level " << g.levels[k];
    }
}

TEST(Output, TheBackgroundIsALinearColourToo) {
    ViewDesc view = empty_view();
    for (const float v : {0.002f, 0.05f, 0.2f, 0.5f, 0.9f}) {
        view.background = {v, 0.0f, 1.0f - v};
        const Rgba8 c = draw(view, {}).at(3, 3);
        EXPECT_NEAR(c.r, channel(v), 1) << v;
        EXPECT_NEAR(c.b, channel(1.0f - v), 1) << v;
    }
}

// Alpha blending mixes light, not encoded values: half of white over black
// is linear 0.5, which shows as 188.
TEST(Output, BlendingHappensInLinearLight) {
    Particles p;
    p.add({0.0f, 0.0f, 0.0f});
    RenderDesc look = opaque_look(vec3{1.0f});
    look.opacity.base = 0.5f;
    const ViewDesc view = empty_view();
    const Rgba8 c = pixel_at(draw(view, {{p.view(), &look}}), view.camera, {0.0f, 0.0f, 0.0f});
    EXPECT_NEAR(c.r, channel(0.5f), 1);
}

float aces(float x) { return std::clamp(x * (2.51f * x + 0.03f) / (x * (2.43f * x + 0.59f) + 0.14f), 0.0f, 1.0f); }

// Two additive quads of 0.8 add up to 1.6: clipped without HDR, kept and
// tone-mapped with it.
TEST(Output, HdrFramesKeepLightOverOneAndToneMapIt) {
    Particles p;
    p.add({0.0f, 0.0f, 0.0f});
    p.add({0.0f, 0.0f, -0.1f});
    const RenderDesc look = opaque_look(vec3{0.8f, 0.4f, 0.1f}, Blending::additive);
    const std::vector<EmitterDraw> draws = {{p.view(), &look}};
    ViewDesc view = empty_view();
    auto centre = [&] { return pixel_at(draw(view, draws), view.camera, {0.0f, 0.0f, 0.0f}); };

    const Rgba8 clipped = centre();
    EXPECT_EQ(clipped.r, 255);
    EXPECT_NEAR(clipped.g, channel(0.8f), 1);

    view.output.hdr = true;
    view.output.tone_map = ToneMap::reinhard;
    Rgba8 c = centre();
    EXPECT_NEAR(c.r, channel(1.6f / 2.6f), 2);
    EXPECT_NEAR(c.g, channel(0.8f / 1.8f), 2);
    EXPECT_NEAR(c.b, channel(0.2f / 1.2f), 2);

    view.output.tone_map = ToneMap::aces;
    c = centre();
    EXPECT_NEAR(c.r, channel(aces(1.6f)), 2);
    EXPECT_NEAR(c.b, channel(aces(0.2f)), 2);

    view.output.exposure = 0.5f;
    EXPECT_NEAR(centre().r, channel(aces(0.8f)), 2);

    view.output.tone_map = ToneMap::clamp;
    view.output.exposure = 1.0f;
    EXPECT_EQ(centre().r, 255);
}

// Multisampled frames are resolved before the output pass: the flat inside
// of a quad is its colour, its edge a blend.
TEST(Output, MultisampledFramesResolveBeforeTheCurve) {
    std::string error;
    auto r = HeadlessRenderer::create(test::kSize, test::kSize, 4, &error);
    ASSERT_NE(r, nullptr) << error;
    Particles p;
    p.add({0.0f, 0.0f, 0.0f});
    const RenderDesc look = opaque_look(vec3{0.25f});
    const ViewDesc view = empty_view();
    const std::vector<EmitterDraw> draws = {{p.view(), &look}};
    const Image image = r->render(view, draws);
    EXPECT_NEAR(pixel_at(image, view.camera, {0.0f, 0.0f, 0.0f}).r, channel(0.25f), 1);
}

// A host whose framebuffer is multisampled (a window made with samples)
// cannot be blitted into: the frame is written by the output shader, with
// the same colours.
TEST(Output, AMultisampledHostFramebufferGetsTheSameColours) {
    const Gradient g;
    const ViewDesc view = empty_view();
    const Image expected = draw(view, g.draws());  // also makes the test context current
    const std::uint32_t blitted_draws = test::renderer().renderer().stats().draw_calls;
    const int n = test::kSize;
    GLuint color = 0, host = 0, resolved_color = 0, resolved = 0;
    glGenRenderbuffers(1, &color);
    glBindRenderbuffer(GL_RENDERBUFFER, color);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, n, n);
    glGenFramebuffers(1, &host);
    glBindFramebuffer(GL_FRAMEBUFFER, host);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
    const std::vector<EmitterDraw> draws = g.draws();
    test::renderer().renderer().draw(view, draws, n, n);
    EXPECT_EQ(test::renderer().renderer().stats().draw_calls, blitted_draws + 1);  // the output shader
    // Resolve and read back, rows bottom first.
    glGenRenderbuffers(1, &resolved_color);
    glBindRenderbuffer(GL_RENDERBUFFER, resolved_color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, n, n);
    glGenFramebuffers(1, &resolved);
    glBindFramebuffer(GL_FRAMEBUFFER, resolved);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolved_color);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, host);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved);
    glBlitFramebuffer(0, 0, n, n, 0, 0, n, n, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved);
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(n) * n * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, n, n, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &host);
    glDeleteFramebuffers(1, &resolved);
    glDeleteRenderbuffers(1, &color);
    glDeleteRenderbuffers(1, &resolved_color);
    for (int k = 0; k < Gradient::kSteps; ++k) {
        const vec3 px = project_to_pixel(view.camera, Gradient::position(k), n, n);
        const int x = static_cast<int>(px.x), y = n - 1 - static_cast<int>(px.y);
        const int got = pixels[(static_cast<std::size_t>(y) * n + static_cast<std::size_t>(x)) * 4];
        EXPECT_NEAR(got, channel(g.levels[k]), 1) << "level " << g.levels[k];
        EXPECT_NEAR(got, pixel_at(expected, view.camera, Gradient::position(k)).r, 1) << "level " << g.levels[k];
    }
}

}  // namespace
}  // namespace mote::render
