#pragma once
// CSV (RFC 4180) for spreadsheets and pandas: a header row, then one row per
// particle of every emitter, the emitter's name in the first column.

#include <string>

#include "frame.hpp"

namespace mote::cli::exporting {

/// "emitter,id,x,y,z,vx,vy,vz,age,lifetime,radius", then the rows; an infinite
/// lifetime is "inf" (pandas and spreadsheets read it as infinity).
std::string write_csv(const Frame& frame);

}  // namespace mote::cli::exporting
