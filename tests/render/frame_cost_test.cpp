// What a frame costs: one upload and one instanced draw per emitter, and no
// allocation once the buffers have grown to the scene, counted both on the
// GPU side (buffer growths) and on the C++ heap (a counting operator new).

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "render_support.hpp"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
    if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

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
    const std::vector<EmitterDraw> draws = {{a.view(), &sorted, &emitter, nullptr}, {b.view(), &additive, nullptr, nullptr}};

    Image image;
    HeadlessRenderer& r = test::renderer();
    r.render(view, draws, image);  // warm-up: buffers grow here
    const std::uint64_t growths = r.renderer().stats().buffer_growths;

    allocations = 0;
    counting = true;
    for (int frame = 0; frame < 3; ++frame) r.render(view, draws, image);
    counting = false;

    const RenderStats& s = r.renderer().stats();
    EXPECT_EQ(s.particle_draws, 2u);
    EXPECT_EQ(s.uploads, 2u);
    EXPECT_EQ(s.instances, 4000u);
    EXPECT_EQ(s.draw_calls, 4u);  // ground, two emitters, debug lines
    EXPECT_EQ(s.buffer_growths, growths);
    EXPECT_EQ(allocations.load(), 0);
}

}  // namespace
}  // namespace mote::render
