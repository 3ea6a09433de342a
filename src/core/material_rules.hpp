#pragma once
// The rules of a surface's friction, for the colliders' and the particles'
// coefficients alike: both >= 0, the sliding one at most the sticking one;
// and how two materials' coefficients combine.

#include <cmath>
#include <string>

#include "mote/checker.hpp"

namespace mote::detail {

/// `prefix` ends with the dot: "physics.collider.".
inline void check_friction(Checker& c, const std::string& prefix, float static_friction, float dynamic_friction) {
    c.non_negative(prefix + "static_friction", static_friction);
    c.non_negative(prefix + "dynamic_friction", dynamic_friction);
    if (std::isfinite(static_friction) && std::isfinite(dynamic_friction) && dynamic_friction > static_friction) {
        c.fail(prefix + "dynamic_friction", "must be <= static_friction",
               format_value(dynamic_friction) + " with static_friction " + format_value(static_friction));
    }
}

/// The friction of a contact between two materials: the geometric mean
/// (Box2D's and Jolt's rule), so zero on either side is frictionless and a
/// material meeting itself keeps its coefficient.
inline float combine_friction(float a, float b) { return a == b ? a : std::sqrt(a * b); }

}  // namespace mote::detail
