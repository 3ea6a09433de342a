#pragma once
/// Orientations as files and editors show them: Euler angles in degrees,
/// [x, y, z], applied in the order x, then y, then z about the fixed world
/// axes (extrinsic x-y-z, the same as intrinsic z-y'-x''):
/// q = qz * qy * qx, the convention of glm's quat(vec3) constructor.
/// Computed in double so that a float quaternion survives the trip.

#include "mote/math.hpp"

namespace mote::io {

/// The unit quaternion for Euler angles in degrees.
quat quat_from_euler_degrees(vec3 degrees);

/// Euler angles in degrees, x and z in (-180, 180], y in [-90, 90], of the
/// rotation `q` (normalised first). Chosen among equivalent triples so that
/// quat_from_euler_degrees() gives back `q` bit for bit when some short
/// decimal triple does (any orientation read from a file, or typed in an
/// editor with up to 6 decimals); otherwise the nearest one.
vec3 euler_degrees_from_quat(quat q);

/// The degrees, as short as possible, whose conversion to radians in a file
/// reader gives back `radians` exactly when any float does.
float degrees_from_radians(float radians);
/// How readers turn degrees into radians (in double, rounded once).
float radians_from_degrees(float degrees);

}  // namespace mote::io
