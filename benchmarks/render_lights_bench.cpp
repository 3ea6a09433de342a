// What the frame's light budget costs (docs/render.md, "Lights"): one frame
// of the ground and 400 lit spheres under N `unique` lights, headless,
// read back (so the time includes the GPU's work and the read-back).
// Arguments: lights, width, height. Run on llvmpipe and on a real GPU:
//   build/release/benchmarks/mote_render_bench --benchmark_min_time=0.5

#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "mote/render/renderer.hpp"

namespace {

using namespace mote;
using namespace mote::render;

struct Columns {
    std::vector<float> x, y, z, zero, birth;
    std::vector<std::uint32_t> id;
    void add(vec3 p) {
        x.push_back(p.x), y.push_back(p.y), z.push_back(p.z), zero.push_back(0.0f), birth.push_back(0.0f);
        id.push_back(static_cast<std::uint32_t>(id.size()));
    }
    ParticleView view() const {
        ParticleView v;
        v.x = x, v.y = y, v.z = z, v.vx = zero, v.vy = zero, v.vz = zero, v.birth_time = birth, v.id = id;
        v.lifetime.constant = 1e30f;
        return v;
    }
};

void BM_FrameUnderLights(benchmark::State& state) {
    const auto lights = static_cast<int>(state.range(0));
    const auto width = static_cast<int>(state.range(1)), height = static_cast<int>(state.range(2));
    std::string error;
    auto renderer = HeadlessRenderer::create(width, height, 1, &error);
    if (!renderer) {
        state.SkipWithError(error.c_str());
        return;
    }
    Columns sparks, spheres;
    for (int k = 0; k < lights; ++k) {
        sparks.add({-3.0f + 6.0f * static_cast<float>(k % 64) / 64.0f, 0.3f,
                    -3.0f + 6.0f * static_cast<float>(k / 64) / 64.0f});
    }
    for (int k = 0; k < 400; ++k) {
        spheres.add({-2.0f + 0.2f * static_cast<float>(k % 20), 0.1f, -2.0f + 0.2f * static_cast<float>(k / 20)});
    }
    RenderDesc spark;
    spark.size.scale = vec3{0.03f};
    spark.light.mode = LightMode::unique;
    spark.light.intensity = 0.01f;
    spark.light.specular = 0.5f;
    RenderDesc sphere;
    sphere.shape = ParticleShape::sphere;
    sphere.size.scale = vec3{0.15f};
    ViewDesc view;
    view.camera.pitch = 0.6f;
    view.camera.distance = 7.0f;
    view.debug = {};
    view.debug.boundary = view.debug.spawn_shape = view.debug.ground_grid = view.debug.axes = false;
    const std::vector<EmitterDraw> draws = {{sparks.view(), &spark}, {spheres.view(), &sphere}};
    Image image;
    for (auto _ : state) {
        renderer->render(view, draws, image);
        benchmark::DoNotOptimize(image.pixels.data());
    }
    state.counters["lights"] = renderer->renderer().stats().lights;
}

BENCHMARK(BM_FrameUnderLights)
    ->ArgsProduct({{0, 256, 1024, 4096}, {128}, {128}})
    ->ArgsProduct({{0, 256, 1024, 4096}, {1280}, {720}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
