#pragma once
// The grid solver's position and velocity passes over one layer's pairs, in
// batches of kBatch (pair_lists.hpp): a batch whose pairs share no particle
// is computed in SIMD lanes (AVX2 when the CPU has it, else SSE2), any other
// pair by pair. The result is the same as the pairs one at a time in the
// layer's order, whatever the instruction set.

#include <cstdint>

#include "solvers/pair_lists.hpp"
#include "solvers/solver.hpp"

namespace mote::detail {

/// Gauss-Seidel position pass over `l` (`first`: the substep's first, which
/// writes every `incoming`); returns the pairs touching.
template <class T, bool First>
std::uint32_t solve_batched_positions(CollisionParticles& p, const LayerPairs& l, float* incoming);

/// Velocity pass over `l`.
template <class T>
void solve_batched_velocities(CollisionParticles& p, const LayerPairs& l, const float* incoming);

}  // namespace mote::detail
