// sand_heightfield.scene.json: sand poured from a point onto a heightfield
// (a gentle hill with bumps) piles on it and comes to rest: no grain ever
// under the surface, none falls through or is lost, and the pile's flank
// stands at the default material's angle of repose, as on a flat floor.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

// The surface's height at local (x, z), from the grid as docs/file-format.md
// defines it (two triangles per cell split from (i, j) to (i + 1, j + 1)),
// independently of the core's code.
float surface_height(const HeightfieldShape& h, float x, float z) {
    const float fx = (x + h.half_x()) / h.cell_x(), fz = (z + h.half_z()) / h.cell_z();
    const auto i = std::uint32_t(std::clamp(std::floor(fx), 0.0f, float(h.columns() - 2)));
    const auto j = std::uint32_t(std::clamp(std::floor(fz), 0.0f, float(h.rows() - 2)));
    const float u = fx - float(i), w = fz - float(j);
    const float a = h.height(i, j), b = h.height(i + 1, j), c = h.height(i, j + 1), d = h.height(i + 1, j + 1);
    return u >= w ? a + u * (b - a) + w * (d - b) : a + w * (c - a) + u * (d - c);
}

constexpr float kDegrees = 180.0f / std::numbers::pi_v<float>;
/// docs/physics.md, "Friction": the default material's angle of repose
/// (tests/core/sand_cone_test.cpp measures it on a flat floor).
constexpr float kDocumentedAngle = 36.0f;

struct Cone {
    float angle = 0.0f;      // of the flank from the horizontal (unit: degrees)
    float relative = 0.0f;   // of the flank from the terrain under it (unit: degrees)
    float thickness = 0.0f;  // the most sand above the terrain at a ring's top (unit: m)
    int rings = 0;           // in the fit
};

// As sand_cone_test.cpp measures a pile on a floor: the top grain of each
// ring of width `ring` around the pour axis, and the least-squares slope of
// the flank through the rings whose top stands between a quarter and three
// quarters of the pile's thickness above the terrain (the tip and the toe
// are rounded). The terrain is not flat, so thickness, not height, picks
// the flank; the slope is fitted to the tops' height (gravity sets the
// angle from the horizontal) and, for comparison, to their thickness.
template <typename Terrain>
Cone measure_cone(const ParticleView& p, vec3 axis, float ring, const Terrain& terrain) {
    struct Top {
        float y = -1e9f, above = 0.0f;
    };
    std::vector<Top> top;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const vec3 x = p.position(i);
        const auto k = std::size_t(std::hypot(x.x - axis.x, x.z - axis.z) / ring);
        if (k >= top.size()) top.resize(k + 1);
        if (x.y > top[k].y) top[k] = {x.y, x.y - terrain(x)};
    }
    Cone cone;
    for (const Top& t : top) cone.thickness = std::max(cone.thickness, t.above);
    double n = 0, sr = 0, sy = 0, sa = 0, srr = 0, sry = 0, sra = 0;
    for (std::size_t k = 0; k < top.size(); ++k) {
        if (!(top[k].above > 0.25f * cone.thickness && top[k].above < 0.75f * cone.thickness)) continue;
        const double r = (double(k) + 0.5) * ring;
        n += 1, sr += r, sy += top[k].y, sa += top[k].above, srr += r * r, sry += r * top[k].y, sra += r * top[k].above;
    }
    cone.rings = int(n);
    if (n < 3) return cone;
    const double d = n * srr - sr * sr;
    cone.angle = float(std::atan(-(n * sry - sr * sy) / d)) * kDegrees;
    cone.relative = float(std::atan(-(n * sra - sr * sa) / d)) * kDegrees;
    return cone;
}

TEST(SandHeightfield, SandPilesOnTheSurfaceAtTheAngleOfReposeAndNoneFallsThrough) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("sand_heightfield.scene.json");
    ASSERT_TRUE(run);
    const SceneCollider& hill = run->scene().colliders.at(0);
    ASSERT_EQ(hill.collider.shape, ColliderShape::heightfield);
    const HeightfieldShape& h = *hill.collider.heightfield;
    const auto gap = [&](vec3 p) {  // vertical: never less than the distance to the surface
        const vec3 q = glm::inverse(hill.transform.orientation) * (p - hill.transform.position);
        return q.y - surface_height(h, q.x, q.z);
    };
    std::uint64_t touching = 0;
    while (run->frame() < 300) {
        run->step();
        touching += run->stats("sand").collider_hits;
        const ParticleView p = run->particles("sand");
        ASSERT_EQ(count_non_finite(p), 0u);
        if (run->frame() % 10 != 0) continue;
        for (std::size_t i = 0; i < p.size(); ++i) {
            // Contacts end touching; the pile may press a grain a little past that.
            ASSERT_GT(gap(p.position(i)), p.radius[i] - 0.015f)
                << "a grain under the surface at frame " << run->frame();
        }
    }
    EXPECT_GT(touching, 200u * 100u);  // hundreds of grains on the hill every frame
    const ParticleView p = run->particles("sand");
    ASSERT_EQ(p.size(), 1600u);  // none lost
    EXPECT_EQ(run->stats("sand").killed, 0u);
    // At rest on the hill.
    EXPECT_LT(glm::length(mean_velocity(p)), 0.02f);
    double speed = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) speed += glm::length(p.velocity(i));
    EXPECT_LT(speed / double(p.size()), 0.05);

    // The grains are the default material (friction 0.6 / 0.5). The angle of
    // one pile this size moves by about 5 degrees with the seed (26 to 37 over
    // seeds 1 to 5; the scene's 17 gives 33): a change that takes it out of
    // the band is worth a look at a few seeds before the pour is retuned.
    const vec3 pour = run->emitter("sand").emitter->instantiation.shape.position;
    float radius = 0.0f;
    for (std::size_t i = 0; i < p.size(); ++i) radius += p.radius[i] / float(p.size());
    const Cone cone = measure_cone(p, pour, 2.0f * radius, [&](vec3 x) { return x.y - gap(x); });
    ASSERT_GE(cone.rings, 3) << "no flank to measure";
    EXPECT_GT(cone.thickness, 4.0f * radius) << "a pile, not a layer spread over the hill";
    EXPECT_NEAR(cone.angle, kDocumentedAngle, 0.2f * kDocumentedAngle)
        << "the flank from the terrain: " << cone.relative << " degrees, " << cone.rings << " rings, " << cone.thickness
        << " m thick";
}

}  // namespace
}  // namespace mote::scenes_test
