// The CPU side of the particle shader's colour, opacity and size. Both sides
// work from LookKeys, so the GPU and this code cannot drift apart in how
// they fold a RenderDesc, only in the arithmetic of a key walk that is
// written the same way twice (here through curve.hpp, and in particle_shaders.cpp).

#include "mote/render/particle_look.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "look_keys.hpp"

namespace mote::render {
namespace detail {
namespace {

template <class Keys, class Source, class Fold>
void fill(Keys& out, const Source& keys, Fold fold) {
    const std::size_t n = std::min(keys.size(), kMaxCurveKeys);
    out.count = static_cast<int>(n);
    for (std::size_t i = 0; i < n; ++i) {
        out.t[i] = keys[i].t;
        out.value[i] = fold(keys[i]);
    }
}

// The key walk of curve.hpp over the arrays.
template <class Keys>
Segment segment(const Keys& keys, float t) {
    const std::size_t n = static_cast<std::size_t>(keys.count);
    if (n == 1 || !(t > keys.t[0])) return {0, 0.0f};
    if (t >= keys.t[n - 1]) return {n - 1, 0.0f};
    std::size_t i = 0;
    while (i + 2 < n && t >= keys.t[i + 1]) ++i;
    const float span = keys.t[i + 1] - keys.t[i];
    return {i, span > 0.0f ? (t - keys.t[i]) / span : 1.0f};
}

}  // namespace

LookKeys look_keys(const RenderDesc& look) {
    LookKeys k;
    const ColorDesc& color = look.color;
    k.color_driver = color.driver;
    k.color_range = color.range;
    // A constant colour, and a curve without keys, are the base colour alone.
    const bool base_only =
        color.driver == Driver::constant || (color.source != ColorSource::gradient && color.curve.keys.empty());
    if (base_only) {
        k.color.count = 1;
        k.color.value[0] = color.base;
    } else if (color.source == ColorSource::gradient) {
        fill(k.color, color.gradient.keys, [](const GradientKey& g) { return g.color; });
    } else {
        fill(k.color, color.curve.keys, [&](const CurveKey& c) { return color.base * c.value; });
    }

    const OpacityDesc& opacity = look.opacity;
    k.opacity_driver = opacity.driver;
    k.opacity_range = opacity.range;
    auto fold_opacity = [&](float v) { return opacity.invert ? 1.0f - opacity.base * v : opacity.base * v; };
    if (opacity.driver == Driver::constant || opacity.curve.keys.empty()) {
        k.opacity.count = 1;
        k.opacity.value[0] = fold_opacity(1.0f);
    } else {
        fill(k.opacity, opacity.curve.keys, [&](const CurveKey& c) { return fold_opacity(c.value); });
    }

    auto value = [](const CurveKey& c) { return c.value; };
    fill(k.size, look.size.over_lifetime.keys, value);
    fill(k.size_axis[0], look.size.over_lifetime_x.keys, value);
    fill(k.size_axis[1], look.size.over_lifetime_y.keys, value);
    fill(k.size_axis[2], look.size.over_lifetime_z.keys, value);
    fill(k.size_speed, look.size.by_speed.keys, value);
    k.size_speed_range = look.size.speed_range;
    return k;
}

float evaluate(const FloatKeys& keys, float t) {
    if (keys.count == 0) return 1.0f;
    const Segment s = segment(keys, t);
    const float a = keys.value[s.index];
    if (s.blend == 0.0f) return a;
    return a + (keys.value[s.index + 1] - a) * s.blend;
}

vec3 evaluate(const ColorKeys& keys, float t) {
    if (keys.count == 0) return vec3{1.0f};
    const Segment s = segment(keys, t);
    const vec3 a = keys.value[s.index];
    if (s.blend == 0.0f) return a;
    return a + (keys.value[s.index + 1] - a) * s.blend;
}

}  // namespace detail

namespace {

float lifetime_parameter(const ParticleView& p, std::size_t i) {
    const float lifetime = p.lifetime[i];
    if (!(lifetime > 0.0f) || std::isinf(lifetime)) return 0.0f;
    return std::clamp(p.age(i) / lifetime, 0.0f, 1.0f);
}

float mapped(float x, const DriverRange& range) {
    return std::clamp((x - range.from) / (range.to - range.from), 0.0f, 1.0f);
}

}  // namespace

float driver_parameter(Driver driver, const DriverRange& range, const ParticleView& p, std::size_t i) {
    switch (driver) {
        case Driver::constant: return 0.0f;
        case Driver::lifetime: return lifetime_parameter(p, i);
        case Driver::distance: return mapped(glm::length(p.world_position(i) - p.transform.position), range);
        case Driver::speed: return mapped(glm::length(p.velocity(i)), range);
    }
    return 0.0f;
}

vec3 color_at(const RenderDesc& look, const ParticleView& p, std::size_t i) {
    const detail::LookKeys k = detail::look_keys(look);
    const vec3 color = detail::evaluate(k.color, driver_parameter(k.color_driver, k.color_range, p, i));
    return p.color.empty() ? color : color * vec3(p.color_at(i));
}

float opacity_at(const RenderDesc& look, const ParticleView& p, std::size_t i) {
    const detail::LookKeys k = detail::look_keys(look);
    const float opacity =
        std::clamp(detail::evaluate(k.opacity, driver_parameter(k.opacity_driver, k.opacity_range, p, i)), 0.0f, 1.0f);
    return p.color.empty() ? opacity : opacity * p.color_at(i).w;
}

vec3 size_at(const RenderDesc& look, const ParticleView& p, std::size_t i) {
    const detail::LookKeys k = detail::look_keys(look);
    const float life = lifetime_parameter(p, i);
    vec3 size = look.size.scale * detail::evaluate(k.size, life);
    const float radius = p.radius[i];
    if (look.size.by_collider && radius > 0.0f) size *= 2.0f * radius;
    size *= vec3{detail::evaluate(k.size_axis[0], life), detail::evaluate(k.size_axis[1], life),
                 detail::evaluate(k.size_axis[2], life)};
    size *= detail::evaluate(k.size_speed, mapped(glm::length(p.velocity(i)), k.size_speed_range));
    return size * p.scale[i];
}

float rotation_at(const RenderDesc& look, const ParticleView& p, std::size_t i) {
    return look.orientation.mode == Orientation::velocity ? 0.0f : p.rotation[i];
}

vec3 spin_axis_at(const RenderDesc& look, const ParticleView& p, std::size_t i) {
    const OrientationDesc& o = look.orientation;
    if (look.shape == ParticleShape::quad) return {0.0f, 0.0f, 1.0f};
    if (o.random_spin_axis) return random_spin_axis(i < p.id.size() ? p.id[i] : 0u);
    const float length = glm::length(o.spin_axis);
    return length > 0.0f ? o.spin_axis / length : vec3{0.0f, 0.0f, 1.0f};
}

vec3 random_spin_axis(std::uint32_t id) {
    const std::uint32_t h1 = hash_id(id);
    const std::uint32_t h2 = hash_id(h1 ^ 0x9e3779b9u);
    const float z = 2.0f * (float(h1 >> 8) * (1.0f / 16777216.0f)) - 1.0f;
    const float phi = 6.28318530718f * (float(h2 >> 8) * (1.0f / 16777216.0f));
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    return {r * std::cos(phi), r * std::sin(phi), z};
}

}  // namespace mote::render
