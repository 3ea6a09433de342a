#pragma once
/// The rules of a WorldState: what World::restore_state, io::resume and
/// `mote validate` all check (src/core/validate_state.cpp).

#include <string>
#include <vector>

#include "mote/validate.hpp"
#include "mote/world_state.hpp"

namespace mote {

/// The latest clock or accumulator a state may hold (unit: s): 31 years, far
/// past any run, and where a double still resolves a step of a microsecond.
inline constexpr double kMaxStateTime = 1e9;

/// The largest position coordinate (unit: m) or velocity component (unit:
/// m/s) a restored particle may hold: far past any scene, and small enough
/// that the contact passes' squared distances stay finite in float (2e15
/// squared, three times, is 1.2e31 < 3.4e38).
inline constexpr float kMaxStateMagnitude = 1e15f;

/// Every problem that keeps `state` from being restored, with paths as in a
/// snapshot after `prefix` ("state" gives "state.emitters[0].particles.x[17]"):
/// column sizes; finite positions, velocities, transforms and times; clocks
/// and the accumulator in [0, kMaxStateTime]; birth times in [0, clock];
/// lifetimes > 0, radii and inverse masses >= 0; unique ids below
/// next_spawn; no more particles than the active desc's max_particles, its
/// optional columns stored as it says; the active desc valid; collider poses
/// finite with unit orientations. A state that
/// World::capture_state() returned always passes. World::restore_state and
/// io::resume refuse any state this refuses: this is the one list of rules.
std::vector<Problem> validate(const WorldState& state, const std::string& prefix = "");

}  // namespace mote
