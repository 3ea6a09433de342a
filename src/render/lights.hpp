#pragma once
// The particle lights of a frame, gathered on the CPU into one array the
// shaders read as a buffer texture (light_buffer.hpp): at most kMaxLights,
// in emitter order, each with the range past which it adds nothing.

#include <cstdint>
#include <vector>

#include "mote/math.hpp"
#include "mote/render/render_desc.hpp"
#include "mote/render/renderer.hpp"

namespace mote::render {

/// One light as the shaders read it: three RGBA texels.
struct Light {
    vec3 position{0.0f};  ///< world space (unit: m)
    float range = 0.0f;   ///< beyond it the light is skipped (unit: m; may be +infinity)
    vec3 color{0.0f};     ///< colour times intensity
    float specular = 0.0f;
    vec3 attenuation{1.0f, 0.0f, 1.0f};  ///< constant, linear, quadratic
    float shininess = 32.0f;
};
static_assert(sizeof(Light) == 12 * sizeof(float), "a Light is three RGBA32F texels");

struct LightList {
    LightList() { lights.reserve(kMaxLights); }  // once: gathering never allocates
    std::vector<Light> lights;
    std::uint32_t dropped = 0;  ///< asked for past kMaxLights

    std::uint32_t count() const { return static_cast<std::uint32_t>(lights.size()); }
    void clear() {
        lights.clear();
        dropped = 0;
    }
    void add(vec3 position, vec3 color, const LightDesc& desc);
};

/// The distance at which a light of `color` (times intensity) with
/// attenuation `a` falls to kLightCutoff in its brightest channel: 0 for a
/// black light, +infinity when it never falls that far (constant attenuation).
float light_range(vec3 color, const Attenuation& a);

/// A number in [0, 1) fixed by a particle's spawn id and `salt`: the same for
/// the particle every frame, whatever the order of the pool.
float spawn_random(std::uint32_t spawn_id, std::uint32_t salt);

/// Appends the lights of one emitter (LightDesc documents the modes). With a
/// subsample of m < n alive particles, the lights sit on particles evenly
/// spread over the pool (index (k + 1/2) n / m for k < m), each scaled by
/// n / m so the ground gets the same total light however many are drawn.
void gather_lights(LightList& lights, const EmitterDraw& draw, const RenderDesc& look);

}  // namespace mote::render
