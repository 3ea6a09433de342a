// moving_parent.scene.json: three emitters on one parent circling the
// origin: local particles go with it, global ones stay where they were born,
// and inherited-velocity sparks leave with the parent's speed.

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

class MovingParent : public ::testing::Test {
protected:
    void SetUp() override {
        run = SceneRun::load("moving_parent.scene.json");
        ASSERT_TRUE(run);
        for (const SceneEmitter& e : run->scene().emitters) {
            ASSERT_EQ(e.motion.type, ParentMotion::Type::circle) << e.name;
            ASSERT_EQ(e.motion, run->scene().emitters.front().motion) << "one parent for all";
        }
    }
    /// The parent at scene time t.
    MotionSample parent(double t) const {
        const SceneEmitter& e = run->scene().emitters.front();
        return evaluate_motion(e.motion, e.transform.position, e.velocity, t);
    }
    std::unique_ptr<SceneRun> run;
};

TEST_F(MovingParent, LocalParticlesFollowTheParent) {
    const EmitterDesc& d = *run->emitter("local orb").emitter;
    ASSERT_EQ(d.space.space, SimulationSpace::local);
    // However far the parent has gone, the orb stays within its spawn radius
    // plus what its slow particles travel in a lifetime.
    const float reach = d.instantiation.shape.radius + 0.35f * d.instantiation.lifetime.value;
    float travelled = 0.0f;
    const vec3 start = parent(0.0).position;
    while (run->frame() < 240) {
        run->step();
        const ParticleView p = run->particles("local orb");
        ASSERT_EQ(count_non_finite(p), 0u);
        const vec3 at = run->stats("local orb").parent_position;
        ASSERT_EQ(p.transform.position, at);
        for (std::size_t i = 0; i < p.size(); ++i) {
            ASSERT_LE(glm::length(p.world_position(i) - at), reach) << "frame " << run->frame();
        }
        if (run->frame() > 30) {
            ASSERT_LT(glm::length(mean_world_position(p) - at), 0.1f);
        }
        travelled = std::max(travelled, glm::length(at - start));
    }
    EXPECT_GT(travelled, 3.5f);  // the parent went round (radius 2)
}

TEST_F(MovingParent, GlobalParticlesStayWhereTheParentWasAtTheirBirth) {
    const EmitterDesc& d = *run->emitter("global trail").emitter;
    ASSERT_EQ(d.space.space, SimulationSpace::global);
    ASSERT_FALSE(d.space.inherit_velocity);
    float lag = 0.0f;
    while (run->frame() < 240) {
        run->step();
        const ParticleView p = run->particles("global trail");
        ASSERT_EQ(count_non_finite(p), 0u);
        for (std::size_t i = 0; i < p.size(); ++i) {
            // Born at the parent's place (scene and emitter clocks agree here) and left there.
            ASSERT_LT(glm::length(p.world_position(i) - parent(p.birth_time[i]).position), 1e-4f);
        }
        lag = glm::length(mean_world_position(p) - run->stats("global trail").parent_position);
    }
    EXPECT_GT(lag, 1.0f);  // the trail lies behind, along the circle
}

TEST_F(MovingParent, InheritedVelocityCarriesTheParentsSpeed) {
    const EmitterDesc& d = *run->emitter("inherited sparks").emitter;
    ASSERT_TRUE(d.space.inherit_velocity);
    ASSERT_EQ(d.space.inherit_factor, 1.0f);
    ASSERT_EQ(d.space.space, SimulationSpace::global);
    const Vec3Value& own = d.instantiation.velocity.per_axis;
    const vec3 gravity{0.0f, -d.physics.forces.gravity, 0.0f};
    std::uint64_t first_new = 0, checked = 0;
    double along = 0.0;
    while (run->frame() < 240) {
        const MotionSample at_birth = parent(run->time());
        run->step();
        const ParticleView p = run->particles("inherited sparks");
        ASSERT_EQ(count_non_finite(p), 0u);
        for (std::size_t i : spawned_since(p, first_new)) {
            // What the spark was given on top of the parent's velocity.
            const vec3 v = p.velocity(i) - gravity * run->dt() - at_birth.velocity;
            ASSERT_GE(v.x, own.x.lowest() - 1e-4f);
            ASSERT_LE(v.x, own.x.highest() + 1e-4f);
            ASSERT_GE(v.y, own.y.lowest() - 1e-4f);
            ASSERT_LE(v.y, own.y.highest() + 1e-4f);
            ASSERT_GE(v.z, own.z.lowest() - 1e-4f);
            ASSERT_LE(v.z, own.z.highest() + 1e-4f);
            along += glm::dot(p.velocity(i), glm::normalize(at_birth.velocity));
            ++checked;
        }
        first_new = run->stats("inherited sparks").total_spawned;
    }
    ASSERT_GT(checked, 500u);
    // On average a spark leaves at the parent's speed along its path (pi m/s here).
    const float speed = glm::length(parent(0.0).velocity);
    EXPECT_NEAR(along / static_cast<double>(checked), speed, 0.05 * speed);
}

}  // namespace
}  // namespace mote::scenes_test
