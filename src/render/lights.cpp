#include "lights.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>

#include "mote/render/particle_look.hpp"

namespace mote::render {
namespace {

// Salts of spawn_random, one per random quantity of a light.
enum Salt : std::uint32_t { salt_red = 1, salt_green, salt_blue, salt_intensity };

// The colour and intensity of the light on particle i, before subsample scaling.
vec3 particle_light(const LightDesc& light, const RenderDesc& look, const ParticleView& p, std::size_t i) {
    if (light.mode == LightMode::unique) return light.color * light.intensity;
    const std::uint32_t id = i < p.id.size() ? p.id[i] : static_cast<std::uint32_t>(i);
    vec3 color = light.color;
    if (light.color_source == LightColor::particle) {
        color = color_at(look, p, i);
    } else if (light.color_source == LightColor::random) {
        const vec3 t{spawn_random(id, salt_red), spawn_random(id, salt_green), spawn_random(id, salt_blue)};
        color = glm::mix(light.color, light.color_max, t);
    }
    float intensity = light.intensity;
    if (light.random_intensity) {
        intensity += (light.intensity_max - light.intensity) * spawn_random(id, salt_intensity);
    }
    return color * intensity;
}

}  // namespace

float light_range(vec3 color, const Attenuation& a) {
    const float brightest = std::max({color.x, color.y, color.z});
    if (!(brightest > 0.0f)) return 0.0f;
    // c + l d + q d^2 = brightest / cutoff, for the positive root.
    const float target = brightest / kLightCutoff - a.constant;
    if (target <= 0.0f) return 0.0f;
    if (a.quadratic > 0.0f) {
        const float l = a.linear;
        return (-l + std::sqrt(l * l + 4.0f * a.quadratic * target)) / (2.0f * a.quadratic);
    }
    if (a.linear > 0.0f) return target / a.linear;
    return std::numeric_limits<float>::infinity();
}

float spawn_random(std::uint32_t spawn_id, std::uint32_t salt) {
    // splitmix64's finaliser over the id and salt: well mixed, no state.
    std::uint64_t z = (std::uint64_t{salt} << 32 | spawn_id) + 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return static_cast<float>(z >> 40) * 0x1.0p-24f;  // 24 bits: exactly representable, < 1
}

void LightList::add(vec3 position, vec3 color, const LightDesc& desc) {
    if (lights.size() == kMaxLights) {
        ++dropped;
        return;
    }
    const Attenuation& a = desc.attenuation;
    lights.push_back({position, light_range(color, a), color, desc.specular, vec3{a.constant, a.linear, a.quadratic},
                      desc.shininess});
}

void gather_lights(LightList& lights, const EmitterDraw& draw, const RenderDesc& look) {
    const LightDesc& light = look.light;
    const ParticleView& p = draw.particles;
    switch (light.mode) {
        case LightMode::none: return;
        case LightMode::emitter:
            lights.add(p.transform.position + p.transform.orientation * light.offset, light.color * light.intensity,
                       light);
            return;
        case LightMode::unique:
        case LightMode::per_particle: {
            const std::size_t n = p.size();
            if (n == 0) return;
            const std::size_t cap = light.subsample == 0 ? n : std::min<std::uint32_t>(light.subsample, kMaxLights);
            const std::size_t m = std::min(n, cap);
            const float share = static_cast<float>(n) / static_cast<float>(m);
            for (std::size_t k = 0; k < m; ++k) {
                const std::size_t i = m == n ? k : std::min(n - 1, (2 * k + 1) * n / (2 * m));
                lights.add(p.world_position(i), particle_light(light, look, p, i) * share, light);
            }
            return;
        }
    }
}

}  // namespace mote::render
