#pragma once
// A RenderDesc's colour, opacity and size reduced to the three keyed curves
// the particle shader evaluates: the base colour and the "curve" source are
// folded into gradient keys, base opacity and inversion into opacity keys.
// Fixed-size arrays, so filling them every frame allocates nothing.

#include <array>
#include <cstdint>

#include "mote/render/render_desc.hpp"

namespace mote::render::detail {

struct FloatKeys {
    std::array<float, kMaxCurveKeys> t{};
    std::array<float, kMaxCurveKeys> value{};
    int count = 0;  ///< 0 evaluates to 1
};

struct ColorKeys {
    std::array<float, kMaxCurveKeys> t{};
    std::array<vec3, kMaxCurveKeys> value{};
    int count = 0;  ///< 0 evaluates to white
};

struct LookKeys {
    Driver color_driver = Driver::constant;
    DriverRange color_range;
    ColorKeys color;
    Driver opacity_driver = Driver::constant;
    DriverRange opacity_range;
    FloatKeys opacity;
    FloatKeys size;  ///< over age / lifetime
    // Version 7:
    std::array<FloatKeys, 3> size_axis;  ///< x, y, z multipliers over age / lifetime
    FloatKeys size_speed;                ///< multiplier over speed mapped through size_speed_range
    DriverRange size_speed_range;
};

/// The keys for `look`. Curves longer than kMaxCurveKeys (an invalid desc)
/// are cut to their first kMaxCurveKeys keys.
LookKeys look_keys(const RenderDesc& look);

/// Evaluates keys as the shader does (include/mote/render/curve.hpp's walk).
float evaluate(const FloatKeys& keys, float t);
vec3 evaluate(const ColorKeys& keys, float t);

}  // namespace mote::render::detail
