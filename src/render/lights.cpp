#include "lights.hpp"

#include <algorithm>

#include "mote/render/particle_look.hpp"

namespace mote::render {

void LightList::add(vec3 p, vec3 c, const Attenuation& a) {
    if (count == kMaxLights) {
        ++dropped;
        return;
    }
    position[count] = p;
    color[count] = c;
    attenuation[count] = {a.constant, a.linear, a.quadratic};
    ++count;
}

void gather_lights(LightList& lights, const EmitterDraw& draw, const RenderDesc& look) {
    const LightDesc& light = look.light;
    const ParticleView& p = draw.particles;
    switch (light.mode) {
        case LightMode::none: return;
        case LightMode::emitter:
            lights.add(p.transform.position + p.transform.orientation * light.offset, light.color * light.intensity,
                       light.attenuation);
            return;
        case LightMode::per_particle: {
            const std::size_t n = p.size();
            const std::size_t m = std::min<std::size_t>(n, std::clamp<std::uint32_t>(light.max_lights, 1, kMaxLights));
            if (m == 0) return;
            const float share = light.intensity * static_cast<float>(n) / static_cast<float>(m);
            for (std::size_t k = 0; k < m; ++k) {
                const std::size_t i = std::min(n - 1, (2 * k + 1) * n / (2 * m));
                const vec3 color = light.use_particle_color ? color_at(look, p, i) : light.color;
                lights.add(p.world_position(i), color * share, light.attenuation);
            }
            return;
        }
    }
}

}  // namespace mote::render
