#pragma once
// The particle lights of a frame, gathered on the CPU into the fixed arrays
// the ground shader reads: at most kMaxLights, in emitter order.

#include <array>
#include <cstdint>
#include <span>

#include "mote/math.hpp"
#include "mote/render/render_desc.hpp"
#include "mote/render/renderer.hpp"

namespace mote::render {

struct LightList {
    std::array<vec3, kMaxLights> position{};     ///< world space (unit: m)
    std::array<vec3, kMaxLights> color{};        ///< colour times intensity
    std::array<vec3, kMaxLights> attenuation{};  ///< constant, linear, quadratic
    std::uint32_t count = 0;
    std::uint32_t dropped = 0;  ///< asked for past kMaxLights

    void clear() { count = dropped = 0; }
    void add(vec3 p, vec3 c, const Attenuation& a);
};

/// Appends the lights of one emitter. Per-particle lights take particles
/// evenly spread over the pool (index (k + 1/2) n / m for k < m), each scaled
/// by n / m so the ground gets the same total light however many are drawn.
void gather_lights(LightList& lights, const EmitterDraw& draw, const RenderDesc& look);

}  // namespace mote::render
