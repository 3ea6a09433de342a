// Euler angles in degrees <-> quaternions (mote/io/angles.hpp).
//
// A float quaternion cannot hold every Euler triple, and converting back
// gives a triple a few units in the last place off ("29.999998"), which
// would make every saved file differ from what the user typed. So the
// writer searches the short decimal triples near the exact answer for one
// that converts back to the very same quaternion: files keep "30", and a
// desc survives desc -> file -> desc bit for bit.

#include "mote/io/angles.hpp"

#include <cmath>
#include <numbers>

namespace mote::io {
namespace {

constexpr double kDegreesToRadians = std::numbers::pi / 180.0;

double round_to_decimals(double v, int decimals) {
    const double scale = std::pow(10.0, decimals);
    return std::round(v * scale) / scale;
}

// x and z as documented, in (-180, 180]: -180 is the same angle as 180,
// which writers give instead.
vec3 in_written_range(vec3 degrees) {
    if (degrees.x == -180.0f) degrees.x = 180.0f;
    if (degrees.z == -180.0f) degrees.z = 180.0f;
    return degrees + vec3{0.0f};  // -0 reads as 0
}

bool same_quat(quat a, quat b) { return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z; }
bool same_rotation(quat a, quat b) { return same_quat(a, b) || same_quat(a, -b); }

}  // namespace

quat quat_from_euler_degrees(vec3 degrees) {
    const double hx = 0.5 * kDegreesToRadians * degrees.x;
    const double hy = 0.5 * kDegreesToRadians * degrees.y;
    const double hz = 0.5 * kDegreesToRadians * degrees.z;
    const double cx = std::cos(hx), sx = std::sin(hx);
    const double cy = std::cos(hy), sy = std::sin(hy);
    const double cz = std::cos(hz), sz = std::sin(hz);
    const double w = cx * cy * cz + sx * sy * sz;
    const double x = sx * cy * cz - cx * sy * sz;
    const double y = cx * sy * cz + sx * cy * sz;
    const double z = cx * cy * sz - sx * sy * cz;
    return quat(static_cast<float>(w), static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}

vec3 euler_degrees_from_quat(quat q) {
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    const double norm2 = w * w + x * x + y * y + z * z;
    if (!(norm2 > 0.0) || !std::isfinite(norm2)) return vec3{0.0f};
    // The homogeneous forms need no normalised input.
    const double sine_y = std::fmax(-1.0, std::fmin(1.0, 2.0 * (w * y - x * z) / norm2));
    double ex, ey, ez;
    if (std::abs(sine_y) > 1.0 - 1e-12) {
        // Gimbal lock: y = +-90 degrees and only x - z (or x + z) matters.
        // Take z = 0; then the quaternion is a rotation of x/2 in (w, x).
        ey = std::copysign(std::numbers::pi / 2.0, sine_y);
        ex = 2.0 * std::atan2(x, w);
        if (ex > std::numbers::pi) ex -= 2.0 * std::numbers::pi;
        if (ex <= -std::numbers::pi) ex += 2.0 * std::numbers::pi;
        ez = 0.0;
    } else {
        ex = std::atan2(2.0 * (w * x + y * z), w * w - x * x - y * y + z * z);
        ey = std::asin(sine_y);
        ez = std::atan2(2.0 * (w * z + x * y), w * w + x * x - y * y - z * z);
    }
    const double exact[3] = {ex / kDegreesToRadians, ey / kDegreesToRadians, ez / kDegreesToRadians};

    // Angles of -180 (atan2 gives -pi, or rounding reaches it) become 180:
    // when that changes the quaternion's last bits, the search goes on, and
    // the triple given at worst is the same rotation within a float's precision.
    for (int decimals = 0; decimals <= 6; ++decimals) {
        const vec3 candidate = in_written_range({static_cast<float>(round_to_decimals(exact[0], decimals)),
                                                 static_cast<float>(round_to_decimals(exact[1], decimals)),
                                                 static_cast<float>(round_to_decimals(exact[2], decimals))});
        if (same_rotation(quat_from_euler_degrees(candidate), q)) return candidate;
    }
    return in_written_range({static_cast<float>(exact[0]), static_cast<float>(exact[1]), static_cast<float>(exact[2])});
}

float radians_from_degrees(float degrees) { return static_cast<float>(kDegreesToRadians * degrees); }

float degrees_from_radians(float radians) {
    const double exact = radians / kDegreesToRadians;
    if (!std::isfinite(exact)) return static_cast<float>(exact);
    if (std::abs(exact) < 1e12) {
        for (int decimals = 0; decimals <= 6; ++decimals) {
            const auto candidate = static_cast<float>(round_to_decimals(exact, decimals));
            if (radians_from_degrees(candidate) == radians) return candidate;
        }
    }
    // No short decimal: try the floats around the exact value.
    float candidate = static_cast<float>(exact);
    for (int step = 0; step < 3; ++step) {
        if (radians_from_degrees(candidate) == radians) return candidate;
        candidate = std::nextafter(candidate, radians > 0 ? 0.0f : -0.0f);
    }
    candidate = static_cast<float>(exact);
    for (int step = 0; step < 3; ++step) {
        candidate = std::nextafter(candidate, radians > 0 ? INFINITY : -INFINITY);
        if (radians_from_degrees(candidate) == radians) return candidate;
    }
    return static_cast<float>(exact);
}

}  // namespace mote::io
