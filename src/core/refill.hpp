#pragma once
// Buffers refilled every update: grown geometrically and never shrunk, so a
// warm world's step reuses them without touching the heap. (std::vector's
// assign allocates exactly the size asked for when it must grow, so a count
// creeping up by a few would allocate at every new maximum.)

#include <algorithm>
#include <cstddef>
#include <iterator>

namespace mote::detail {

template <class V>
void make_room(V& v, std::size_t n) {
    if (v.capacity() < n) v.reserve(std::max(n, 2 * v.capacity()));
}

/// v.assign(n, value) without an exact-size allocation.
template <class V, class T>
void refill(V& v, std::size_t n, const T& value) {
    make_room(v, n);
    v.assign(n, value);
}

/// v.assign(first, last) without an exact-size allocation.
template <class V, class It>
void refill_from(V& v, It first, It last) {
    make_room(v, static_cast<std::size_t>(std::distance(first, last)));
    v.assign(first, last);
}

}  // namespace mote::detail
