#pragma once
/// Values the thesis lets the user give either as a fixed number or as a
/// random interval drawn once per particle at spawn.

#include <cstdint>

namespace mote {

/// A float that is either fixed or drawn uniformly from [min, max] per particle.
struct FloatValue {
    enum class Mode : std::uint8_t { fixed, random };

    Mode mode = Mode::fixed;
    float value = 0.0f;  ///< used when mode == fixed
    float min = 0.0f;    ///< used when mode == random
    float max = 0.0f;    ///< used when mode == random; must be >= min

    static constexpr FloatValue fixed(float v) { return {Mode::fixed, v, v, v}; }
    static constexpr FloatValue random(float lo, float hi) { return {Mode::random, lo, lo, hi}; }

    constexpr bool is_random() const { return mode == Mode::random; }
    /// The smallest and largest value a particle can get.
    constexpr float lowest() const { return is_random() ? min : value; }
    constexpr float highest() const { return is_random() ? max : value; }
    /// The value for a uniform sample u in [0, 1).
    constexpr float at(float u) const { return is_random() ? min + (max - min) * u : value; }

    bool operator==(const FloatValue&) const = default;
};

/// A vector whose x, y and z are each fixed or random (the thesis's
/// per-dimension combinations of its initial speed).
struct Vec3Value {
    FloatValue x;
    FloatValue y;
    FloatValue z;
    bool operator==(const Vec3Value&) const = default;
};

}  // namespace mote
