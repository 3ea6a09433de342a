#pragma once
// The boundary kernel applied between collision passes, and the view of an
// optional column the kernels read (integration and ageing live in the fused
// pass, free_update.cpp).

#include <cstdint>
#include <span>

#include "mote/emitter_desc.hpp"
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

/// Keeps live particles inside the boundary, or flags those outside it for a
/// kill boundary. Returns the number of particles that touched it.
/// Hits closing slower than `restitution_threshold` do not bounce.
std::uint32_t apply_boundary(ParticlePool& pool, const Boundary& boundary, ColumnRef radius,
                             float restitution_threshold, std::span<std::uint8_t> dead);

}  // namespace mote::detail
