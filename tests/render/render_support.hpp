#pragma once
// Shared by the GL tests: one headless renderer per test binary (making an
// EGL context and compiling shaders is the slow part on llvmpipe), and
// particles built by hand so a test knows exactly where they are.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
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

/// The sRGB transfer curve (IEC 61966-2-1) of a linear value in [0, 1].
inline float srgb_encode(float linear) {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

/// The 8-bit level a linear value is written as by the default output (sRGB).
inline int channel(float linear) { return static_cast<int>(srgb_encode(linear) * 255.0f + 0.5f); }
/// The level with the output's sRGB curve off (OutputDesc::srgb = false).
inline int linear_channel(float linear) { return static_cast<int>(std::clamp(linear, 0.0f, 1.0f) * 255.0f + 0.5f); }

/// A PNG of one opaque colour, written once into the temporary folder: a
/// texture that leaves a quad's colour exactly as the look says.
inline const std::string& opaque_white_png() {
    static const std::string path = [] {
        Image white(8, 8);
        std::fill(white.pixels.begin(), white.pixels.end(), std::uint8_t{255});
        const std::string file = (std::filesystem::temp_directory_path() / "mote_test_white.png").string();
        if (!write_png(file, white).empty()) ADD_FAILURE() << "cannot write " << file;
        return file;
    }();
    return path;
}

/// flat_look with the opaque texture: the quad is its colour edge to edge.
inline RenderDesc opaque_look(vec3 color, Blending blending = Blending::alpha, float size = 0.6f) {
    RenderDesc r = flat_look(color, blending, size);
    r.texture.kind = TextureDesc::Kind::png;
    r.texture.path = opaque_white_png();
    return r;
}

}  // namespace mote::render::test
