// Snapshots holding a state no run can produce: each is refused when read
// (what `mote validate` and `info` say) with the field's path under "state.",
// and resume() refuses it with the very same problems, so a resumed run never
// starts from something validation would refuse.

#include <functional>
#include <limits>

#include <gtest/gtest.h>

#include "mote/io/snapshot_file.hpp"

namespace mote::io {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// One sphere emitter whose lifetime, mass, radius and restitution are all
// random, so every optional column is stored; in a fixed-step world.
SceneDesc columns_scene() {
    auto d = std::make_shared<EmitterDesc>();
    d->spawning.rate = 600.0f;
    d->spawning.max_particles = 500;
    d->instantiation.lifetime = {Lifetime::Mode::random, 1.5f, 0.5f, 2.0f};
    d->instantiation.velocity.mode = InitialVelocity::Mode::per_axis;
    d->physics.collider.type = ColliderType::sphere;
    d->physics.collider.radius = FloatValue::random(0.02f, 0.05f);
    d->physics.collider.mass = FloatValue::random(1.0f, 2.0f);
    d->physics.collider.restitution = FloatValue::random(0.2f, 0.8f);
    SceneDesc scene;
    scene.world.update_mode = UpdateMode::fixed_time_step;
    scene.emitters = {{"a", {}, {}, {}, d, ""}};
    return scene;
}

// The snapshot of a run 0.25 s in: about 150 particles.
Snapshot snapshot_of_a_run() {
    const SceneDesc scene = columns_scene();
    BuiltWorld built = build_world(scene);
    built.world.play();
    for (int f = 0; f < 15; ++f) built.world.step(1.0f / 60.0f);
    return take_snapshot(scene, built.world, 0.25);
}

// Damages a good snapshot and expects `message` as the only problem, both
// from reading the file and from resume().
void expect_refused(const std::function<void(Snapshot&)>& damage, const std::string& message) {
    Snapshot snapshot = snapshot_of_a_run();
    ASSERT_GE(snapshot.state.emitters[0].particles.x.size(), 100u);
    damage(snapshot);
    const Loaded<Snapshot> read = decode_snapshot(encode_snapshot(snapshot), "s.bin");
    EXPECT_FALSE(read.ok());
    ASSERT_EQ(read.diagnostics.size(), 1u) << read.report();
    EXPECT_EQ(read.diagnostics[0].message(), "s.bin: " + message);
    const BuiltWorld resumed = resume(snapshot);
    ASSERT_EQ(resumed.problems.size(), 1u);
    EXPECT_EQ("s.bin: " + resumed.problems[0].message(), "s.bin: " + message);
    EXPECT_TRUE(resumed.ids.empty());
}

EmitterState& first(Snapshot& s) { return s.state.emitters[0]; }
ParticleState& particles(Snapshot& s) { return s.state.emitters[0].particles; }

TEST(SnapshotState, ARunsOwnSnapshotIsValidAndResumes) {
    const Snapshot snapshot = snapshot_of_a_run();
    EXPECT_TRUE(validate(snapshot).empty());
    const Loaded<Snapshot> read = decode_snapshot(encode_snapshot(snapshot), "s.bin");
    ASSERT_TRUE(read.ok()) << read.report();
    EXPECT_TRUE(resume(*read.value).problems.empty());
}

TEST(SnapshotState, OneStatePerSceneInstance) {
    expect_refused([](Snapshot& s) { s.state.emitters.push_back(s.state.emitters[0]); },
                   "state.emitters: must hold one state per scene instance (1), got 2 states");
    expect_refused([](Snapshot& s) { s.scene.emitters.push_back(s.scene.emitters[0]); },
                   "state.emitters: must hold one state per scene instance (2), got 1 states");
}

TEST(SnapshotState, OnePosePerSceneColliderOrNone) {
    expect_refused([](Snapshot& s) { s.state.colliders.resize(2); },
                   "state.colliders: must hold one pose per scene collider (0) or none, got 2 poses");
    expect_refused(
        [](Snapshot& s) {
            s.scene.colliders.push_back(SceneCollider{});
            s.state.colliders.resize(1);
            s.state.colliders[0].from.position.x = kInf;
        },
        "state.colliders[0].from.position: must be finite, got [inf, 0, 0]");
}

TEST(SnapshotState, TimesAreFiniteAndInRange) {
    expect_refused([](Snapshot& s) { first(s).clock = kNan; }, "state.emitters[0].clock: must be finite, got nan");
    expect_refused([](Snapshot& s) { first(s).clock = -kInf; }, "state.emitters[0].clock: must be finite, got -inf");
    expect_refused([](Snapshot& s) { s.state.accumulator = kNan; }, "state.accumulator: must be finite, got nan");
    expect_refused([](Snapshot& s) { s.state.accumulator = -0.5; },
                   "state.accumulator: must be in [0, 1000000000], got -0.5");
    expect_refused([](Snapshot& s) { s.time = kInf; }, "time: must be finite, got inf");
    // A negative scene time made a negative frame counter.
    expect_refused([](Snapshot& s) { s.time = -9.0; }, "time: must be in [0, 1000000000], got -9");
    expect_refused([](Snapshot& s) { s.time = 1e300; }, "time: must be in [0, 1000000000], got 1e+300");
}

TEST(SnapshotState, FlowCarryIsAFraction) {
    // A huge carry filled the pool to its maximum in one frame.
    expect_refused([](Snapshot& s) { first(s).flow_carry = 1e30; },
                   "state.emitters[0].flow_carry: must be in (-1, 1), got 1e+30");
    expect_refused([](Snapshot& s) { first(s).flow_carry = kNan; },
                   "state.emitters[0].flow_carry: must be in (-1, 1), got nan");
}

TEST(SnapshotState, ParticlePositionsAndVelocitiesAreFinite) {
    expect_refused([](Snapshot& s) { particles(s).x[17] = kNan; },
                   "state.emitters[0].particles.x[17]: must be finite and in [-1e+15, 1e+15], got nan");
    expect_refused(
        [](Snapshot& s) {
            particles(s).vy[3] = kInf;
            particles(s).vy[40] = kNan;
        },
        "state.emitters[0].particles.vy[3]: must be finite and in [-1e+15, 1e+15], got inf (2 of the " +
            std::to_string(snapshot_of_a_run().state.emitters[0].particles.x.size()) + " values break it)");
}

// Far particles: squared distances past float's range made the contact
// passes' NaN (the fuzzer's nan_from_far_particles.bin).
TEST(SnapshotState, ParticlesAreWithinReachOfFloatArithmetic) {
    expect_refused([](Snapshot& s) { particles(s).z[5] = -3e38f; },
                   "state.emitters[0].particles.z[5]: must be finite and in [-1e+15, 1e+15], got -3e+38");
    expect_refused([](Snapshot& s) { particles(s).vx[2] = 2e15f; },
                   "state.emitters[0].particles.vx[2]: must be finite and in [-1e+15, 1e+15], got 2e+15");
}

TEST(SnapshotState, TransformsAndParentVelocitiesAreFinite) {
    expect_refused([](Snapshot& s) { first(s).transform.position.y = kNan; },
                   "state.emitters[0].transform.position: must be finite, got [0, nan, 0]");
    expect_refused(
        [](Snapshot& s) {
            first(s).transform.orientation = quat{kInf, 0, 0, 0};
        },
        "state.emitters[0].transform.orientation: must be a unit quaternion, got [inf, 0, 0, 0]");
    expect_refused(
        [](Snapshot& s) {
            first(s).transform.orientation = quat{2, 0, 0, 0};
        },
        "state.emitters[0].transform.orientation: must be a unit quaternion, got [2, 0, 0, 0]");
    expect_refused([](Snapshot& s) { first(s).velocity.x = -kInf; },
                   "state.emitters[0].velocity: must be finite, got [-inf, 0, 0]");
}

TEST(SnapshotState, PerParticleValuesObeyTheirRules) {
    expect_refused([](Snapshot& s) { particles(s).radius.values[5] = -0.1f; },
                   "state.emitters[0].particles.radius[5]: must be finite and >= 0, got -0.1");
    expect_refused([](Snapshot& s) { particles(s).radius.values[6] = kNan; },
                   "state.emitters[0].particles.radius[6]: must be finite and >= 0, got nan");
    expect_refused([](Snapshot& s) { particles(s).inv_mass.values[7] = -1.0f; },
                   "state.emitters[0].particles.inv_mass[7]: must be finite and >= 0, got -1");
    expect_refused([](Snapshot& s) { particles(s).lifetime.values[8] = kNan; },
                   "state.emitters[0].particles.lifetime[8]: must be > 0, got nan");
    expect_refused([](Snapshot& s) { particles(s).lifetime.values[9] = 0.0f; },
                   "state.emitters[0].particles.lifetime[9]: must be > 0, got 0");
    expect_refused([](Snapshot& s) { particles(s).restitution.values[10] = kInf; },
                   "state.emitters[0].particles.restitution[10]: must be finite, got inf");
}

TEST(SnapshotState, ParticlesAreNotBornAfterTheClock) {
    expect_refused([](Snapshot& s) { particles(s).birth_time[11] = 7.0f; },
                   "state.emitters[0].particles.birth_time[11]: must be in [0, clock 0.25], got 7");
    expect_refused([](Snapshot& s) { particles(s).birth_time[12] = -1.0f; },
                   "state.emitters[0].particles.birth_time[12]: must be in [0, clock 0.25], got -1");
}

TEST(SnapshotState, IdsAreUniqueSpawnIndices) {
    expect_refused([](Snapshot& s) { particles(s).id[20] = particles(s).id[4]; },
                   "state.emitters[0].particles.id[20]: must be unique, got " +
                       std::to_string(snapshot_of_a_run().state.emitters[0].particles.id[4]) + ", also at [4]");
    expect_refused([](Snapshot& s) { particles(s).id[21] = 4000000; },
                   "state.emitters[0].particles.id[21]: must be < next_spawn (" +
                       std::to_string(snapshot_of_a_run().state.emitters[0].next_spawn) + "), got 4000000");
}

TEST(SnapshotState, CountsAreInRange) {
    const std::size_t n = snapshot_of_a_run().state.emitters[0].particles.x.size();
    // validate said ok and resume refused, without "state." in the path.
    expect_refused([](Snapshot& s) { first(s).active.spawning.max_particles = 99; },
                   "state.emitters[0].particles: must not exceed active.spawning.max_particles, got " +
                       std::to_string(n) + " > 99");
    // Unique ids below next_spawn: never more particles than were spawned.
    expect_refused([](Snapshot& s) { first(s).next_spawn = 50; },
                   "state.emitters[0].particles.id[50]: must be < next_spawn (50), got 50 (" + std::to_string(n - 50) +
                       " of the " + std::to_string(n) + " values break it)");
    expect_refused([](Snapshot& s) { first(s).ordinal = s.state.next_ordinal; },
                   "state.emitters[0].ordinal: must be < next_ordinal (1), got 1");
}

TEST(SnapshotState, OptionalColumnsFollowTheActiveDesc) {
    expect_refused(
        [](Snapshot& s) {
            particles(s).radius.stored = false;
            particles(s).radius.values.clear();
        },
        "state.emitters[0].particles.radius: must be stored: the active desc makes it random, got not stored");
    expect_refused(
        [](Snapshot& s) {
            first(s).has_active = false;
            first(s).active = {};
        },
        "state.emitters[0].particles: must be empty while no desc is active (none was ever valid), got " +
            std::to_string(snapshot_of_a_run().state.emitters[0].particles.x.size()) + " particles");
}

}  // namespace
}  // namespace mote::io
