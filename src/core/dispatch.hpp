#pragma once
// Turning run-time switches into compile-time ones, so a kernel's inner loop
// is instantiated without the branches it does not need.

#include <type_traits>

namespace mote::detail {

/// Calls f(std::bool_constant<b>{}...) for the run-time values of `bools`.
template <class F>
decltype(auto) with_bools(F&& f) {
    return f();
}

template <class F, class... Bools>
decltype(auto) with_bools(F&& f, bool first, Bools... rest) {
    if (first) {
        return with_bools([&](auto... tail) -> decltype(auto) { return f(std::true_type{}, tail...); }, rest...);
    }
    return with_bools([&](auto... tail) -> decltype(auto) { return f(std::false_type{}, tail...); }, rest...);
}

}  // namespace mote::detail
