// Sand poured from a point onto a floor piles into a cone whose slope, the
// angle of repose, grows with the friction coefficient; without friction it
// spreads flat. The default material's angle is the one docs/physics.md
// ("Friction") documents, within 20%.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mote {
namespace {

constexpr float kR = 0.05f;
constexpr float kDegrees = 180.0f / std::numbers::pi_v<float>;
/// docs/physics.md, "Friction": the default material's angle of repose.
constexpr float kDocumentedAngle = 36.0f;

struct Pile {
    float angle = 0.0f;   // of the flank, from the horizontal (unit: degrees)
    float height = 0.0f;  // of the top particle's centre above the floor
    std::size_t particles = 0;
};

// The top of each ring of width 2r around the pile's axis, and the least-
// squares slope of the flank: the rings whose top lies between a quarter and
// three quarters of the height (the tip and the toe are rounded).
Pile measure(const ParticleView& p) {
    Pile pile;
    pile.particles = p.size();
    std::vector<float> top;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const vec3 x = p.position(i);
        const auto ring = static_cast<std::size_t>(std::hypot(x.x, x.z) / (2.0f * kR));
        if (ring >= top.size()) top.resize(ring + 1, 0.0f);
        top[ring] = std::max(top[ring], x.y);
        pile.height = std::max(pile.height, x.y);
    }
    double n = 0, sr = 0, sh = 0, srr = 0, srh = 0;
    for (std::size_t k = 0; k < top.size(); ++k) {
        if (!(top[k] > 0.25f * pile.height && top[k] < 0.75f * pile.height)) continue;
        const double r = (double(k) + 0.5) * 2.0 * kR, h = top[k];
        n += 1, sr += r, sh += h, srr += r * r, srh += r * h;
    }
    if (n >= 3 && pile.height > 4.0f * kR) {
        const double slope = (n * srh - sr * sh) / (n * srr - sr * sr);
        pile.angle = static_cast<float>(std::atan(-slope)) * kDegrees;
    }
    return pile;
}

// 1500 grains of r = 5 cm poured at 300 a second from a disc of r = 25 cm,
// 1 m up, onto a floor (a world plane of the default material), then left
// 3 s to settle.
Pile pour(float static_friction, float dynamic_friction) {
    EmitterDesc d = test::quiet_desc();
    d.spawning.mode = SpawnMode::flow;
    d.spawning.rate = 300.0f;
    d.spawning.max_particles = 1500;
    d.playback.duration = 5.0f;
    // A stream falling at 4 m/s from a disc: grains born 6.7 cm apart, few of
    // them into each other.
    d.instantiation.shape.type = ShapeType::circle;
    d.instantiation.shape.position = vec3{0.0f, 1.0f, 0.0f};
    d.instantiation.shape.radius = 0.25f;
    d.instantiation.velocity.mode = InitialVelocity::Mode::fixed;
    d.instantiation.velocity.fixed = vec3{0.0f, -4.0f, 0.0f};
    d.physics.forces.mode = ForceMode::gravity;
    d.physics.collider.type = ColliderType::sphere;
    d.physics.collider.radius = FloatValue::fixed(kR);
    d.physics.collider.restitution = FloatValue::fixed(0.1f);
    d.physics.collider.inter_collisions = true;
    d.physics.collider.static_friction = static_friction;
    d.physics.collider.dynamic_friction = dynamic_friction;
    World world;
    ColliderDesc floor;
    floor.shape = ColliderShape::plane;
    floor.static_friction = static_friction > 0.0f ? ColliderDesc{}.static_friction : 0.0f;
    floor.dynamic_friction = static_friction > 0.0f ? ColliderDesc{}.dynamic_friction : 0.0f;
    world.create_collider(floor);
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    test::run(world, 8 * 60, 1.0f / 60.0f);
    EXPECT_TRUE(test::all_finite(world.particles(id)));
    return measure(world.particles(id));
}

TEST(SandCone, TheDefaultMaterialPilesAtItsDocumentedAngle) {
    const Collider defaults;
    const Pile pile = pour(defaults.static_friction, defaults.dynamic_friction);
    EXPECT_EQ(pile.particles, 1500u);
    EXPECT_NEAR(pile.angle, kDocumentedAngle, 0.2f * kDocumentedAngle) << "height " << pile.height << " m";
}

TEST(SandCone, TheAngleGrowsWithFriction) {
    const Pile low = pour(0.2f, 0.15f), high = pour(1.0f, 0.9f);
    EXPECT_GT(low.angle, 3.0f);
    EXPECT_GT(high.angle, low.angle + 5.0f) << "mu 0.2: " << low.angle << " degrees, mu 1: " << high.angle;
}

TEST(SandCone, WithoutFrictionItSpreadsFlat) {
    const Pile pile = pour(0.0f, 0.0f);
    EXPECT_LT(pile.height, 4.0f * kR) << "a frictionless pile stands " << pile.height << " m high";
    EXPECT_LT(pile.angle, 5.0f);
}

}  // namespace
}  // namespace mote
