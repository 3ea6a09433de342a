#pragma once
/// The renderer's names for the core's keyed curves (mote/curve.hpp), which
/// moved there in version 7 when the simulation began to read curves too.

#include "mote/curve.hpp"

namespace mote::render {

using mote::Curve;
using mote::CurveKey;
using mote::evaluate;
using mote::Gradient;
using mote::GradientKey;
using mote::kMaxCurveKeys;

namespace detail {
using mote::curve_detail::find_segment;
using mote::curve_detail::Segment;
}  // namespace detail

}  // namespace mote::render
