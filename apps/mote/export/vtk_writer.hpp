#pragma once
// Legacy VTK (version 3.0, ASCII) POLYDATA for ParaView: the particles as
// POINTS, one vertex cell each so they draw, and their values as POINT_DATA.

#include <string>

#include "frame.hpp"

namespace mote::cli::exporting {

/// POINTS (world positions), VERTICES, then POINT_DATA: VECTORS velocity and
/// SCALARS age, lifetime, radius (float), emitter (int: the index that the
/// title line maps to names, "emitters 0=fountain 1=sparks") and id. An
/// infinite lifetime is -1.
std::string write_vtk(const Frame& frame);

}  // namespace mote::cli::exporting
