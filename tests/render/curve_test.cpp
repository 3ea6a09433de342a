// Keyed curves: the evaluation the editor and the renderer share, and the
// folded keys the particle shader receives agreeing with it.

#include "mote/render/curve.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "look_keys.hpp"

namespace mote::render {
namespace {

TEST(Curve, EmptyIsOne) {
    EXPECT_EQ(evaluate(Curve{}, 0.3f), 1.0f);
    EXPECT_EQ(evaluate(Gradient{}, 0.3f), vec3{1.0f});
}

TEST(Curve, OneKeyIsConstant) {
    const Curve c{{{0.5f, 2.0f}}};
    EXPECT_EQ(evaluate(c, 0.0f), 2.0f);
    EXPECT_EQ(evaluate(c, 1.0f), 2.0f);
}

TEST(Curve, LinearBetweenKeysAndHeldOutside) {
    const Curve c{{{0.2f, 0.0f}, {0.6f, 1.0f}, {1.0f, 0.5f}}};
    EXPECT_EQ(evaluate(c, -1.0f), 0.0f);
    EXPECT_EQ(evaluate(c, 0.2f), 0.0f);
    EXPECT_FLOAT_EQ(evaluate(c, 0.4f), 0.5f);
    EXPECT_EQ(evaluate(c, 0.6f), 1.0f);
    EXPECT_FLOAT_EQ(evaluate(c, 0.8f), 0.75f);
    EXPECT_EQ(evaluate(c, 1.0f), 0.5f);
    EXPECT_EQ(evaluate(c, 7.0f), 0.5f);
}

TEST(Curve, TwoKeysAtOneTimeMakeAStepWhereTheLaterWins) {
    const Curve c{{{0.0f, 0.0f}, {0.5f, 0.0f}, {0.5f, 1.0f}, {1.0f, 1.0f}}};
    EXPECT_EQ(evaluate(c, 0.4999f), 0.0f);
    EXPECT_EQ(evaluate(c, 0.5f), 1.0f);
    EXPECT_EQ(evaluate(c, 0.75f), 1.0f);
}

TEST(Curve, NanGivesTheFirstKey) {
    const Curve c{{{0.0f, 3.0f}, {1.0f, 4.0f}}};
    EXPECT_EQ(evaluate(c, std::numeric_limits<float>::quiet_NaN()), 3.0f);
}

TEST(Gradient, BlendsColours) {
    const Gradient g{{{0.0f, {1.0f, 0.0f, 0.0f}}, {1.0f, {0.0f, 0.0f, 1.0f}}}};
    const vec3 mid = evaluate(g, 0.25f);
    EXPECT_FLOAT_EQ(mid.x, 0.75f);
    EXPECT_FLOAT_EQ(mid.y, 0.0f);
    EXPECT_FLOAT_EQ(mid.z, 0.25f);
}

// The shader's keys come from detail::look_keys; their walk must give the
// curve's own values at every t, so the GPU draws what the editor shows.
TEST(LookKeys, AgreeWithTheCurvesTheyComeFrom) {
    RenderDesc look;
    look.color.driver = Driver::lifetime;
    look.color.source = ColorSource::gradient;
    look.color.gradient = {{{0.0f, {1.0f, 1.0f, 0.2f}},
                            {0.3f, {1.0f, 0.4f, 0.0f}},
                            {0.3f, {0.2f, 0.2f, 0.2f}},
                            {1.0f, {0.0f, 0.0f, 0.0f}}}};
    look.opacity.driver = Driver::lifetime;
    look.opacity.base = 0.8f;
    look.opacity.curve = {{{0.0f, 0.0f}, {0.1f, 1.0f}, {1.0f, 0.0f}}};
    look.size.over_lifetime = {{{0.0f, 0.5f}, {1.0f, 2.0f}}};
    const detail::LookKeys keys = detail::look_keys(look);
    for (int i = -5; i <= 105; ++i) {
        const float t = static_cast<float>(i) / 100.0f;
        EXPECT_EQ(detail::evaluate(keys.color, t), evaluate(look.color.gradient, t)) << t;
        // The base is folded into the keys, so the two round apart by an ulp or so.
        EXPECT_NEAR(detail::evaluate(keys.opacity, t), 0.8f * evaluate(look.opacity.curve, t), 1e-6f) << t;
        EXPECT_EQ(detail::evaluate(keys.size, t), evaluate(look.size.over_lifetime, t)) << t;
    }
}

TEST(LookKeys, FoldBaseColourCurveAndInversion) {
    RenderDesc look;
    look.color.driver = Driver::speed;
    look.color.source = ColorSource::curve;
    look.color.base = {1.0f, 0.5f, 0.25f};
    look.color.curve = {{{0.0f, 0.0f}, {1.0f, 2.0f}}};
    look.opacity.driver = Driver::distance;
    look.opacity.curve = {{{0.0f, 1.0f}, {1.0f, 0.0f}}};
    look.opacity.invert = true;
    const detail::LookKeys keys = detail::look_keys(look);
    const vec3 c = detail::evaluate(keys.color, 0.5f);
    EXPECT_FLOAT_EQ(c.x, 1.0f);
    EXPECT_FLOAT_EQ(c.y, 0.5f);
    EXPECT_FLOAT_EQ(c.z, 0.25f);
    EXPECT_FLOAT_EQ(detail::evaluate(keys.opacity, 0.0f), 0.0f);  // inverted: fades in
    EXPECT_FLOAT_EQ(detail::evaluate(keys.opacity, 1.0f), 1.0f);
}

TEST(LookKeys, ConstantDriversUseTheBase) {
    RenderDesc look;
    look.color.base = {0.1f, 0.2f, 0.3f};
    look.opacity.base = 0.4f;
    look.opacity.curve = {{{0.0f, 0.0f}}};  // ignored: driver constant
    const detail::LookKeys keys = detail::look_keys(look);
    EXPECT_EQ(keys.color.count, 1);
    EXPECT_EQ(detail::evaluate(keys.color, 0.7f), look.color.base);
    EXPECT_FLOAT_EQ(detail::evaluate(keys.opacity, 0.7f), 0.4f);
    EXPECT_EQ(keys.size.count, 0);
}

}  // namespace
}  // namespace mote::render
