#pragma once

#include <cstdint>

#include "emitter_instance.hpp"

namespace mote::detail {

/// Appends `count` particles born at `birth_time` (emitter clock). The caller
/// has already limited `count` to the room left under max particles.
void spawn_particles(EmitterInstance& instance, std::uint32_t count, float birth_time);

/// Rate over distance's particles: the emitter moved from `from` to its
/// transform's position over the emitter clock's [t0, t1]. Particle j
/// (0-based) is placed at fraction first + j * spacing of the path, its
/// shape sampled around that point, and born at that fraction of the
/// interval, so a fast emitter leaves an even trail.
struct SpawnPath {
    vec3 from{0.0f};  // world space (unit: m)
    double first = 0.0, spacing = 0.0;
    double t0 = 0.0, t1 = 0.0;
};
void spawn_along(EmitterInstance& instance, std::uint32_t count, const SpawnPath& path);

}  // namespace mote::detail
