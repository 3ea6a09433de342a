// Soft particles: a quad standing in the ground fades where the ground is
// just behind it, and is untouched where the scene behind is far.

#include <gtest/gtest.h>

#include "reference_support.hpp"
#include "render_support.hpp"

namespace mote::render {
namespace {

using test::draw;
using test::Particles;
using test::pixel_at;

ViewDesc ground_view() {
    ViewDesc view = test::empty_view();
    view.ground.visible = true;
    view.ground.color = {0.2f, 0.2f, 0.2f};
    view.ground.ambient = 1.0f;
    view.camera.target = {0.0f, 0.5f, 0.0f};
    view.camera.pitch = 0.5f;
    return view;
}

struct Crossing {
    Particles p;
    RenderDesc look = test::opaque_look({1.0f, 0.1f, 0.1f}, Blending::alpha, 1.6f);
    Crossing() { p.add({0.0f, 0.3f, 0.0f}); }  // the quad spans y -0.5 .. 1.1, through the ground
    Image draw(const ViewDesc& view) const { return test::draw(view, {{p.view(), &look}}); }
};

TEST(SoftParticles, AQuadFadesWhereTheGroundIsJustBehindIt) {
    const ViewDesc view = ground_view();
    Crossing hard, soft;
    soft.look.soft.enabled = true;
    soft.look.soft.distance = 0.5f;
    const Image hard_image = hard.draw(view);
    const Image soft_image = soft.draw(view);
    EXPECT_EQ(test::renderer().renderer().stats().depth_copies, 1u);

    // Down the quad's middle column: its lowest row meets the ground, which is
    // right behind it there; its highest rows have the background far behind.
    const int x = static_cast<int>(project_to_pixel(view.camera, {0.0f, 0.3f, 0.0f}, test::kSize, test::kSize).x);
    int top = -1, bottom = -1;
    for (int y = 0; y < hard_image.height; ++y) {
        if (hard_image.at(x, y).r < 240) continue;
        if (top < 0) top = y;
        bottom = y;
    }
    ASSERT_GT(bottom - top, 10);
    const Rgba8 ground = soft_image.at(x, bottom + 2);
    EXPECT_LT(soft_image.at(x, bottom).r, 200);                       // mostly the ground's grey shows through
    EXPECT_GE(soft_image.at(x, bottom).r, ground.r);                  // but never less than the ground
    EXPECT_EQ(soft_image.at(x, top + 1), hard_image.at(x, top + 1));  // far from the ground: untouched
    for (int y = top + 1; y < bottom; ++y) EXPECT_GE(soft_image.at(x, y).r, soft_image.at(x, y + 1).r) << y;
    test::expect_reference("soft_particle_ground", soft_image);
}

TEST(SoftParticles, ALongerDistanceFadesMore) {
    const ViewDesc view = ground_view();
    Crossing near, far;
    near.look.soft.enabled = far.look.soft.enabled = true;
    near.look.soft.distance = 0.2f;
    far.look.soft.distance = 2.0f;
    const vec3 probe{0.0f, 0.25f, 0.0f};
    EXPECT_GT(pixel_at(near.draw(view), view.camera, probe).r, pixel_at(far.draw(view), view.camera, probe).r + 20);
}

// With multisampling the depth is resolved for the copy: the fade is the same.
TEST(SoftParticles, MultisampledFramesFadeAlike) {
    std::string error;
    auto msaa = HeadlessRenderer::create(test::kSize, test::kSize, 4, &error);
    ASSERT_NE(msaa, nullptr) << error;
    const ViewDesc view = ground_view();
    Crossing soft;
    soft.look.soft.enabled = true;
    soft.look.soft.distance = 0.5f;
    const std::vector<EmitterDraw> draws = {{soft.p.view(), &soft.look}};
    const Image single = soft.draw(view);
    const Image multi = msaa->render(view, draws);
    EXPECT_EQ(msaa->renderer().stats().depth_copies, 1u);
    const ImageDifference d = compare(single, multi, 1);
    EXPECT_LT(d.mean, 2.0) << "max " << d.max;
}

TEST(SoftParticles, NoSoftLookNoDepthCopy) {
    Crossing hard;
    hard.draw(ground_view());
    EXPECT_EQ(test::renderer().renderer().stats().depth_copies, 0u);
}

}  // namespace
}  // namespace mote::render
