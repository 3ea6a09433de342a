#pragma once
// Shared by the GL tests: one headless renderer per test binary (making an
// EGL context and compiling shaders is the slow part on llvmpipe), and
// particles built by hand so a test knows exactly where they are.

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mote/render/camera.hpp"
#include "mote/render/image.hpp"
#include "mote/render/renderer.hpp"

namespace mote::render::test {

inline constexpr int kSize = 128;

/// The renderer every GL test draws with, 128x128, no multisampling (so a
/// pixel's colour is exactly what the shader wrote there).
inline HeadlessRenderer& renderer() {
    static std::string error;
    static std::unique_ptr<HeadlessRenderer> r = HeadlessRenderer::create(kSize, kSize, 1, &error);
    if (!r) {
        ADD_FAILURE() << error;
        std::abort();
    }
    return *r;
}

/// A view with nothing but the background: no ground, no debug geometry.
inline ViewDesc empty_view() {
    ViewDesc v;
    v.background = {0.0f, 0.0f, 0.0f};
    v.ground.visible = false;
    v.debug = {};
    v.debug.boundary = v.debug.spawn_shape = v.debug.ground_grid = v.debug.axes = false;
    v.camera.target = {0.0f, 0.0f, 0.0f};
    v.camera.yaw = 0.0f;
    v.camera.pitch = 0.0f;
    v.camera.distance = 5.0f;
    return v;
}

/// Columns of hand-placed particles, viewed as the simulation would show them.
struct Particles {
    std::vector<float> x, y, z, vx, vy, vz, birth;
    std::vector<std::uint32_t> id;
    float lifetime = std::numeric_limits<float>::infinity();
    float radius = 0.0f;
    double time = 0.0;
    SimulationSpace space = SimulationSpace::global;
    Transform transform;

    void add(vec3 p, vec3 v = vec3{0.0f}, float birth_time = 0.0f) {
        x.push_back(p.x), y.push_back(p.y), z.push_back(p.z);
        vx.push_back(v.x), vy.push_back(v.y), vz.push_back(v.z);
        birth.push_back(birth_time);
        id.push_back(static_cast<std::uint32_t>(id.size()));
    }
    ParticleView view() const {
        ParticleView p;
        p.x = x, p.y = y, p.z = z, p.vx = vx, p.vy = vy, p.vz = vz;
        p.birth_time = birth;
        p.lifetime.constant = lifetime;
        p.radius.constant = radius;
        p.id = id;
        p.time = time;
        p.space = space;
        p.transform = transform;
        return p;
    }
};

/// A look with a flat opaque colour and no texture falloff in the middle.
inline RenderDesc flat_look(vec3 color, Blending blending = Blending::additive, float size = 0.6f) {
    RenderDesc r;
    r.color.base = color;
    r.blending = blending;
    r.size.scale = vec3{size};
    return r;
}

inline Image draw(const ViewDesc& view, const std::vector<EmitterDraw>& emitters) {
    return renderer().render(view, emitters);
}

/// The pixel a world point lands on.
inline Rgba8 pixel_at(const Image& image, const OrbitCamera& camera, vec3 world) {
    const vec3 p = project_to_pixel(camera, world, image.width, image.height);
    return image.at(static_cast<int>(p.x), static_cast<int>(p.y));
}

inline int channel(float linear) { return static_cast<int>(linear * 255.0f + 0.5f); }

/// Compares `image` with tests/data/render/<name>.png within the tolerances
/// reference_test.cpp explains (MOTE_UPDATE_REFERENCES=1 rewrites it); on
/// failure the image is written to the temporary folder.
inline void match_reference(const std::string& name, const Image& image, double mean_tolerance = 0.5,
                            int max_tolerance = 48, int shift = 1) {
    const std::string path = std::string(MOTE_RENDER_REFERENCE_DIR) + "/" + name + ".png";
    const char* update = std::getenv("MOTE_UPDATE_REFERENCES");
    if (update != nullptr && std::string(update) == "1") {
        ASSERT_EQ(write_png(path, image), "");
        std::cout << "[ written  ] " << path << "\n";
        return;
    }
    std::string error;
    const Image expected = read_png(path, &error);
    ASSERT_FALSE(expected.empty()) << error << " (MOTE_UPDATE_REFERENCES=1 writes it)";
    const ImageDifference d = compare(image, expected, shift);
    ASSERT_TRUE(d.same_size);
    std::cout << "[ compare  ] " << name << ": mean " << d.mean << ", max " << d.max << ", " << d.differing
              << " pixels differ\n";
    if (d.mean <= mean_tolerance && d.max <= max_tolerance) return;
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mote_render_failures";
    std::filesystem::create_directories(dir);
    const std::string actual = (dir / (name + ".png")).string();
    write_png(actual, image);
    ADD_FAILURE() << name << ": mean difference " << d.mean << " (at most " << mean_tolerance << "), max " << d.max
                  << " (at most " << max_tolerance << "), " << d.differing << " pixels differ; rendered image in "
                  << actual;
}

}  // namespace mote::render::test
