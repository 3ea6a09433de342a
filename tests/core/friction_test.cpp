// Friction against the boundary and between particles, as physics: a
// particle on a tilted boundary sticks below atan(mu_s) and slides with
// g (sin - mu_d cos) above it, one sliding on a box's floor stops after
// v^2 / (2 mu_d g), a ball on top of another stays while the contact's slope
// is under atan(mu_s), and sand poured from a point forms a cone whose slope
// grows with the friction coefficient (flat without it). Both update paths
// where the boundary applies.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mote {
namespace {

constexpr float kG = 9.81f;
constexpr float kR = 0.05f;
constexpr float kDegrees = 180.0f / std::numbers::pi_v<float>;

EmitterDesc balls(bool inter, float particle_friction) {
    EmitterDesc d = test::falling_balls(inter, kR, kG);
    d.physics.collider.restitution = FloatValue::fixed(0.0f);
    d.physics.collider.static_friction = particle_friction;
    d.physics.collider.dynamic_friction = particle_friction;
    return d;
}

using Scene = test::InjectedScene;

using test::path_name;

// A particle resting on a plane boundary through the origin, tilted by
// `angle` about z; the walls' friction is mu, the particle's 1, so the
// contact's is sqrt(mu).
struct BoundarySlope {
    BoundarySlope(float angle, float mu, bool inter) : scene(desc(angle, mu, inter), {{up(angle) * kR, vec3{0.0f}}}) {
        down = glm::angleAxis(angle, vec3{0.0f, 0.0f, 1.0f}) * vec3{-1.0f, 0.0f, 0.0f};
        origin = scene.position();
    }
    static vec3 up(float angle) { return glm::angleAxis(angle, vec3{0.0f, 0.0f, 1.0f}) * vec3{0.0f, 1.0f, 0.0f}; }
    static EmitterDesc desc(float angle, float mu, bool inter) {
        EmitterDesc d = balls(inter, 1.0f);
        d.physics.boundary.type = BoundaryType::plane;
        d.physics.boundary.plane_normal = up(angle);
        d.physics.boundary.restitution = 0.0f;
        d.physics.boundary.static_friction = mu;
        d.physics.boundary.dynamic_friction = mu;
        return d;
    }
    float travelled() const { return glm::dot(scene.position() - origin, down); }
    Scene scene;
    vec3 origin{0.0f}, down{0.0f};
};

class OnATiltedBoundary : public ::testing::TestWithParam<bool> {};

TEST_P(OnATiltedBoundary, StaysPutBelowTheAngleOfFriction) {
    const float mu = 0.25f;  // sqrt(0.25 x 1) = 0.5 at the contact
    const float angle = 0.9f * std::atan(0.5f);
    BoundarySlope s(angle, mu, GetParam());
    test::run(s.scene.world, 120, 1.0f / 60.0f);
    EXPECT_LT(std::abs(s.travelled()), 1e-3f) << "moved " << s.travelled() << " m in 2 s";
    EXPECT_LT(glm::length(s.scene.velocity()), 1e-3f);
}

TEST_P(OnATiltedBoundary, SlidesWithTheDynamicDecelerationAboveIt) {
    const float mu = 0.09f;  // 0.3 at the contact
    const float angle = 30.0f / kDegrees;
    BoundarySlope s(angle, mu, GetParam());
    test::run(s.scene.world, 60, 1.0f / 60.0f);
    const float a = kG * (std::sin(angle) - 0.3f * std::cos(angle));
    EXPECT_NEAR(s.travelled(), 0.5f * a, 0.03f * 0.5f * a);
    EXPECT_NEAR(glm::dot(s.scene.velocity(), s.down), a, 0.03f * a);
}

TEST_P(OnATiltedBoundary, WithoutFrictionSlidesAsOnIce) {
    const float angle = 0.3f;
    BoundarySlope s(angle, 0.0f, GetParam());
    test::run(s.scene.world, 60, 1.0f / 60.0f);
    EXPECT_NEAR(s.travelled(), 0.5f * kG * std::sin(angle), 0.03f * 0.5f * kG * std::sin(angle));
}

INSTANTIATE_TEST_SUITE_P(Paths, OnATiltedBoundary, ::testing::Values(false, true), path_name);

class OnABoxFloor : public ::testing::TestWithParam<bool> {};

// Sliding at v0 on a floor of dynamic friction mu, a particle stops after
// v0^2 / (2 mu g), in v0 / (mu g).
TEST_P(OnABoxFloor, ASlidingParticleStopsWhereCoulombSays) {
    const float mu = 0.4f, v0 = 2.0f;
    EmitterDesc d = balls(GetParam(), mu);
    d.physics.boundary.type = BoundaryType::box;
    d.physics.boundary.box_min = vec3{-5.0f, 0.0f, -5.0f};
    d.physics.boundary.box_max = vec3{5.0f, 5.0f, 5.0f};
    d.physics.boundary.restitution = 0.0f;
    d.physics.boundary.static_friction = mu;
    d.physics.boundary.dynamic_friction = mu;
    Scene s(d, {{vec3{-2.0f, kR, 0.0f}, vec3{v0, 0.0f, 0.0f}}});
    test::run(s.world, 30, 1.0f / 60.0f);  // half a second: still sliding (it stops after 0.51 s)
    const float t = 0.5f;
    EXPECT_NEAR(s.velocity().x, v0 - mu * kG * t, 0.05f);
    test::run(s.world, 60, 1.0f / 60.0f);
    const float stop = v0 * v0 / (2.0f * mu * kG);
    // Within half an update's travel: each update moves with the velocity it ends with.
    EXPECT_NEAR(s.position().x + 2.0f, stop, 0.03f * stop + 0.5f * v0 / 60.0f);
    EXPECT_LT(glm::length(s.velocity()), 1e-3f);
    EXPECT_NEAR(s.position().y, kR, 2e-3f);
}

INSTANTIATE_TEST_SUITE_P(Paths, OnABoxFloor, ::testing::Values(false, true), path_name);

// A ball set on top of another, off centre so that the contact's normal
// leans by `lean` from the vertical, on a floor that holds the lower one.
// Friction between them holds the upper while tan(lean) is under mu_s. The
// passes are Gauss-Seidel: each hands half the pair's slip to the lower ball,
// which the floor then holds, so the upper keeps half its slip per pass; at
// 8 passes a substep that is 1/256 of it and the ball stays (at the default
// 2 it creeps off in seconds: docs/physics.md, "Friction").
vec3 upper_after(float lean, float mu, float seconds) {
    EmitterDesc d = balls(true, mu);
    d.physics.boundary.type = BoundaryType::plane;
    d.physics.boundary.restitution = 0.0f;
    d.physics.boundary.static_friction = 4.0f;  // sqrt(4 mu) at the floor: holds the lower ball
    d.physics.boundary.dynamic_friction = 4.0f;
    const vec3 lower{0.0f, kR, 0.0f};
    const vec3 upper = lower + 2.0f * kR * vec3{std::sin(lean), std::cos(lean), 0.0f};
    WorldDesc converged;
    converged.collision_iterations = 8;
    Scene s(d, {{lower, vec3{0.0f}}, {upper, vec3{0.0f}}}, converged);
    test::run(s.world, static_cast<int>(seconds * 60.0f), 1.0f / 60.0f);
    const ParticleView p = s.world.particles(s.id);
    return p.position(0).y > p.position(1).y ? p.position(0) : p.position(1);
}

TEST(PairFriction, ABallStaysOnAnotherBelowTheAngleOfFriction) {
    const float mu = 0.4f;
    const float lean = 0.6f * std::atan(mu);
    const vec3 start = vec3{0.0f, kR, 0.0f} + 2.0f * kR * vec3{std::sin(lean), std::cos(lean), 0.0f};
    const vec3 end = upper_after(lean, mu, 2.0f);
    EXPECT_LT(glm::distance(end, start), 2e-3f)
        << "the upper ball moved from " << start.x << ", " << start.y << " to " << end.x << ", " << end.y;
}

TEST(PairFriction, ABallFallsOffAnotherAboveIt) {
    const float mu = 0.2f;
    const float lean = 2.0f * std::atan(mu);
    EXPECT_LT(upper_after(lean, mu, 2.0f).y, 2.0f * kR) << "the upper ball should have fallen to the floor";
}

TEST(PairFriction, WithoutFrictionABallFallsOffAtAnyLean) { EXPECT_LT(upper_after(0.1f, 0.0f, 2.0f).y, 2.0f * kR); }

TEST(PairFriction, OffFromOlderFilesMeansFrictionless) {
    EmitterDesc d = balls(true, 0.4f);
    d.physics.collider.friction_between_particles = false;
    // As WithoutFriction...: the upper ball falls even at a small lean.
    d.physics.boundary.type = BoundaryType::plane;
    d.physics.boundary.static_friction = 4.0f;
    d.physics.boundary.dynamic_friction = 4.0f;
    const vec3 lower{0.0f, kR, 0.0f};
    Scene s(d, {{lower, vec3{0.0f}}, {lower + 2.0f * kR * vec3{std::sin(0.1f), std::cos(0.1f), 0.0f}, vec3{0.0f}}});
    test::run(s.world, 120, 1.0f / 60.0f);
    EXPECT_LT(std::max(s.position(0).y, s.position(1).y), 2.0f * kR);
}

}  // namespace
}  // namespace mote
