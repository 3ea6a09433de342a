#include "mote/render/camera.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace mote::render {
namespace {

TEST(OrbitCamera, EyeIsDistanceFromTargetOnTheYawPitchDirection) {
    OrbitCamera c;
    c.target = {1.0f, 2.0f, 3.0f};
    c.distance = 4.0f;
    c.yaw = 0.0f;
    c.pitch = 0.0f;
    const vec3 eye = eye_position(c);
    EXPECT_NEAR(eye.x, 1.0f, 1e-5f);
    EXPECT_NEAR(eye.y, 2.0f, 1e-5f);
    EXPECT_NEAR(eye.z, 7.0f, 1e-5f);  // yaw 0: on +z
    c.yaw = 1.5707964f;               // a quarter turn puts it on +x
    EXPECT_NEAR(eye_position(c).x, 5.0f, 1e-5f);
    c.pitch = 0.5f;
    EXPECT_NEAR(glm::length(eye_position(c) - c.target), 4.0f, 1e-5f);
    EXPECT_GT(eye_position(c).y, c.target.y);
}

TEST(OrbitCamera, TargetProjectsToTheCentreAndUpIsUp) {
    OrbitCamera c;
    const vec3 centre = project_to_pixel(c, c.target, 200, 100);
    EXPECT_NEAR(centre.x, 100.0f, 1e-3f);
    EXPECT_NEAR(centre.y, 50.0f, 1e-3f);
    EXPECT_GT(centre.z, 0.0f);
    EXPECT_LT(centre.z, 1.0f);
    const vec3 above = project_to_pixel(c, c.target + vec3{0.0f, 0.5f, 0.0f}, 200, 100);
    EXPECT_LT(above.y, centre.y);  // image rows go down
}

TEST(OrbitCamera, PointsBehindTheEyeAreOutsideTheDepthRange) {
    OrbitCamera c;
    const vec3 behind = eye_position(c) + (eye_position(c) - c.target);
    const float z = project_to_pixel(c, behind, 64, 64).z;
    EXPECT_TRUE(z < 0.0f || z > 1.0f);
}

}  // namespace
}  // namespace mote::render
