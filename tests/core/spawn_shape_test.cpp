// Spawn shapes: every sample inside its shape, spread over it uniformly.

#include "spawn_shape.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "mote/mote.hpp"

#include "random.hpp"

namespace mote {
namespace {

std::vector<vec3> samples(const SpawnShape& shape, int n = 20000) {
    std::vector<vec3> out;
    for (int i = 0; i < n; ++i) {
        out.push_back(detail::sample_spawn_shape(shape, detail::random_unit(1, i, detail::RandomStream::shape_a),
                                                 detail::random_unit(1, i, detail::RandomStream::shape_b),
                                                 detail::random_unit(1, i, detail::RandomStream::shape_c)));
    }
    return out;
}

double fraction(const std::vector<vec3>& points, auto&& predicate) {
    double count = 0;
    for (const vec3& p : points) count += predicate(p) ? 1 : 0;
    return count / double(points.size());
}

TEST(SpawnShape, PointIsItsPosition) {
    SpawnShape s;
    s.position = {1, 2, 3};
    for (const vec3& p : samples(s, 10)) EXPECT_EQ(p, s.position);
}

TEST(SpawnShape, CircleIsAUniformDiscFacingItsNormal) {
    SpawnShape s;
    s.type = ShapeType::circle;
    s.radius = 2.0f;
    s.normal = {1, 1, 0};
    s.position = {0, 1, 0};
    const vec3 n = glm::normalize(s.normal);
    const auto points = samples(s);
    for (const vec3& p : points) {
        EXPECT_NEAR(glm::dot(p - s.position, n), 0.0f, 1e-5f);
        EXPECT_LE(glm::distance(p, s.position), 2.0f + 1e-5f);
    }
    // Half the area lies within radius / sqrt(2).
    EXPECT_NEAR(fraction(points, [&](vec3 p) { return glm::distance(p, s.position) < 2.0f / std::sqrt(2.0f); }), 0.5,
                0.02);
}

TEST(SpawnShape, RingIsABandAroundTheCircle) {
    SpawnShape s;
    s.type = ShapeType::ring;
    s.radius = 3.0f;
    s.ring_width = 0.5f;
    for (const vec3& p : samples(s)) {
        EXPECT_NEAR(p.y, 0.0f, 1e-6f);
        const float r = glm::length(p);
        EXPECT_GE(r, 2.75f - 1e-5f);
        EXPECT_LE(r, 3.25f + 1e-5f);
    }
}

TEST(SpawnShape, SphereFillsItsVolumeUniformly) {
    SpawnShape s;
    s.type = ShapeType::sphere;
    s.radius = 1.0f;
    const auto points = samples(s);
    for (const vec3& p : points) EXPECT_LE(glm::length(p), 1.0f + 1e-5f);
    // One eighth of the volume lies within half the radius; octants are even.
    EXPECT_NEAR(fraction(points, [](vec3 p) { return glm::length(p) < 0.5f; }), 0.125, 0.01);
    EXPECT_NEAR(fraction(points, [](vec3 p) { return p.x > 0 && p.y > 0 && p.z > 0; }), 0.125, 0.01);
}

TEST(SpawnShape, HollowSphereIsAShell) {
    SpawnShape s;
    s.type = ShapeType::hollow_sphere;
    s.radius = 2.0f;
    s.thickness = 0.25f;
    for (const vec3& p : samples(s)) {
        EXPECT_GE(glm::length(p), 1.75f - 1e-5f);
        EXPECT_LE(glm::length(p), 2.0f + 1e-5f);
    }
}

TEST(SpawnShape, BoxIsOrientedAndFilled) {
    SpawnShape s;
    s.type = ShapeType::box;
    s.box_size = {4, 2, 1};
    s.orientation = glm::angleAxis(0.6f, glm::normalize(vec3{0, 1, 1}));
    s.position = {5, 0, 0};
    const auto points = samples(s);
    for (const vec3& p : points) {
        const vec3 local = glm::inverse(s.orientation) * (p - s.position);
        EXPECT_LE(std::abs(local.x), 2.0f + 1e-4f);
        EXPECT_LE(std::abs(local.y), 1.0f + 1e-4f);
        EXPECT_LE(std::abs(local.z), 0.5f + 1e-4f);
    }
    EXPECT_NEAR(fraction(points, [&](vec3 p) { return (glm::inverse(s.orientation) * (p - s.position)).x > 1.0f; }),
                0.25, 0.015);
}

TEST(SpawnShape, YawPitchRoundTrip) {
    for (vec3 n : {vec3{0, 0, 1}, vec3{1, 1, 0}, vec3{-0.3f, -0.2f, 0.9f}, vec3{0.1f, 1, -0.1f}}) {
        const YawPitch a = yaw_pitch_from_plane_normal(n);
        const vec3 back = plane_normal_from_yaw_pitch(a.yaw, a.pitch);
        EXPECT_NEAR(glm::distance(back, glm::normalize(n)), 0.0f, 1e-5f);
    }
    EXPECT_NEAR(plane_normal_from_yaw_pitch(0.0f, 0.0f).y, 1.0f, 1e-6f);  // pitch 0 is a floor
}

}  // namespace
}  // namespace mote
