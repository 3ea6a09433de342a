// Small threaded scenes for ThreadSanitizer (the `tsan` preset runs the
// tests named Threads.* and ThreadPool.*): every parallel path of an update
// in a few frames, checked against one thread's bits, so the sanitizer
// build finishes in CI. The long determinism tests cover the same paths at
// full size in the other builds.

#include <gtest/gtest.h>

#include "mote/thread_pool.hpp"

#include "test_support.hpp"

namespace mote {
namespace {

// Six small effects side by side (one per thread) and one of 6,000 spheres
// (alone above 4,096, so its passes run across the threads), plus points
// without inter-collisions in a kill sphere (the fused free pass in ranges).
std::uint64_t scene_hash(std::uint32_t threads, int frames, TraceRecorder* trace = nullptr) {
    WorldDesc w;
    w.threads = threads;
    World world(w);
    for (int k = 0; k < 6; ++k) {
        world.create_emitter(std::make_shared<EmitterDesc>(test::boxed_spheres(std::uint64_t(k) + 1, 300.0f, 300)),
                             {vec3{3.0f * float(k), 0, 0}, quat{1, 0, 0, 0}});
    }
    EmitterDesc large = test::boxed_spheres(77, 60000.0f, 6000);
    large.instantiation.lifetime.mode = Lifetime::Mode::infinite;
    large.physics.boundary.box_min = vec3{-2.0f, -2.0f, 10.0f};
    large.physics.boundary.box_max = vec3{2.0f, 2.0f, 14.0f};
    world.create_emitter(std::make_shared<EmitterDesc>(large), {vec3{0, 0, 12.0f}, quat{1, 0, 0, 0}});
    EmitterDesc points;
    points.seed = 5;
    points.spawning.rate = 600000.0f;
    points.spawning.max_particles = 200000;
    points.physics.collider.type = ColliderType::point;
    points.physics.boundary.type = BoundaryType::sphere;
    points.physics.boundary.effect = BoundaryEffect::kill;
    points.physics.boundary.sphere_center = {0, 0, -20.0f};
    points.physics.boundary.sphere_radius = 3.0f;
    world.create_emitter(std::make_shared<EmitterDesc>(points), {vec3{0, 0, -20.0f}, quat{1, 0, 0, 0}});
    world.play();
    if (trace != nullptr) world.start_trace(*trace);
    for (int i = 0; i < frames; ++i) world.step(1.0f / 60.0f);
    return world.state_hash();
}

TEST(Threads, EveryParallelPathGivesOneThreadsBits) {
    const int frames = 12;
    const std::uint64_t one = scene_hash(1, frames);
    EXPECT_EQ(scene_hash(2, frames), one);
    EXPECT_EQ(scene_hash(3, frames), one);
}

// Traced, the small jobs leave their times on the workers while the large
// ones run across them: the sanitizer sees every mark written by one thread
// and read by the step's after the fork-join.
TEST(Threads, TracedStepsKeepTheBits) {
    const int frames = 6;
    TraceRecorder recorder;
    EXPECT_EQ(scene_hash(3, frames, &recorder), scene_hash(1, frames));
    std::size_t phases = 0;
    for (const TraceSlice& s : recorder.slices()) phases += s.kind == TraceKind::phase;
    EXPECT_EQ(phases, std::size_t(frames) * 8u * kTracePhaseCount);  // 8 emitters, one update a frame
}

}  // namespace
}  // namespace mote
