// What a frame costs: one upload and one instanced draw per emitter, and no
// allocation once the buffers have grown to the scene, counted both on the
// GPU side (buffer growths) and on the C++ heap (a counting operator new).

#include <atomic>
#include <cstdlib>
#include <iostream>
#include <new>

#include <gtest/gtest.h>

#include "render_support.hpp"

// AddressSanitizer brings its own operator new and delete in every form;
// replacing only some of them would pair its allocations with our frees
// (llvmpipe's LLVM uses the nothrow form), so its builds count nothing.
#if defined(__SANITIZE_ADDRESS__)
#define MOTE_COUNT_ALLOCATIONS 0
#else
#define MOTE_COUNT_ALLOCATIONS 1
#endif

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

#if MOTE_COUNT_ALLOCATIONS
// Without the sanitizer the other forms of new (nothrow, arrays) call this
// one, and the aligned forms keep their own pairs, so every pair matches.
// GCC cannot see that and warns that free meets memory from new.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

void* operator new(std::size_t size) {
    if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace mote::render {
namespace {

using test::Particles;

TEST(FrameCost, OneUploadAndOneDrawPerEmitterAndNoAllocationWhenWarm) {
    Particles a, b;
    for (int i = 0; i < 2000; ++i) {
        const float f = static_cast<float>(i);
        a.add({std::sin(f), std::cos(f * 0.7f), std::sin(f * 0.3f)}, {0.0f, 1.0f, 0.0f});
        b.add({std::cos(f), std::sin(f * 0.5f), 0.0f});
    }
    RenderDesc additive;
    RenderDesc sorted;
    sorted.blending = Blending::alpha;
    sorted.color.driver = Driver::speed;
    sorted.orientation.mode = Orientation::velocity;
    ViewDesc view;  // ground, grid, axes on
    EmitterDesc emitter;
    emitter.physics.boundary.type = BoundaryType::sphere;
    const std::vector<EmitterDraw> draws = {{a.view(), &sorted, &emitter, nullptr},
                                            {b.view(), &additive, nullptr, nullptr}};

    Image image;
    HeadlessRenderer& r = test::renderer();
    r.render(view, draws, image);  // warm-up: buffers grow here
    // llvmpipe compiles a second variant of the lit ground's shader (now
    // with light buffer textures) on the second frame of a fresh renderer,
    // inside the driver (LLVM's operator new): the frames after it compile
    // nothing. Warm up over two frames, as a host's first frames do.
    r.render(view, draws, image);
    const std::uint64_t growths = r.renderer().stats().buffer_growths;

    allocations = 0;
    counting = true;
    for (int frame = 0; frame < 3; ++frame) r.render(view, draws, image);
    counting = false;

    const RenderStats& s = r.renderer().stats();
    EXPECT_EQ(s.particle_draws, 2u);
    EXPECT_EQ(s.uploads, 2u);
    EXPECT_EQ(s.instances, 4000u);
    EXPECT_EQ(s.draw_calls, 4u);  // ground, two emitters, debug lines (the output is a blit)
    EXPECT_EQ(s.buffer_growths, growths);
    EXPECT_EQ(allocations.load(), 0);
    if (!MOTE_COUNT_ALLOCATIONS) std::cout << "[ note     ] allocations not counted under AddressSanitizer\n";
}

// Trails of moving particles that die and are born every frame (the steady
// state of a flow emitter) and a ribbon: one more draw each, and once the
// trails reached their length no allocation, on the heap or the GPU.
TEST(FrameCost, TrailsAndRibbonsAllocateNothingWhenWarm) {
    Particles trails, ribbon;
    std::uint32_t next_id = 0;
    auto born = [&](Particles& p) {
        const float f = static_cast<float>(next_id);
        p.add({std::sin(f), std::cos(f * 0.7f), 0.0f}, {std::cos(f), 1.0f, 0.5f}, static_cast<float>(p.time));
        p.id.back() = next_id++;
    };
    for (int i = 0; i < 1000; ++i) born(trails);
    for (int i = 0; i < 300; ++i)
        ribbon.add({std::sin(0.1f * static_cast<float>(i)), 0.01f * static_cast<float>(i), 0.0f});
    for (auto* v : {&trails.x, &trails.y, &trails.z, &trails.vx, &trails.vy, &trails.vz, &trails.birth})
        v->reserve(1100);
    trails.id.reserve(1100);
    auto frame = [&] {  // the 10 oldest die, 10 are born, everyone moves
        trails.time += 1.0 / 60.0;
        for (std::size_t i = 0; i < trails.x.size(); ++i) {
            trails.x[i] += trails.vx[i] / 60.0f;
            trails.y[i] += trails.vy[i] / 60.0f;
        }
        for (auto* v : {&trails.x, &trails.y, &trails.z, &trails.vx, &trails.vy, &trails.vz, &trails.birth}) {
            v->erase(v->begin(), v->begin() + 10);
        }
        trails.id.erase(trails.id.begin(), trails.id.begin() + 10);
        for (int k = 0; k < 10; ++k) born(trails);
    };
    RenderDesc trail_look;
    trail_look.trail.mode = TrailMode::trail;
    trail_look.trail.max_time = 0.25f;
    trail_look.trail.max_points = 24;
    RenderDesc ribbon_look;
    ribbon_look.blending = Blending::alpha;
    ribbon_look.trail.mode = TrailMode::ribbon;
    ribbon_look.trail.draw_particles = false;
    ViewDesc view;

    Image image;
    HeadlessRenderer& r = test::renderer();
    auto render = [&] {
        const std::vector<EmitterDraw> draws = {{trails.view(), &trail_look, nullptr, nullptr},
                                                {ribbon.view(), &ribbon_look, nullptr, nullptr}};
        r.render(view, draws, image);
    };
    for (int k = 0; k < 30; ++k) {  // warm: the trails reach 0.25 s
        render();
        frame();
    }
    const std::uint64_t growths = r.renderer().stats().buffer_growths;

    allocations = 0;
    long counted = 0;
    for (int k = 0; k < 10; ++k) {  // the draws' own vector is made outside the count
        const std::vector<EmitterDraw> draws = {{trails.view(), &trail_look, nullptr, nullptr},
                                                {ribbon.view(), &ribbon_look, nullptr, nullptr}};
        counting = true;
        r.render(view, draws, image);
        counting = false;
        counted += allocations.exchange(0);
        frame();
    }
    const RenderStats& s = r.renderer().stats();
    EXPECT_EQ(s.particle_draws, 1u);  // the ribbon's particles are not drawn
    EXPECT_EQ(s.trail_draws, 2u);
    EXPECT_EQ(s.trail_strips, 990u + 1u);  // the 10 born last frame have no segment yet
    EXPECT_GT(s.trail_vertices, 2u * 990u * 4u);
    EXPECT_EQ(s.buffer_growths, growths);
    EXPECT_EQ(counted, 0);
}

TEST(FrameCost, LightsAndUserMeshesAllocateNothingWhenWarm) {
    Particles sparks, crates;
    for (int i = 0; i < 500; ++i) {
        const float f = static_cast<float>(i);
        sparks.add({std::sin(f), 0.2f + 0.001f * f, std::cos(f)});
        crates.add({0.05f * std::cos(f), 0.3f, 0.05f * std::sin(f)});
    }
    RenderDesc lit;
    lit.light.mode = LightMode::per_particle;
    lit.light.color_source = LightColor::random;
    lit.light.specular = 0.5f;
    lit.light.intensity = 0.05f;
    RenderDesc mesh;
    mesh.shape = ParticleShape::mesh;
    mesh.mesh.geometry =
        make_render_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3});
    ViewDesc view;
    const std::vector<EmitterDraw> draws = {{sparks.view(), &lit}, {crates.view(), &mesh}};
    Image image;
    HeadlessRenderer& r = test::renderer();
    r.render(view, draws, image);
    r.render(view, draws, image);
    allocations = 0;
    counting = true;
    for (int frame = 0; frame < 3; ++frame) r.render(view, draws, image);
    counting = false;
    EXPECT_EQ(r.renderer().stats().lights, 500u);
    EXPECT_EQ(allocations.load(), 0);
}

}  // namespace
}  // namespace mote::render
