#pragma once
// The per-particle phases of an update, written as flat loops over the pool's
// columns. Each phase reads and writes only the columns it needs.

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

/// Semi-implicit (symplectic) Euler: v += a dt, then x += v dt with the new v.
/// It keeps orbits and bounces from gaining energy, unlike explicit Euler.
void integrate(ParticlePool& pool, vec3 acceleration, float dt);

/// Flags particles whose age has reached their lifetime. Returns how many.
std::uint32_t flag_expired(const ParticlePool& pool, ColumnRef lifetime, float now, std::span<std::uint8_t> dead);

/// Keeps live particles inside the boundary, or flags those outside it for a
/// kill boundary. Returns the number of particles that touched it.
/// Hits closing slower than `restitution_threshold` do not bounce.
std::uint32_t apply_boundary(ParticlePool& pool, const Boundary& boundary, ColumnRef radius,
                             float restitution_threshold, std::span<std::uint8_t> dead);

}  // namespace mote::detail
