#pragma once

#include <cstdint>

#include "emitter_instance.hpp"

namespace mote::detail {

/// Appends `count` particles born at `birth_time` (emitter clock). The caller
/// has already limited `count` to the room left under max particles.
void spawn_particles(EmitterInstance& instance, std::uint32_t count, float birth_time);

}  // namespace mote::detail
