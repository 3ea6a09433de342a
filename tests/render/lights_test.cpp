// The frame's particle lights as gathered on the CPU (lights.cpp): how many
// each mode makes, random colours and intensities fixed by the spawn id and
// inside their intervals, the subsample's kept total, and the range past
// which a light adds nothing.

#include "lights.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "frame_view.hpp"
#include "light_tiles.hpp"
#include "render_support.hpp"

namespace mote::render {
namespace {

using test::Particles;

LightList gather(const Particles& p, const RenderDesc& look) {
    LightList lights;
    gather_lights(lights, EmitterDraw{p.view(), &look}, look);
    return lights;
}

Particles row(int n) {
    Particles p;
    for (int i = 0; i < n; ++i) p.add({static_cast<float>(i), 1.0f, 0.0f});
    return p;
}

TEST(Lights, UniqueMakesEveryParticleALightOfOneColour) {
    RenderDesc look;
    look.light.mode = LightMode::unique;
    look.light.color = {0.2f, 0.4f, 0.8f};
    look.light.intensity = 2.0f;
    look.light.specular = 0.5f;
    look.light.shininess = 16.0f;
    const LightList lights = gather(row(50), look);
    ASSERT_EQ(lights.count(), 50u);
    for (std::size_t k = 0; k < 50; ++k) {
        EXPECT_EQ(lights.lights[k].position, (vec3{static_cast<float>(k), 1.0f, 0.0f}));
        EXPECT_EQ(lights.lights[k].color, (vec3{0.4f, 0.8f, 1.6f}));
        EXPECT_EQ(lights.lights[k].specular, 0.5f);
        EXPECT_EQ(lights.lights[k].shininess, 16.0f);
    }
    look.light.mode = LightMode::emitter;
    EXPECT_EQ(gather(row(50), look).count(), 1u);
    look.light.mode = LightMode::none;
    EXPECT_EQ(gather(row(50), look).count(), 0u);
}

TEST(Lights, SubsampleKeepsTheTotal) {
    RenderDesc look;
    look.light.mode = LightMode::unique;
    look.light.subsample = 10;
    const LightList lights = gather(row(40), look);
    ASSERT_EQ(lights.count(), 10u);
    vec3 total{0.0f};
    for (const Light& l : lights.lights) total += l.color;
    EXPECT_NEAR(total.x, 40.0f * look.light.color.x, 1e-4f);
    EXPECT_EQ(lights.lights[0].position.x, 2.0f);  // (k + 1/2) n / m for k = 0
    look.light.subsample = 100;                    // more than alive: every particle, unscaled
    EXPECT_EQ(gather(row(40), look).count(), 40u);
    EXPECT_EQ(gather(row(40), look).lights[0].color, look.light.color);
}

TEST(Lights, RandomValuesAreFixedBySpawnIdAndInsideTheirIntervals) {
    RenderDesc look;
    look.light.mode = LightMode::per_particle;
    look.light.color_source = LightColor::random;
    look.light.color = {0.1f, 0.2f, 0.3f};
    look.light.color_max = {0.9f, 0.4f, 0.3f};
    look.light.random_intensity = true;
    look.light.intensity = 1.0f;
    look.light.intensity_max = 3.0f;
    Particles p = row(200);
    const LightList first = gather(p, look);
    ASSERT_EQ(first.count(), 200u);
    float lowest_red = 1e9f, highest_red = 0.0f;
    for (const Light& l : first.lights) {
        // colour * intensity: each channel between low * 1 and high * 3.
        EXPECT_GE(l.color.x, 0.1f * 1.0f - 1e-6f);
        EXPECT_LE(l.color.x, 0.9f * 3.0f + 1e-6f);
        EXPECT_GE(l.color.y, 0.2f - 1e-6f);
        EXPECT_LE(l.color.y, 0.4f * 3.0f + 1e-6f);
        lowest_red = std::min(lowest_red, l.color.x);
        highest_red = std::max(highest_red, l.color.x);
    }
    EXPECT_GT(highest_red - lowest_red, 1.0f);  // spread over the interval, not one value

    // The pool reordered (the grid solver does this) and a particle gone:
    // every light keeps its particle's values.
    Particles shuffled;
    for (int i = 199; i >= 0; i -= 2) {
        shuffled.add(p.view().position(i));
        shuffled.id.back() = p.id[i];
    }
    const LightList again = gather(shuffled, look);
    for (std::size_t k = 0; k < again.count(); ++k) {
        EXPECT_EQ(again.lights[k].color, first.lights[shuffled.id[k]].color);
    }
    for (std::uint32_t id : {0u, 7u, 123456u}) {
        const float t = spawn_random(id, 3);
        EXPECT_EQ(t, spawn_random(id, 3));
        EXPECT_GE(t, 0.0f);
        EXPECT_LT(t, 1.0f);
    }
}

TEST(Lights, ParticleColourAndFixedColour) {
    RenderDesc look;
    look.color.base = {0.3f, 0.6f, 0.9f};
    look.light.mode = LightMode::per_particle;
    look.light.intensity = 2.0f;
    look.light.color_source = LightColor::particle;
    EXPECT_EQ(gather(row(3), look).lights[2].color, (vec3{0.6f, 1.2f, 1.8f}));
    look.light.color_source = LightColor::fixed;
    EXPECT_EQ(gather(row(3), look).lights[2].color, look.light.color * 2.0f);
}

TEST(Lights, RangeIsWhereTheLightFallsToTheCutoff) {
    const Attenuation a{1.0f, 0.5f, 2.0f};
    const vec3 color{0.5f, 3.0f, 1.0f};
    const float range = light_range(color, a);
    const auto at = [&](float d) { return 3.0f / (a.constant + a.linear * d + a.quadratic * d * d); };
    EXPECT_NEAR(at(range), kLightCutoff, 1e-6f);
    EXPECT_GT(at(0.99f * range), kLightCutoff);
    EXPECT_NEAR(light_range(color, {1.0f, 2.0f, 0.0f}), (3.0f / kLightCutoff - 1.0f) / 2.0f, 1e-2f);
    EXPECT_TRUE(std::isinf(light_range(color, {1.0f, 0.0f, 0.0f})));
    EXPECT_EQ(light_range(vec3{0.0f}, a), 0.0f);
    EXPECT_EQ(light_range(vec3{0.001f}, a), 0.0f);  // never brighter than the cutoff

    // Each gathered light carries its range.
    RenderDesc look;
    look.light.mode = LightMode::unique;
    look.light.attenuation = a;
    look.light.color = color;
    EXPECT_EQ(gather(row(1), look).lights[0].range, range);
}

TEST(Lights, TheFrameBudgetDropsTheRest) {
    RenderDesc look;
    look.light.mode = LightMode::unique;
    LightList lights;
    const Particles p = row(static_cast<int>(kMaxLights) - 10);
    gather_lights(lights, EmitterDraw{p.view(), &look}, look);
    gather_lights(lights, EmitterDraw{p.view(), &look}, look);
    EXPECT_EQ(lights.count(), kMaxLights);
    EXPECT_EQ(lights.dropped, kMaxLights - 20);
    EXPECT_EQ(lights.lights.capacity(), kMaxLights);  // reserved once: gathering never allocates
}

// The tiles a light is binned into (tile x, y of the bottom-left first).
std::vector<std::pair<int, int>> tiles_holding(const LightTiles& bins, std::int32_t light) {
    std::vector<std::pair<int, int>> out;
    for (int y = 0; y < bins.rows; ++y) {
        for (int x = 0; x < bins.columns; ++x) {
            const std::size_t t = static_cast<std::size_t>(y * bins.columns + x);
            for (std::int32_t k = 0; k < bins.ranges[2 * t + 1]; ++k) {
                if (bins.indices[static_cast<std::size_t>(bins.ranges[2 * t] + k)] == light) out.push_back({x, y});
            }
        }
    }
    return out;
}

TEST(Lights, BinsHoldEachLightWhereItsRangeCanReach) {
    const OrbitCamera camera = test::empty_view().camera;  // looking at the origin from +z, 5 m away
    const FrameView frame = FrameView::of(camera, 128, 128);
    LightDesc desc;
    desc.attenuation = {1.0f, 0.0f, 1.0f};
    LightList lights;
    lights.add({0.0f, 0.0f, 0.0f}, vec3{0.005f}, desc);   // range 0.53 m, at the centre
    lights.add({100.0f, 0.0f, 0.0f}, vec3{0.01f}, desc);  // far off to the side
    lights.add({0.0f, 0.0f, 10.0f}, vec3{0.01f}, desc);   // behind the eye, its sphere too
    desc.attenuation = {1.0f, 0.0f, 0.0f};
    lights.add({0.0f, 0.0f, 0.0f}, vec3{0.01f}, desc);  // never falls off
    LightTiles bins;
    bins.build(lights, frame.view_proj, 128, 128);
    ASSERT_TRUE(bins.binned);
    EXPECT_EQ(bins.columns, 8);
    EXPECT_EQ(bins.rows, 8);

    const auto centre = tiles_holding(bins, 0);
    EXPECT_FALSE(centre.empty());
    EXPECT_LT(centre.size(), 64u);  // not the whole screen
    // Every pixel its sphere covers lies in one of its tiles: the centre and a point at its range.
    for (vec3 p : {vec3{0.0f}, vec3{0.5f, 0.0f, 0.0f}, vec3{0.0f, -0.5f, 0.0f}, vec3{-0.3f, 0.3f, 0.3f}}) {
        const vec3 pixel = project_to_pixel(camera, p, 128, 128);
        // project_to_pixel counts rows from the top; tiles from the bottom as gl_FragCoord does.
        const std::pair<int, int> tile{static_cast<int>(pixel.x) / kLightTileSize,
                                       (127 - static_cast<int>(pixel.y)) / kLightTileSize};
        EXPECT_NE(std::find(centre.begin(), centre.end(), tile), centre.end()) << p.x << ", " << p.y;
    }
    EXPECT_TRUE(tiles_holding(bins, 1).empty());
    EXPECT_TRUE(tiles_holding(bins, 2).empty());
    EXPECT_EQ(tiles_holding(bins, 3).size(), 64u);
}

}  // namespace
}  // namespace mote::render
