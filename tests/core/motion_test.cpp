// Forces and integration: projectile motion against the analytic solution.

#include <cmath>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mote {
namespace {

struct Shot {
    vec3 position;
    vec3 velocity;
};

Shot fire(float dt, int steps, ForceMode forces = ForceMode::gravity, vec3 wind = vec3{0.0f}) {
    WorldDesc w;
    w.update_mode = UpdateMode::fixed_time_step;
    w.fixed_dt = dt;
    w.max_substeps = 1;
    World world(w);
    EmitterDesc d = test::quiet_desc();
    d.spawning.count = 1;
    d.instantiation.velocity.mode = InitialVelocity::Mode::fixed;
    d.instantiation.velocity.fixed = {3.0f, 10.0f, -1.0f};
    d.physics.forces.mode = forces;
    d.physics.forces.wind = wind;
    const EmitterId id = world.create_emitter(std::make_shared<EmitterDesc>(d));
    world.play(id);
    for (int i = 0; i < steps; ++i) world.step(dt);
    const ParticleView p = world.particles(id);
    return {p.position(0), p.velocity(0)};
}

TEST(Motion, ProjectileMatchesTheAnalyticSolutionWithinTheIntegratorError) {
    const float g = 9.81f;
    const float dt = 1.0f / 256.0f;
    const int steps = 256;  // t = 1 s
    const double t = 1.0;
    const Shot s = fire(dt, steps);
    // Exact motion: y = v0 t - g t^2 / 2. Semi-implicit Euler lands lower by
    // g dt t / 2 (each step moves with the already-updated velocity).
    const double exact_y = 10.0 * t - 0.5 * g * t * t;
    const double integrator_error = 0.5 * g * dt * t;
    EXPECT_NEAR(s.position.y, exact_y - integrator_error, 1e-4);
    EXPECT_NEAR(s.position.x, 3.0 * t, 1e-4);
    EXPECT_NEAR(s.position.z, -1.0 * t, 1e-4);
    EXPECT_NEAR(s.velocity.y, 10.0 - g * t, 1e-4);  // velocities are exact for constant forces
}

TEST(Motion, ErrorHalvesWhenTheStepHalves) {
    const double exact_y = 10.0 - 0.5 * 9.81;
    const double coarse = std::abs(fire(1.0f / 64.0f, 64).position.y - exact_y);
    const double fine = std::abs(fire(1.0f / 128.0f, 128).position.y - exact_y);
    EXPECT_NEAR(coarse / fine, 2.0, 0.01);  // first order
}

TEST(Motion, WindAddsToGravity) {
    const Shot s = fire(1.0f / 256.0f, 256, ForceMode::gravity_and_wind, {2.0f, 0.0f, 0.0f});
    EXPECT_NEAR(s.velocity.x, 3.0 + 2.0, 1e-4);
    EXPECT_NEAR(s.velocity.y, 10.0 - 9.81, 1e-4);
    const Shot wind_only = fire(1.0f / 256.0f, 256, ForceMode::wind, {2.0f, 0.0f, 0.0f});
    EXPECT_NEAR(wind_only.velocity.y, 10.0, 1e-5);
    const Shot none = fire(1.0f / 256.0f, 256, ForceMode::none, {2.0f, 0.0f, 0.0f});
    EXPECT_NEAR(none.velocity.x, 3.0, 1e-6);
    EXPECT_NEAR(none.position.y, 10.0, 1e-4);
}

}  // namespace
}  // namespace mote
