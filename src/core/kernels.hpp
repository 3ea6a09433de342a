#pragma once
// The view of an optional column the kernels read: the stored values, or one
// constant for every particle.

#include <cstdint>

#include "particle_pool.hpp"

namespace mote::detail {

/// An optional column as a kernel reads it: stored values, or one constant.
struct ColumnRef {
    const float* data = nullptr;
    float constant = 0.0f;
    float operator[](std::uint32_t i) const { return data != nullptr ? data[i] : constant; }
};

inline ColumnRef column_ref(const OptionalColumn& column, float constant) {
    return {column.stored ? column.data.data() : nullptr, constant};
}

}  // namespace mote::detail
