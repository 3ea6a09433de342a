#pragma once
// PLY (ASCII 1.0) point clouds for Blender and MeshLab: one vertex per
// particle, no faces.

#include <string>

#include "frame.hpp"

namespace mote::cli::exporting {

/// Vertex properties x, y, z, vx, vy, vz, age, lifetime, radius (float),
/// emitter (int: the emitter's index, named by a "comment emitter K NAME"
/// header line) and id (uint). PLY has no infinity: an infinite lifetime is -1.
std::string write_ply(const Frame& frame);

}  // namespace mote::cli::exporting
