// Culling: an emitter whose bounds lie outside the view is not drawn and is
// counted; one whose particles reach into the view is drawn.

#include "mote/render/culling.hpp"

#include <gtest/gtest.h>

#include "mote/stats.hpp"

#include "frame_view.hpp"
#include "reference_support.hpp"
#include "render_support.hpp"

namespace mote::render {
namespace {

using test::draw;
using test::empty_view;
using test::flat_look;
using test::Particles;

Frustum frustum_of(const ViewDesc& view) {
    return Frustum::of(FrameView::of(view.camera, test::kSize, test::kSize).view_proj);
}

Aabb box_at(vec3 centre, float half) { return {centre - vec3{half}, centre + vec3{half}}; }

// The default test camera looks from +z (5 m away) at the origin, 45 degrees of view.
TEST(Culling, TheFrustumKeepsWhatIsInViewAndDropsWhatIsNot) {
    const Frustum f = frustum_of(empty_view());
    EXPECT_TRUE(f.intersects(box_at({0.0f, 0.0f, 0.0f}, 0.1f)));
    EXPECT_FALSE(f.intersects(box_at({0.0f, 0.0f, 8.0f}, 0.5f)));                  // behind the camera
    EXPECT_FALSE(f.intersects(box_at({6.0f, 0.0f, 0.0f}, 0.5f)));                  // off to the right
    EXPECT_FALSE(f.intersects(box_at({0.0f, -6.0f, 0.0f}, 0.5f)));                 // below
    EXPECT_FALSE(f.intersects(box_at({0.0f, 0.0f, -200.0f}, 1.0f)));               // past the far plane (100 m)
    EXPECT_TRUE(f.intersects(box_at({3.0f, 0.0f, 0.0f}, 1.5f)));                   // straddles the edge
    EXPECT_TRUE(f.intersects({{-50.0f, -50.0f, -50.0f}, {50.0f, 50.0f, 50.0f}}));  // holds the camera
}

TEST(Culling, TheReachCoversTheLargestDrawnParticle) {
    RenderDesc look;
    look.size.scale = {0.2f, 0.4f, 0.1f};
    EXPECT_NEAR(drawn_reach(look, nullptr, 0.0f), 0.2f * std::sqrt(3.0f), 1e-6f);
    look.size.over_lifetime = {{{0.0f, 1.0f}, {0.5f, 3.0f}, {1.0f, 0.0f}}};
    EXPECT_NEAR(drawn_reach(look, nullptr, 0.0f), 0.6f * std::sqrt(3.0f), 1e-5f);
    EmitterDesc emitter;
    emitter.physics.collider.type = ColliderType::sphere;
    emitter.physics.collider.radius = FloatValue::random(0.1f, 0.5f);
    look.size.by_collider = true;
    EXPECT_NEAR(drawn_reach(look, &emitter, 0.0f), 0.6f * std::sqrt(3.0f), 1e-5f);  // x 2 r = 1 at r = 0.5
    look.orientation.mode = Orientation::velocity;
    look.orientation.stretch = 0.1f;
    EXPECT_NEAR(drawn_reach(look, &emitter, 10.0f), 0.6f * std::sqrt(3.0f) + 1.0f, 1e-5f);
}

EmitterStats stats_with_bounds(const Particles& p, Aabb bounds) {
    EmitterStats s;
    s.alive = static_cast<std::uint32_t>(p.x.size());
    s.bounds = bounds;
    return s;
}

bool any_green(const Image& image) {
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const Rgba8 c = image.at(x, y);
            if (c.g > 40 && c.g > 2 * c.r) return true;
        }
    }
    return false;
}

// The renderer trusts the bounds: an emitter whose bounds say "behind the
// camera" is left out (although its particles sit in view, to prove it) and
// counted; with culling off it draws.
TEST(Culling, AnEmitterOutOfViewIsNotDrawnAndIsCounted) {
    Particles red, green;
    red.add({-0.6f, 0.0f, 0.0f});
    green.add({0.6f, 0.0f, 0.0f});
    const RenderDesc red_look = flat_look({1.0f, 0.0f, 0.0f});
    const RenderDesc green_look = flat_look({0.0f, 1.0f, 0.0f});
    const EmitterStats red_stats = stats_with_bounds(red, box_at({-0.6f, 0.0f, 0.0f}, 0.0f));
    const EmitterStats green_stats = stats_with_bounds(green, box_at({0.0f, 0.0f, 9.0f}, 0.5f));
    const std::vector<EmitterDraw> draws = {{red.view(), &red_look, nullptr, &red_stats},
                                            {green.view(), &green_look, nullptr, &green_stats}};
    const ViewDesc view = empty_view();
    Renderer& r = test::renderer().renderer();

    const Image culled = draw(view, draws);
    EXPECT_EQ(r.stats().emitters_culled, 1u);
    EXPECT_EQ(r.stats().particle_draws, 1u);
    EXPECT_FALSE(any_green(culled));
    EXPECT_GT(test::pixel_at(culled, view.camera, {-0.6f, 0.0f, 0.0f}).r, 200);
    test::expect_reference("culled_emitter", culled);

    r.set_culling(false);
    const Image all = draw(view, draws);
    r.set_culling(true);
    EXPECT_EQ(r.stats().emitters_culled, 0u);
    EXPECT_TRUE(any_green(all));
}

// A big particle whose centre is out of view but whose quad reaches in is kept.
TEST(Culling, AParticleReachingIntoTheViewIsDrawn) {
    Particles p;
    p.add({2.9f, 0.0f, 0.0f});  // the view's edge is near x = 2.07 at z = 0
    const RenderDesc look = test::opaque_look({0.0f, 1.0f, 0.0f}, Blending::alpha, 2.4f);
    const EmitterStats stats = stats_with_bounds(p, box_at({2.9f, 0.0f, 0.0f}, 0.0f));
    const Image image = draw(empty_view(), {{p.view(), &look, nullptr, &stats}});
    EXPECT_EQ(test::renderer().renderer().stats().emitters_culled, 0u);
    EXPECT_TRUE(any_green(image));
}

}  // namespace
}  // namespace mote::render
