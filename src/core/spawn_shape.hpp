#pragma once
// Spawn positions: a sample of the spawn shape, in the emitter's frame,
// from three uniform numbers in [0, 1). Every shape is sampled uniformly over
// its area or volume (radii use square and cube roots) so that dense shapes
// do not clump at their centre.

#include "mote/emitter_desc.hpp"

namespace mote::detail {

vec3 sample_spawn_shape(const SpawnShape& shape, float a, float b, float c);

/// A rotation taking +y to `normal` (normalised here; must be non-zero).
quat rotation_from_up(vec3 normal);

}  // namespace mote::detail
