// What the profiler trace (mote/trace.hpp) costs a small scene's step: N
// small emitters of sparks (no inter-collisions, 100 live each), one
// World::step(1/60) of one fixed update, trace off and on. On, the recorder
// is cleared every step, as a host draining it each frame does. Built
// against a tree without the trace (no mote/trace.hpp), only the off case
// exists: the same scene before the change (docs/benchmarks.md, "Profiler trace").

#include <memory>

#include <benchmark/benchmark.h>

#include "mote/world.hpp"

#if __has_include("mote/trace.hpp")
#include "mote/trace.hpp"
#define MOTE_HAS_TRACE 1
#else
#define MOTE_HAS_TRACE 0
#endif

namespace mote {
namespace {

EmitterDesc sparks(std::uint64_t seed) {
    EmitterDesc d;
    d.seed = seed;
    d.spawning.rate = 100.0f;
    d.spawning.max_particles = 200;
    d.instantiation.lifetime = {Lifetime::Mode::fixed, 1.0f, 1.0f, 1.0f};
    d.instantiation.velocity.mode = InitialVelocity::Mode::per_axis;
    d.physics.forces.mode = ForceMode::gravity;
    d.physics.collider.type = ColliderType::point;
    d.physics.boundary.type = BoundaryType::box;
    return d;
}

std::unique_ptr<World> warm_world(int emitters) {
    auto world = std::make_unique<World>(WorldDesc{});
    for (int k = 0; k < emitters; ++k) {
        world->play(world->create_emitter(std::make_shared<EmitterDesc>(sparks(std::uint64_t(k) + 1))));
    }
    for (int k = 0; k < 120; ++k) world->step(1.0f / 60.0f);  // 2 s: the lifetimes' steady state
    return world;
}

void StepTraceOff(benchmark::State& state) {
    const std::unique_ptr<World> world = warm_world(int(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(world->step(1.0f / 60.0f));
}
BENCHMARK(StepTraceOff)->Arg(1)->Arg(16)->Arg(64);
// Fixed counts, for counting instructions under callgrind, which the noise of
// a shared machine does not move (docs/benchmarks.md): 120 + 1000 steps.
BENCHMARK(StepTraceOff)->Name("CountedOff")->Arg(1)->Arg(16)->Iterations(1000);

#if MOTE_HAS_TRACE
void StepTraceOn(benchmark::State& state) {
    const std::unique_ptr<World> world = warm_world(int(state.range(0)));
    TraceRecorder recorder(1 << 12);
    world->start_trace(recorder);
    for (auto _ : state) {
        benchmark::DoNotOptimize(world->step(1.0f / 60.0f));
        recorder.clear();
    }
    world->stop_trace();
}
BENCHMARK(StepTraceOn)->Arg(1)->Arg(16)->Arg(64);
BENCHMARK(StepTraceOn)->Name("CountedOn")->Arg(1)->Arg(16)->Iterations(1000);
#endif

}  // namespace
}  // namespace mote

BENCHMARK_MAIN();
