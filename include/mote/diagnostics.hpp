#pragma once
/// Measurements of a simulation's quality, for benchmarks, tests and tools:
/// how deep touching particles overlap, and how much energy they hold.

#include <cstdint>

#include "mote/world.hpp"

namespace mote {

struct ContactStats {
    std::uint64_t touching_pairs = 0;
    /// Overlap of a touching pair, r_a + r_b - distance, as a fraction of
    /// their mean radius; mean and maximum over the touching pairs.
    double mean_overlap = 0.0;
    double max_overlap = 0.0;
};

/// Every touching pair of an emitter's sphere colliders (a grid search: fast
/// enough for millions of particles).
ContactStats contact_stats(const World& world, EmitterId id);

struct EnergyStats {
    double kinetic = 0.0;    ///< sum of m v^2 / 2 (unit: J)
    double potential = 0.0;  ///< sum of m g y for the emitter's gravity (unit: J)
    double total() const { return kinetic + potential; }
};

/// Kinetic and gravitational potential energy of an emitter's particles, in the world frame.
EnergyStats energy_stats(const World& world, EmitterId id);

}  // namespace mote
