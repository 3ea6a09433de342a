// falling_crates.scene.json: crates drawn from a mesh file (scenes/meshes/
// crate.obj) falling into a box and piling up, lit by embers that are each
// a light of their own random colour and intensity.

#include <cmath>

#include <gtest/gtest.h>

#include "scene_run.hpp"

namespace mote::scenes_test {
namespace {

TEST(FallingCrates, CratesDrawTheMeshFileAndStayInTheBoxLitByEmbers) {
    const std::unique_ptr<SceneRun> run = SceneRun::load("falling_crates.scene.json");
    ASSERT_TRUE(run);
    // The look's mesh was read against the scene's folder: a cube of 12 triangles, 2 m across.
    const render::RenderDesc& crates = *run->file().looks[0];
    ASSERT_EQ(crates.shape, render::ParticleShape::mesh);
    ASSERT_NE(crates.mesh.geometry, nullptr);
    EXPECT_EQ(crates.mesh.geometry->triangle_count(), 12u);
    EXPECT_FLOAT_EQ(render::unit_fit_scale(*crates.mesh.geometry), 0.5f);
    const render::LightDesc& embers = run->file().looks[1]->light;
    EXPECT_EQ(embers.mode, render::LightMode::per_particle);
    EXPECT_EQ(embers.color_source, render::LightColor::random);
    EXPECT_TRUE(embers.random_intensity);
    EXPECT_EQ(embers.subsample, 0u);  // every ember a light

    const Boundary& box = run->emitter("crates").emitter->physics.boundary;
    while (run->frame() < 240) {
        run->step();
        const ParticleView p = run->particles("crates");
        ASSERT_EQ(count_non_finite(p), 0u);
        for (std::size_t i = 0; i < p.size(); ++i) {
            const float r = p.radius[i];
            ASSERT_GE(p.y[i], box.box_min.y + r - 1e-3f);
            ASSERT_LE(std::abs(p.x[i]), box.box_max.x - r + 1e-3f);
            ASSERT_LE(std::abs(p.z[i]), box.box_max.z - r + 1e-3f);
        }
    }
    EXPECT_EQ(run->stats("crates").alive, 120u);
    EXPECT_GT(run->stats("embers").alive, 200u);                       // hundreds of lights
    EXPECT_LT(mean_world_position(run->particles("crates")).y, 0.5f);  // fallen and piled
}

}  // namespace
}  // namespace mote::scenes_test
