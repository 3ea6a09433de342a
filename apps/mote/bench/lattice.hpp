#pragma once
// Benchmark worlds start from exact arrangements (a lattice, a random cloud)
// rather than waiting for an emitter to fill them: the particles are written
// through WorldState, the same path as a snapshot.

#include <cstdint>
#include <vector>

#include "mote/mote.hpp"

namespace mote::bench {

struct Placement {
    std::vector<vec3> positions;
    std::vector<vec3> velocities;  // empty: at rest
};

/// n particles on a cubic lattice of `spacing`, `columns` x ... x `columns`
/// per layer, layer after layer upwards from `origin` (the lowest corner).
Placement lattice(std::uint32_t n, std::uint32_t columns, float spacing, vec3 origin, float jitter, std::uint64_t seed);

/// n particles uniformly inside [lo, hi].
Placement cloud(std::uint32_t n, vec3 lo, vec3 hi, std::uint64_t seed);

/// Room for n resting sphere colliders of radius r that collide with each other,
/// in a box boundary from `box_min` to `box_max`, spawning nothing by themselves.
EmitterDesc sphere_pile_desc(std::uint32_t n, float r, float restitution, vec3 box_min, vec3 box_max);

/// Adds an instance of `desc` with exactly `placement`'s particles, playing.
EmitterId place(World& world, const EmitterDesc& desc, const Placement& placement);

}  // namespace mote::bench
