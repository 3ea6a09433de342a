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

/// Burst or single shots with an instant in [from, to).
std::uint64_t shots_between(const EmitterDesc& desc, double from, double to);

/// Particles due between emission times `from` and `to`. `carry` holds the
/// fraction of a flow particle owed from earlier updates.
std::uint64_t particles_due(const EmitterDesc& desc, double from, double to, double& carry);

}  // namespace mote::detail
