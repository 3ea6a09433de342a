#pragma once
/// Piecewise-linear keyed curves: the one definition the core (velocity, speed
/// limit and spin over a lifetime), the renderer (on the CPU and, key for key,
/// in its shaders) and the editor evaluate. Header-only and GL-free.
///
/// A curve maps a parameter t (usually normalised to [0, 1]: a particle's age
/// over its lifetime, or a distance or speed mapped through a range) to a
/// value. Keys are sorted by t; two keys at the same t make a step. Outside
/// the keys the curve holds its end values. An empty curve is the constant 1
/// (no change), which is what every multiplier in RenderDesc and EmitterDesc wants.

#include <cstddef>
#include <vector>

#include "mote/math.hpp"  // glm, configured as the core uses it

namespace mote {

/// The most keys a curve or gradient may have: the shaders evaluate them from
/// fixed-size uniform arrays. validate() enforces it.
inline constexpr std::size_t kMaxCurveKeys = 16;

struct CurveKey {
    float t = 0.0f;      ///< parameter of the key (usually 0 .. 1)
    float value = 1.0f;  ///< value at t
    bool operator==(const CurveKey&) const = default;
};

struct Curve {
    std::vector<CurveKey> keys;  ///< sorted by t (non-decreasing); at most kMaxCurveKeys
    bool operator==(const Curve&) const = default;
};

struct GradientKey {
    float t = 0.0f;
    glm::vec3 color{1.0f};  ///< linear RGB, 0 .. 1 (more makes additive glow brighter)
    bool operator==(const GradientKey&) const = default;
};

struct Gradient {
    std::vector<GradientKey> keys;  ///< sorted by t (non-decreasing); at most kMaxCurveKeys
    bool operator==(const Gradient&) const = default;
};

namespace curve_detail {

/// The shared walk over sorted keys: index of the segment's first key and the
/// blend towards the next. Mirrored line by line in the particle shader
/// (src/render/shaders/particle.vert): change both together.
struct Segment {
    std::size_t index = 0;
    float blend = 0.0f;  ///< 0 .. 1 towards keys[index + 1]
};

template <class Key>
Segment find_segment(const std::vector<Key>& keys, float t) {
    const std::size_t n = keys.size();
    if (n == 1 || !(t > keys.front().t)) return {0, 0.0f};  // also catches NaN
    if (t >= keys.back().t) return {n - 1, 0.0f};
    std::size_t i = 0;
    while (i + 2 < n && t >= keys[i + 1].t) ++i;
    const float span = keys[i + 1].t - keys[i].t;
    return {i, span > 0.0f ? (t - keys[i].t) / span : 1.0f};
}

}  // namespace curve_detail

/// The curve's value at t: 1 when empty, the end values outside the keys,
/// linear in between.
inline float evaluate(const Curve& curve, float t) {
    if (curve.keys.empty()) return 1.0f;
    const curve_detail::Segment s = curve_detail::find_segment(curve.keys, t);
    const float a = curve.keys[s.index].value;
    if (s.blend == 0.0f) return a;
    const float b = curve.keys[s.index + 1].value;
    return a + (b - a) * s.blend;
}

/// The gradient's colour at t: white when empty, as evaluate(Curve) otherwise.
inline glm::vec3 evaluate(const Gradient& gradient, float t) {
    if (gradient.keys.empty()) return glm::vec3{1.0f};
    const curve_detail::Segment s = curve_detail::find_segment(gradient.keys, t);
    const glm::vec3 a = gradient.keys[s.index].color;
    if (s.blend == 0.0f) return a;
    const glm::vec3 b = gradient.keys[s.index + 1].color;
    return a + (b - a) * s.blend;
}

}  // namespace mote
