#pragma once
/// Checks an EmitterDesc against the documented ranges (docs/file-format.md).

#include <string>
#include <vector>

#include "mote/emitter_desc.hpp"
#include "mote/problem.hpp"

namespace mote {

/// Every problem found in `desc`, in field order; empty when it is valid.
/// `prefix` is put before every path (e.g. "emitter").
std::vector<Problem> validate(const EmitterDesc& desc, const std::string& prefix = "");

/// Problems of one curve or gradient (mote/curve.hpp): at most kMaxCurveKeys
/// keys, finite, t non-decreasing, values within [lo, hi]. For the core's
/// curves, the renderer's and the editor's curve widgets.
std::vector<Problem> validate(const Curve& curve, float lo, float hi, const std::string& path);
std::vector<Problem> validate(const Gradient& gradient, const std::string& path);

}  // namespace mote
