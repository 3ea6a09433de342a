// The profiler trace (mote/trace.hpp): one slice per phase per emitter per
// update, nested in their emitter, update and step; the same slices on one
// and two threads; the state's bits untouched; nothing after stop_trace.

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mote {
namespace {

EmitterDesc rain() {
    EmitterDesc d;
    d.seed = 9;
    d.spawning.rate = 3000.0f;
    d.physics.forces.mode = ForceMode::gravity;
    d.physics.collider.type = ColliderType::point;
    d.physics.boundary.type = BoundaryType::sphere;
    d.physics.boundary.effect = BoundaryEffect::kill;
    d.physics.boundary.sphere_radius = 3.0f;
    return d;
}

// Four small effects (side by side on two threads), two emitters in one
// collision group, rain without inter-collisions; two fixed steps a frame.
// `stopped` is created and never played: it has no slices.
struct Scene {
    World world;
    std::vector<EmitterId> playing;
    EmitterId stopped;
    explicit Scene(std::uint32_t threads) : world(desc(threads)) {
        for (int k = 0; k < 4; ++k) add(test::boxed_spheres(std::uint64_t(k) + 1, 300.0f, 300), 3.0f * float(k));
        add(test::boxed_spheres(11, 400.0f, 400, 1), 20.0f);
        add(test::boxed_spheres(12, 400.0f, 400, 1), 20.0f);
        add(rain(), -10.0f);
        stopped = world.create_emitter(std::make_shared<EmitterDesc>(rain()));
    }
    static WorldDesc desc(std::uint32_t threads) {
        WorldDesc w;
        w.threads = threads;
        return w;
    }
    void add(const EmitterDesc& d, float x) {
        EmitterDesc moved = d;
        moved.physics.boundary.box_min.x += x, moved.physics.boundary.box_max.x += x;
        moved.physics.boundary.sphere_center.x += x;
        playing.push_back(
            world.create_emitter(std::make_shared<EmitterDesc>(moved), {vec3{x, 0, 0}, quat{1, 0, 0, 0}}));
        world.play(playing.back());
    }
};

constexpr float kFrame = 2.0f / 60.0f;  // two fixed steps
constexpr double kSlack_us = 1e-3;      // rounding of the microseconds

bool inside(const TraceSlice& inner, const TraceSlice& outer) {
    return inner.start_us >= outer.start_us - kSlack_us &&
           inner.start_us + inner.duration_us <= outer.start_us + outer.duration_us + kSlack_us;
}

std::vector<TraceSlice> of_kind(std::span<const TraceSlice> slices, TraceKind kind) {
    std::vector<TraceSlice> out;
    for (const TraceSlice& s : slices) {
        if (s.kind == kind) out.push_back(s);
    }
    return out;
}

using PhaseKey = std::tuple<std::uint32_t, std::uint64_t, int>;  // emitter slot, update, phase

std::multiset<PhaseKey> phase_keys(std::span<const TraceSlice> slices) {
    std::multiset<PhaseKey> keys;
    for (const TraceSlice& s : slices) {
        if (s.kind == TraceKind::phase) keys.insert({s.emitter.index, s.update, int(s.phase)});
    }
    return keys;
}

TEST(Trace, OneSlicePerPhasePerEmitterPerUpdate) {
    Scene scene(2);
    TraceRecorder recorder(1 << 14);
    scene.world.start_trace(recorder);
    EXPECT_TRUE(scene.world.tracing());
    constexpr int kSteps = 6;
    for (int k = 0; k < kSteps; ++k) scene.world.step(kFrame);
    const std::span<const TraceSlice> slices = recorder.slices();
    EXPECT_EQ(recorder.steps(), std::uint64_t(kSteps));
    ASSERT_EQ(recorder.updates(), std::uint64_t(2 * kSteps));
    EXPECT_EQ(of_kind(slices, TraceKind::step).size(), std::size_t(kSteps));
    EXPECT_EQ(of_kind(slices, TraceKind::update).size(), std::size_t(2 * kSteps));

    const std::multiset<PhaseKey> keys = phase_keys(slices);
    EXPECT_EQ(keys.size(), scene.playing.size() * 2 * kSteps * kTracePhaseCount);
    for (const EmitterId id : scene.playing) {
        for (std::uint64_t u = 0; u < 2 * kSteps; ++u) {
            for (std::size_t p = 0; p < kTracePhaseCount; ++p) {
                EXPECT_EQ(keys.count({id.index, u, int(p)}), 1u) << "emitter " << id.index << " update " << u;
            }
        }
    }
    for (const TraceSlice& s : slices) {
        EXPECT_GE(s.duration_us, 0.0);
        EXPECT_GE(s.start_us, 0.0);
        EXPECT_NE(s.emitter, scene.stopped);
    }
    EXPECT_FALSE(of_kind(slices, TraceKind::jobs).empty()) << "small jobs ran side by side";
    EXPECT_EQ(of_kind(slices, TraceKind::group).size(), std::size_t(2 * kSteps));
    const bool on_workers = std::any_of(slices.begin(), slices.end(), [](const TraceSlice& s) {
        return s.kind == TraceKind::emitter && s.thread != kTraceStepThread;
    });
    EXPECT_TRUE(on_workers);
}

TEST(Trace, SlicesNestInEmitterUpdateAndStep) {
    Scene scene(2);
    TraceRecorder recorder(1 << 14);
    scene.world.start_trace(recorder);
    for (int k = 0; k < 4; ++k) scene.world.step(kFrame);
    const std::span<const TraceSlice> slices = recorder.slices();
    const std::vector<TraceSlice> steps = of_kind(slices, TraceKind::step);
    const std::vector<TraceSlice> updates = of_kind(slices, TraceKind::update);
    std::map<std::tuple<std::uint32_t, std::uint64_t>, TraceSlice> emitters;
    std::map<std::uint64_t, TraceSlice> groups;
    for (const TraceSlice& s : of_kind(slices, TraceKind::emitter)) emitters[{s.emitter.index, s.update}] = s;
    for (const TraceSlice& s : of_kind(slices, TraceKind::group)) groups[s.update] = s;
    for (const TraceSlice& s : slices) {
        if (s.kind != TraceKind::step) {
            ASSERT_LT(s.step, steps.size());
            EXPECT_TRUE(inside(s, steps[s.step])) << to_string(s.kind) << " in its step";
        }
        if (s.kind != TraceKind::step && s.kind != TraceKind::colliders) {
            ASSERT_LT(s.update, updates.size());
            EXPECT_TRUE(inside(s, updates[s.update])) << to_string(s.kind) << " in its update";
            EXPECT_EQ(updates[s.update].step, s.step);
        }
        if (s.kind == TraceKind::phase) {
            const TraceSlice& e = emitters.at({s.emitter.index, s.update});
            EXPECT_TRUE(inside(s, e)) << to_string(s.phase) << " in its emitter";
            EXPECT_EQ(s.thread, e.thread);
        }
    }
    // The group's members lie inside the group's slice, on its thread.
    const EmitterId members[] = {scene.playing[4], scene.playing[5]};
    for (const auto& [update, g] : groups) {
        EXPECT_EQ(g.group, 1u);
        for (const EmitterId id : members) {
            const TraceSlice& e = emitters.at({id.index, update});
            EXPECT_TRUE(inside(e, g));
            EXPECT_EQ(e.thread, g.thread);
        }
    }
}

// An emitter alone: its phases' slices add up to the stats' phase times.
TEST(Trace, PhasesAddUpToTheStats) {
    Scene scene(1);
    TraceRecorder recorder;
    for (int k = 0; k < 3; ++k) scene.world.step(kFrame);
    scene.world.start_trace(recorder);
    scene.world.step(kFrame);
    const EmitterId alone = scene.playing[0];
    double traced[kTracePhaseCount] = {};
    for (const TraceSlice& s : recorder.slices()) {
        if (s.kind == TraceKind::phase && s.emitter == alone) traced[std::size_t(s.phase)] += s.duration_us;
    }
    const PhaseTimes& p = scene.world.stats(alone).phases;
    const double stats[kTracePhaseCount] = {p.spawn_ms,    p.integrate_ms, p.collide_ms,
                                            p.boundary_ms, p.compact_ms,   p.stats_ms};
    for (std::size_t k = 0; k < kTracePhaseCount; ++k) {
        EXPECT_NEAR(traced[k], stats[k] * 1000.0, 1e-6 * (1.0 + stats[k] * 1000.0)) << to_string(TracePhase(k));
    }
}

TEST(Trace, SameSlicesOnOneAndTwoThreads) {
    std::multiset<PhaseKey> keys[2];
    for (std::uint32_t threads : {1u, 2u}) {
        Scene scene(threads);
        TraceRecorder recorder;
        scene.world.start_trace(recorder);
        for (int k = 0; k < 5; ++k) scene.world.step(kFrame);
        keys[threads - 1] = phase_keys(recorder.slices());
    }
    EXPECT_FALSE(keys[0].empty());
    EXPECT_EQ(keys[0], keys[1]);
}

TEST(Trace, LeavesTheStateUnchanged) {
    for (std::uint32_t threads : {1u, 2u}) {
        Scene plain(threads), traced(threads);
        TraceRecorder recorder;
        traced.world.start_trace(recorder);
        for (int k = 0; k < 30; ++k) {
            plain.world.step(kFrame);
            traced.world.step(kFrame);
        }
        EXPECT_EQ(plain.world.state_hash(), traced.world.state_hash()) << "threads " << threads;
        EXPECT_FALSE(recorder.slices().empty());
    }
}

TEST(Trace, StopEndsTheRecording) {
    Scene scene(2);
    TraceRecorder recorder;
    scene.world.start_trace(recorder);
    scene.world.step(kFrame);
    scene.world.stop_trace();
    EXPECT_FALSE(scene.world.tracing());
    const std::size_t kept = recorder.slices().size();
    EXPECT_GT(kept, 0u);
    for (int k = 0; k < 3; ++k) scene.world.step(kFrame);
    EXPECT_EQ(recorder.slices().size(), kept);
    EXPECT_EQ(recorder.steps(), 1u);
    // A new start begins a new trace: cleared, counted from 0 again.
    scene.world.start_trace(recorder);
    scene.world.step(kFrame);
    EXPECT_EQ(recorder.steps(), 1u);
    EXPECT_EQ(of_kind(recorder.slices(), TraceKind::step).size(), 1u);
    for (const TraceSlice& s : recorder.slices()) EXPECT_EQ(s.step, 0u);
}

TEST(Trace, PhaseNamesAreTheProfilers) {
    const char* names[] = {"spawn", "integrate", "collide", "boundary", "compact", "stats"};
    for (std::size_t k = 0; k < kTracePhaseCount; ++k) EXPECT_EQ(to_string(TracePhase(k)), names[k]);
    EXPECT_EQ(to_string(TraceKind::step), "step");
}

}  // namespace
}  // namespace mote
