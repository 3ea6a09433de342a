#pragma once
/// Values as validation messages print them (Problem::value): the shortest
/// text that reads back as the same float, "nan" and "inf" spelled out,
/// vectors in brackets. Plain decimals from 1e-5 to 1e15 ("1000000000", not
/// "1e+09"), exponents beyond. One formatter for every library's messages.

#include <charconv>
#include <cmath>
#include <string>

#include "mote/math.hpp"

namespace mote {

inline std::string format_value(float v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buffer[64];
    const float magnitude = std::fabs(v);
    const bool plain = magnitude == 0.0f || (magnitude >= 1e-5f && magnitude < 1e15f);
    const auto result = plain ? std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed)
                              : std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

/// A double (a clock, a scene time): the shortest text that reads back as it.
inline std::string format_value(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

inline std::string format_value(vec3 v) {
    return "[" + format_value(v.x) + ", " + format_value(v.y) + ", " + format_value(v.z) + "]";
}

}  // namespace mote
