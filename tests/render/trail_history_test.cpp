// Trails' history and strips without a GL context: points per particle,
// matching by spawn id (not index) after a reorder, max_time, max_points and
// min_distance, fresh trails for restarted streams, no growth once warm; the
// strips' vertices, widths and colours; ribbons in spawn order.

#include "mote/render/trail_history.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "mote/render/trail_strips.hpp"

#include "render_support.hpp"

namespace mote::render {
namespace {

using test::Particles;

TrailDesc trail_desc(std::uint32_t max_points = 32, float max_time = 10.0f, float min_distance = 0.0f) {
    TrailDesc d;
    d.mode = TrailMode::trail;
    d.max_points = max_points;
    d.max_time = max_time;
    d.min_distance = min_distance;
    return d;
}

// Moves every particle by its velocity over dt and advances the clock.
void advance(Particles& p, float dt) {
    for (std::size_t i = 0; i < p.x.size(); ++i) {
        p.x[i] += p.vx[i] * dt;
        p.y[i] += p.vy[i] * dt;
        p.z[i] += p.vz[i] * dt;
    }
    p.time += dt;
}

TEST(TrailHistory, RecordsAPointPerFrameNewestFirst) {
    Particles p;
    p.add({0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f});
    TrailHistory h;
    const TrailDesc d = trail_desc();
    for (int frame = 0; frame < 5; ++frame) {
        h.update(p.view(), d);
        advance(p, 0.1f);
    }
    ASSERT_EQ(h.size(), 1u);
    ASSERT_EQ(h.point_count(0), 5u);
    for (std::size_t k = 0; k < 5; ++k) {
        EXPECT_NEAR(h.point(0, k).position.x, 0.1f * static_cast<float>(4 - k), 1e-5f) << k;
        EXPECT_NEAR(h.point(0, k).time, 0.1f * static_cast<float>(4 - k), 1e-5f) << k;
    }
}

TEST(TrailHistory, WaitsForMinDistanceAndForTimeToPass) {
    Particles p;
    p.add({0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f});
    TrailHistory h;
    const TrailDesc d = trail_desc(32, 10.0f, 0.25f);
    for (int frame = 0; frame <= 10; ++frame) {  // 0.1 m a frame: a point every third frame
        h.update(p.view(), d);
        h.update(p.view(), d);  // the same frame drawn twice records nothing more
        advance(p, 0.1f);
    }
    ASSERT_EQ(h.point_count(0), 4u);  // at 0, 0.3, 0.6, 0.9 m
    for (std::size_t k = 0; k + 1 < h.point_count(0); ++k) {
        EXPECT_GE(h.point(0, k).position.x - h.point(0, k + 1).position.x, 0.25f - 1e-5f);
    }
    EXPECT_NEAR(h.point(0, 0).position.x, 0.9f, 1e-5f);
}

TEST(TrailHistory, KeepsAtMostMaxPointsWithTheHead) {
    Particles p;
    p.add({0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f});
    TrailHistory h;
    const TrailDesc d = trail_desc(8);
    for (int frame = 0; frame < 50; ++frame) {
        h.update(p.view(), d);
        EXPECT_LE(h.point_count(0), 7u);  // 8 with the particle's own position
        advance(p, 0.1f);
    }
    EXPECT_EQ(h.ring_size(), 7u);
    EXPECT_EQ(h.point_count(0), 7u);
    EXPECT_NEAR(h.point(0, 6).position.x, 4.3f, 1e-4f);  // the 7 newest of 0 .. 4.9
}

TEST(TrailHistory, DropsPointsPastMaxTimeButTheOneTheTailIsCutFrom) {
    Particles p;
    p.add({0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f});
    TrailHistory h;
    const TrailDesc d = trail_desc(256, 0.35f);
    for (int frame = 0; frame < 30; ++frame) {
        h.update(p.view(), d);
        const auto now = static_cast<float>(p.time);
        const std::size_t n = h.point_count(0);
        for (std::size_t k = 0; k + 1 < n; ++k) EXPECT_LT(now - h.point(0, k).time, d.max_time) << frame;
        if (frame >= 4) {
            EXPECT_GE(now - h.point(0, n - 1).time, d.max_time - 1e-5f) << frame;
            EXPECT_EQ(n, 5u) << frame;  // ages 0, 0.1, 0.2, 0.3 and 0.4
        }
        advance(p, 0.1f);
    }
}

TEST(TrailHistory, FollowsSpawnIdsWhenTheColumnsAreReordered) {
    Particles p;
    p.add({0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f});
    p.add({0.0f, 5.0f, 0.0f}, {0.0f, 1.0f, 0.0f});
    p.add({0.0f, 0.0f, 5.0f}, {0.0f, 0.0f, 1.0f});
    TrailHistory h;
    const TrailDesc d = trail_desc();
    for (int frame = 0; frame < 6; ++frame) {
        h.update(p.view(), d);
        advance(p, 0.1f);
        // A solver sorting by cell: the columns rotate, ids go with them.
        auto rotate = [](auto& v) { std::rotate(v.begin(), v.begin() + 1, v.end()); };
        rotate(p.x), rotate(p.y), rotate(p.z), rotate(p.vx), rotate(p.vy), rotate(p.vz), rotate(p.birth), rotate(p.id);
    }
    h.update(p.view(), d);
    ASSERT_EQ(h.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        ASSERT_EQ(h.point_count(i), 7u);
        const vec3 velocity = p.view().velocity(i);
        for (std::size_t k = 0; k < 7; ++k) {
            // Every point lies on this particle's own path, k frames back.
            const vec3 expected = p.view().position(i) - velocity * (0.1f * static_cast<float>(k));
            EXPECT_NEAR(glm::distance(h.point(i, k).position, expected), 0.0f, 1e-4f) << i << " " << k;
        }
    }
}

TEST(TrailHistory, StartsFreshForNewParticlesRestartedStreamsAndAClockGoingBack) {
    Particles p;
    p.add({0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f});
    p.add({0.0f, 1.0f, 0.0f}, {1.0f, 0.0f, 0.0f});
    TrailHistory h;
    const TrailDesc d = trail_desc();
    for (int frame = 0; frame < 4; ++frame) {
        h.update(p.view(), d);
        advance(p, 0.1f);
    }
    // Particle 0 dies, a newer one (id 2) is born.
    Particles q;
    q.time = p.time;
    q.add({p.x[1], p.y[1], p.z[1]}, {1.0f, 0.0f, 0.0f});
    q.add({9.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, static_cast<float>(p.time));
    q.id = {1, 2};
    h.update(q.view(), d);
    EXPECT_EQ(h.point_count(0), 5u);
    EXPECT_EQ(h.point_count(1), 1u);

    // The same id with another birth time: the stream restarted (stop and play).
    q.birth[0] = 0.35f;
    h.update(q.view(), d);
    EXPECT_EQ(h.point_count(0), 1u);

    // The clock going back (a restored state) starts every trail over.
    advance(q, 0.1f);
    h.update(q.view(), d);
    EXPECT_EQ(h.point_count(1), 2u);
    q.time = 0.05;
    h.update(q.view(), d);
    EXPECT_EQ(h.point_count(0), 1u);
    EXPECT_EQ(h.point_count(1), 1u);
}

// 500 particles alive, the oldest dying and new ones born every frame.
struct Churn {
    Particles p;
    std::uint32_t next_id = 0;
    explicit Churn(int count) {
        for (int i = 0; i < count; ++i) born();
    }
    void born() {
        const float f = static_cast<float>(next_id);
        p.add({std::sin(f), std::cos(f), 0.0f}, {std::cos(f), 1.0f, std::sin(f)}, static_cast<float>(p.time));
        p.id.back() = next_id++;
    }
    void frame() {
        advance(p, 1.0f / 60.0f);
        for (auto* v : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.birth}) v->erase(v->begin(), v->begin() + 5);
        p.id.erase(p.id.begin(), p.id.begin() + 5);
        for (int k = 0; k < 5; ++k) born();
    }
};

TEST(TrailHistory, SteadyFramesGrowNothing) {
    Churn churn(500);
    churn.p.x.reserve(600), churn.p.y.reserve(600), churn.p.z.reserve(600);
    TrailHistory h;
    TrailStrips strips;
    RenderDesc look;
    look.trail = trail_desc(16, 0.2f, 0.01f);
    for (int frame = 0; frame < 30; ++frame) {  // warm: trails reach their length
        h.update(churn.p.view(), look.trail);
        strips.build_trails(h, churn.p.view(), look, vec3{0.0f, 0.0f, 5.0f});
        churn.frame();
    }
    const std::uint64_t history_growths = h.growths();
    const std::uint64_t strip_growths = strips.growths();
    for (int frame = 0; frame < 30; ++frame) {
        h.update(churn.p.view(), look.trail);
        strips.build_trails(h, churn.p.view(), look, vec3{0.0f, 0.0f, 5.0f});
        churn.frame();
    }
    EXPECT_EQ(h.growths(), history_growths);
    EXPECT_EQ(strips.growths(), strip_growths);
    EXPECT_EQ(strips.strips(), 495u);  // the 5 born last frame have no segment yet
}

TEST(TrailStrips, TwoVerticesAPointJoinedByTwoRepeatedOnes) {
    Particles p;
    p.add({0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f});
    p.add({0.0f, 1.0f, 0.0f}, {1.0f, 0.0f, 0.0f});
    TrailHistory h;
    TrailStrips strips;
    RenderDesc look;
    look.trail = trail_desc();
    look.trail.inherit_color = false;
    look.trail.width = 0.2f;
    look.trail.width_over_trail = {{{0.0f, 1.0f}, {1.0f, 0.0f}}};
    look.trail.opacity_over_trail = {{{0.0f, 1.0f}, {1.0f, 0.0f}}};
    look.trail.max_time = 0.4f;
    const vec3 eye{0.0f, 0.0f, 10.0f};
    for (int frame = 0; frame < 10; ++frame) {
        advance(p, 0.1f);
        h.update(p.view(), look.trail);
    }
    strips.build_trails(h, p.view(), look, eye);
    // Head (0), points 0.1 .. 0.3 s old, the tail cut at 0.4 s: 5 points each.
    ASSERT_EQ(strips.strips(), 2u);
    const auto v = strips.vertices();
    ASSERT_EQ(v.size(), 2u * 5u + 2u + 2u * 5u);
    EXPECT_EQ(v[10].position, v[9].position);   // the join repeats the last vertex
    EXPECT_EQ(v[11].position, v[12].position);  // and the next strip's first
    // Facing the eye on +z: the strip is spread along y, its full width at the head.
    EXPECT_NEAR(glm::distance(v[0].position, v[1].position), 0.2f, 1e-5f);
    EXPECT_NEAR(std::abs(v[0].position.y - v[1].position.y), 0.2f, 1e-5f);
    EXPECT_NEAR(v[0].color.w, 1.0f, 1e-6f);
    // The tail: cut 0.4 m behind the particle (1 m/s), zero width and opacity.
    EXPECT_NEAR(v[8].position.x, p.x[0] - 0.4f, 1e-4f);
    EXPECT_NEAR(glm::distance(v[8].position, v[9].position), 0.0f, 1e-5f);
    EXPECT_NEAR(v[8].color.w, 0.0f, 1e-5f);
    // In between, opacity falls along the trail.
    for (std::size_t k = 0; k + 1 < 5; ++k) EXPECT_GT(v[2 * k].color.w, v[2 * k + 2].color.w) << k;
}

TEST(TrailStrips, InheritsTheParticleColourTimesTheGradient) {
    Particles p;
    p.add({0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f});
    TrailHistory h;
    TrailStrips strips;
    RenderDesc look = test::flat_look({0.5f, 1.0f, 0.25f});
    look.trail = trail_desc();
    look.trail.color_over_trail = {{{0.0f, {1.0f, 0.5f, 1.0f}}}};
    for (int frame = 0; frame < 3; ++frame) {
        h.update(p.view(), look.trail);
        advance(p, 0.1f);
    }
    strips.build_trails(h, p.view(), look, vec3{0.0f, 0.0f, 5.0f});
    ASSERT_FALSE(strips.vertices().empty());
    EXPECT_EQ(strips.vertices()[0].color, glm::vec4(0.5f, 0.5f, 0.25f, 1.0f));
}

TEST(TrailStrips, RibbonsJoinParticlesInSpawnOrderWhateverTheColumnOrder) {
    Particles p;
    for (int i = 0; i < 6; ++i) p.add({static_cast<float>(i), 0.0f, 0.0f});
    RenderDesc look;
    look.trail.mode = TrailMode::ribbon;
    const vec3 eye{0.0f, 0.0f, 5.0f};
    TrailStrips strips;
    strips.build_ribbons(p.view(), look, eye);
    EXPECT_EQ(strips.strips(), 1u);
    const std::vector<TrailVertex> sorted(strips.vertices().begin(), strips.vertices().end());
    ASSERT_EQ(sorted.size(), 12u);
    EXPECT_NEAR(sorted[0].position.x, 5.0f, 1e-6f);  // the newest first
    EXPECT_NEAR(sorted[11].position.x, 0.0f, 1e-6f);

    Particles shuffled = p;
    for (auto* v : {&shuffled.x, &shuffled.y, &shuffled.z}) std::reverse(v->begin(), v->end());
    std::reverse(shuffled.id.begin(), shuffled.id.end());
    strips.build_ribbons(shuffled.view(), look, eye);
    ASSERT_EQ(strips.vertices().size(), sorted.size());
    for (std::size_t k = 0; k < sorted.size(); ++k) EXPECT_EQ(strips.vertices()[k].position, sorted[k].position);

    look.trail.ribbon_split = 4;  // ids 0..3 and 4..5
    strips.build_ribbons(p.view(), look, eye);
    EXPECT_EQ(strips.strips(), 2u);
    EXPECT_EQ(strips.vertices().size(), 2u * 4u + 2u + 2u * 2u);

    look.trail.ribbon_split = 0;
    p.x[3] += 2.0f;  // x = 0 1 2 5 4 5: neighbours over 1.5 m apart only between 2 and 5
    look.trail.ribbon_max_gap = 1.5f;
    strips.build_ribbons(p.view(), look, eye);
    EXPECT_EQ(strips.strips(), 2u);
}

}  // namespace
}  // namespace mote::render
