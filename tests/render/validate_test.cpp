#include <algorithm>
#include <limits>

#include <gtest/gtest.h>

#include "mote/render/render_desc.hpp"
#include "mote/render/view_desc.hpp"

namespace mote::render {
namespace {

bool has_path(const std::vector<Problem>& problems, const std::string& path) {
    return std::any_of(problems.begin(), problems.end(), [&](const Problem& p) { return p.path == path; });
}

TEST(ValidateRenderDesc, DefaultsAreValid) {
    EXPECT_TRUE(validate(RenderDesc{}).empty());
    EXPECT_TRUE(validate(ViewDesc{}).empty());
}

TEST(ValidateRenderDesc, NamesTheFieldWithThePrefix) {
    RenderDesc d;
    d.size.scale = {0.1f, -1.0f, 0.1f};
    const std::vector<Problem> problems = validate(d, "emitters[0].render");
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].path, "emitters[0].render.size.scale");
    EXPECT_EQ(problems[0].message(), "emitters[0].render.size.scale: each must be > 0, got [0.1, -1, 0.1]");
}

TEST(ValidateRenderDesc, CurveKeysInOrderInRangeAndCapped) {
    RenderDesc d;
    d.opacity.driver = Driver::lifetime;
    d.opacity.curve = {{{0.0f, 1.0f}, {0.8f, 1.5f}, {0.5f, 0.0f}}};
    std::vector<Problem> problems = validate(d);
    EXPECT_TRUE(has_path(problems, "opacity.curve.keys[1].value"));
    EXPECT_TRUE(has_path(problems, "opacity.curve.keys[2].t"));

    d.opacity.curve.keys.assign(kMaxCurveKeys + 1, CurveKey{0.0f, 1.0f});
    problems = validate(d);
    EXPECT_TRUE(has_path(problems, "opacity.curve.keys"));
}

TEST(ValidateRenderDesc, OnlyTheChosenModesFieldsAreRanged) {
    RenderDesc d;
    d.color.gradient.keys = {{0.5f, {-1.0f, 0.0f, 0.0f}}};  // unused while the driver is constant
    d.orientation.direction = vec3{0.0f};                   // unused unless custom
    EXPECT_TRUE(validate(d).empty());
    d.color.driver = Driver::speed;
    d.orientation.mode = Orientation::custom;
    const std::vector<Problem> problems = validate(d);
    EXPECT_TRUE(has_path(problems, "color.gradient.keys[0].color"));
    EXPECT_TRUE(has_path(problems, "orientation.direction"));
}

TEST(ValidateRenderDesc, RangesLightsAndTextures) {
    RenderDesc d;
    d.color.driver = Driver::distance;
    d.color.range = {2.0f, 2.0f};
    d.light.mode = LightMode::per_particle;
    d.light.subsample = kMaxLights + 1;
    d.light.attenuation = {0.0f, 0.0f, 0.0f};
    d.texture.kind = TextureDesc::Kind::png;
    d.opacity.base = std::numeric_limits<float>::quiet_NaN();
    const std::vector<Problem> problems = validate(d);
    EXPECT_TRUE(has_path(problems, "color.range"));
    EXPECT_TRUE(has_path(problems, "light.subsample"));
    EXPECT_TRUE(has_path(problems, "light.attenuation"));
    EXPECT_TRUE(has_path(problems, "texture.path"));
    EXPECT_TRUE(has_path(problems, "opacity.base"));
}

TEST(ValidateRenderDesc, RangesTrailsOnlyInTheirModes) {
    RenderDesc d;
    d.trail.max_points = 1;
    d.trail.max_time = 0.0f;
    d.trail.min_distance = -1.0f;
    d.trail.width = 0.0f;
    d.trail.ribbon_max_gap = -1.0f;
    d.trail.width_over_trail = {{{0.0f, -1.0f}}};
    d.trail.opacity_over_trail = {{{0.0f, 2.0f}}};
    d.trail.color_over_trail = {{{0.0f, {-1.0f, 0.0f, 0.0f}}}};
    EXPECT_TRUE(validate(d).empty());  // mode none uses none of them

    d.trail.mode = TrailMode::trail;
    std::vector<Problem> problems = validate(d, "render");
    ASSERT_TRUE(has_path(problems, "render.trail.max_points"));
    EXPECT_TRUE(has_path(problems, "render.trail.max_time"));
    EXPECT_TRUE(has_path(problems, "render.trail.min_distance"));
    EXPECT_TRUE(has_path(problems, "render.trail.width"));
    EXPECT_TRUE(has_path(problems, "render.trail.width_over_trail.keys[0].value"));
    EXPECT_TRUE(has_path(problems, "render.trail.opacity_over_trail.keys[0].value"));
    EXPECT_TRUE(has_path(problems, "render.trail.color_over_trail.keys[0].color"));
    EXPECT_FALSE(has_path(problems, "render.trail.ribbon_max_gap"));  // ribbons only
    const auto max_points = std::find_if(problems.begin(), problems.end(),
                                         [](const Problem& p) { return p.path == "render.trail.max_points"; });
    EXPECT_EQ(max_points->message(), "render.trail.max_points: must be in [2, 256], got 1");

    d.trail.mode = TrailMode::ribbon;
    problems = validate(d);
    EXPECT_TRUE(has_path(problems, "trail.ribbon_max_gap"));
    EXPECT_TRUE(has_path(problems, "trail.width"));
    EXPECT_FALSE(has_path(problems, "trail.max_points"));  // trails only
    EXPECT_FALSE(has_path(problems, "trail.max_time"));

    d.trail = TrailDesc{};
    d.trail.mode = TrailMode::trail;
    d.trail.max_points = kMaxTrailPoints + 1;
    EXPECT_TRUE(has_path(validate(d), "trail.max_points"));
    d.trail.max_points = kMaxTrailPoints;
    EXPECT_TRUE(validate(d).empty());
}

TEST(ValidateRenderDesc, TheThesissLights) {
    RenderDesc d;
    d.light.mode = LightMode::per_particle;
    d.light.specular = -1.0f;
    d.light.shininess = 0.5f;
    d.light.color_source = LightColor::random;
    d.light.color_max = {1.0f, -0.5f, 0.0f};
    d.light.random_intensity = true;
    d.light.intensity = 2.0f;
    d.light.intensity_max = 1.0f;
    std::vector<Problem> problems = validate(d, "render");
    ASSERT_EQ(problems.size(), 4u);
    EXPECT_EQ(problems[0].message(), "render.light.specular: must be >= 0, got -1");
    EXPECT_EQ(problems[1].message(), "render.light.shininess: must be in [1, 4096], got 0.5");
    EXPECT_TRUE(has_path(problems, "render.light.color_max"));
    EXPECT_EQ(problems[3].message(), "render.light.intensity_max: must be >= intensity (2), got 1");
    // The random interval's fields belong to per_particle only; unique shares one colour.
    d.light.mode = LightMode::unique;
    d.light.specular = 0.0f;
    d.light.shininess = 8.0f;
    EXPECT_TRUE(validate(d).empty());
    d.light.subsample = kMaxLights;
    EXPECT_TRUE(validate(d).empty());
}

TEST(ValidateViewDesc, CameraAndDebugRanges) {
    ViewDesc v;
    v.camera.pitch = 1.6f;
    v.camera.far_plane = 0.01f;
    v.debug.grid_spacing = 0.001f;
    const std::vector<Problem> problems = validate(v, "view");
    EXPECT_TRUE(has_path(problems, "view.camera.pitch"));
    EXPECT_TRUE(has_path(problems, "view.camera.far_plane"));
    EXPECT_TRUE(has_path(problems, "view.debug.grid_half_size"));
}

}  // namespace
}  // namespace mote::render
