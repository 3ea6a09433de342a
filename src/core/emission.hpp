#pragma once
// How many particles an emitter spawns between two instants of its clock.
//
// Times here are "emission times": the emitter's clock minus its start delay.
// A cycle lasts playback.duration and restarts when looping; the spawn
// interval's on/off pattern restarts with each cycle, shifted by its offset.
// Flow counts integrate the on-time between the two instants and carry the
// fraction to the next update; burst and single count the shots whose instant
// lies in [from, to), tested with one predicate on both ends so that no shot
// is counted twice or lost between two updates.

#include <cstdint>

#include "mote/emitter_desc.hpp"

namespace mote::detail {

/// Time the interval pattern is on from emission time 0 to `t` (t >= 0).
double cumulative_on_time(const EmitterDesc& desc, double t);

/// Whether the interval pattern lets the emitter spawn at emission time `t`.
bool interval_on_at(const EmitterDesc& desc, double t);

/// Whether emission is still going at emission time `t` (false once a
/// non-looping cycle has ended).
bool emission_active_at(const EmitterDesc& desc, double t);

struct Shots {
    std::uint64_t count = 0;
    double dropped_time = 0.0;  ///< emission time past the per-update caps, not examined (unit: s)
};

/// Burst or single shots with an instant in [from, to), walking at most
/// kMaxCyclesPerUpdate cycles and kMaxShotsPerUpdate shot instants.
Shots shots_between(const EmitterDesc& desc, double from, double to);

struct Emission {
    std::uint64_t particles = 0;
    double dropped_time = 0.0;  ///< as Shots::dropped_time; 0 for flow, counted in closed form
};

/// Particles due between emission times `from` and `to`. `carry` holds the
/// fraction of a flow particle owed from earlier updates.
Emission particles_due(const EmitterDesc& desc, double from, double to, double& carry);

/// Salt of the bursts' draws (random_keyed): a shot's count and whether it fires.
inline constexpr std::uint64_t kBurstSalt = 0x4255'5253'5400ull;

/// Spawning::bursts' particles with a shot instant in [from, to): shot k of
/// burst b in cycle c is at c * duration + time + k * interval (inside the
/// cycle; k < cycles, or every such instant for cycles 0). Its count lies in
/// [count_min, count_max] and it fires with `probability`, both drawn with
/// random_keyed(key, kBurstSalt, b, c * shots + k) (shots: the burst's shots
/// per cycle), so a shot is the same however the time was cut. The instants
/// of all bursts together share the kMaxShotsPerUpdate and
/// kMaxCyclesPerUpdate caps.
Emission burst_particles(const EmitterDesc& desc, std::uint64_t key, double from, double to);

/// Shots burst `burst` makes in one whole cycle of `length` seconds.
double burst_shots_per_cycle(const Burst& burst, double length);

}  // namespace mote::detail
