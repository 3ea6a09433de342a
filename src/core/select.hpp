#pragma once
// Minimum and maximum by value, for the vectorised kernels: std::min and
// std::max take and return references, which keeps GCC from turning the
// selects inside a loop into vector blends ("control flow in loop"). Same
// results as std::min / std::max, NaN and signed zeros included.

namespace mote::detail {

inline float lesser(float a, float b) { return b < a ? b : a; }
inline float greater(float a, float b) { return a < b ? b : a; }

}  // namespace mote::detail
