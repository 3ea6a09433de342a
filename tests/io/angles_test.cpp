#include "mote/io/angles.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "random_desc.hpp"

namespace mote::io {
namespace {

TEST(Angles, FollowGlmEulerConvention) {
    // q = qz * qy * qx: x applied first, about the fixed axes.
    const vec3 degrees{30.0f, -45.0f, 60.0f};
    const quat ours = quat_from_euler_degrees(degrees);
    const quat glms = glm::quat(glm::radians(degrees));
    EXPECT_NEAR(ours.w, glms.w, 1e-6f);
    EXPECT_NEAR(ours.x, glms.x, 1e-6f);
    EXPECT_NEAR(ours.y, glms.y, 1e-6f);
    EXPECT_NEAR(ours.z, glms.z, 1e-6f);
    const vec3 rotated = ours * vec3{1.0f, 0.0f, 0.0f};
    const quat by_hand = glm::angleAxis(glm::radians(60.0f), vec3{0, 0, 1}) *
                         glm::angleAxis(glm::radians(-45.0f), vec3{0, 1, 0}) *
                         glm::angleAxis(glm::radians(30.0f), vec3{1, 0, 0});
    const vec3 expected = by_hand * vec3{1.0f, 0.0f, 0.0f};
    EXPECT_NEAR(rotated.x, expected.x, 1e-6f);
    EXPECT_NEAR(rotated.y, expected.y, 1e-6f);
    EXPECT_NEAR(rotated.z, expected.z, 1e-6f);
}

TEST(Angles, ShortDecimalsComeBackAsTyped) {
    for (const vec3 typed :
         {vec3{0.0f}, vec3{30.0f, 45.0f, 0.0f}, vec3{-90.5f, 12.25f, 179.9f}, vec3{0.1f, 0.2f, 0.3f}}) {
        const vec3 back = euler_degrees_from_quat(quat_from_euler_degrees(typed));
        EXPECT_EQ(back, typed);
    }
}

TEST(Angles, EditorAnglesSurviveTheFileBitForBit) {
    testing::Random r(7);
    for (int k = 0; k < 20000; ++k) {
        const quat q = quat_from_euler_degrees({r.degrees(180.0f), r.degrees(89.0f), r.degrees(180.0f)});
        const quat back = quat_from_euler_degrees(euler_degrees_from_quat(q));
        ASSERT_TRUE(back == q || back == -q) << k;
    }
}

TEST(Angles, AnyUnitQuaternionComesBackAsTheSameRotation) {
    testing::Random r(11);
    for (int k = 0; k < 2000; ++k) {
        const quat q = glm::normalize(quat(r.unit() - 0.5f, r.unit() - 0.5f, r.unit() - 0.5f, r.unit() - 0.5f));
        const quat back = quat_from_euler_degrees(euler_degrees_from_quat(q));
        EXPECT_NEAR(std::abs(glm::dot(back, q)), 1.0f, 1e-6f) << k;
    }
}

TEST(Angles, GimbalLockKeepsTheRotation) {
    const quat q = quat_from_euler_degrees({10.0f, 90.0f, 20.0f});
    const quat back = quat_from_euler_degrees(euler_degrees_from_quat(q));
    EXPECT_NEAR(std::abs(glm::dot(back, q)), 1.0f, 1e-6f);
}

TEST(Angles, RadiansSurviveAsShortDegrees) {
    EXPECT_EQ(degrees_from_radians(radians_from_degrees(90.0f)), 90.0f);
    EXPECT_EQ(degrees_from_radians(radians_from_degrees(-12.5f)), -12.5f);
    EXPECT_EQ(degrees_from_radians(0.0f), 0.0f);
    testing::Random r(3);
    for (int k = 0; k < 20000; ++k) {
        const float radians = radians_from_degrees(r.degrees(720.0f));
        ASSERT_EQ(radians_from_degrees(degrees_from_radians(radians)), radians) << k;
    }
}

}  // namespace
}  // namespace mote::io
