#pragma once
// Version 7's initial values per particle: spin angle, angular velocity, size
// multiplier and colour tint. Which columns an emitter stores:
//   rotation          while instantiation.rotation is enabled
//   angular_velocity  while rotation is enabled and its angular velocity random
//                     (otherwise constant_angular_velocity(): the fixed value, or 0)
//   scale (size)      while instantiation.size is enabled (a sub-emitter's child
//                     may take its parent's, so even a fixed size is stored)
//   color             while instantiation.color is enabled (packed RGBA8)
// The pool moves all of them with its particles (reserve, remove_flagged,
// PoolReorder::permute), so whatever a solver does keeps them together.

#include <cstdint>

#include "mote/emitter_desc.hpp"

namespace mote::detail {

struct EmitterInstance;

bool stores_rotation(const EmitterDesc& d);
bool stores_angular_velocity(const EmitterDesc& d);
bool stores_size(const EmitterDesc& d);
bool stores_color(const EmitterDesc& d);

/// The angular velocity of every particle while it is not stored (unit: rad/s).
float constant_angular_velocity(const EmitterDesc& d);

/// RGBA in [0, 1] to RGBA8 with red in the low byte (ParticleView::color),
/// rounded to nearest; out-of-range values are clamped.
std::uint32_t pack_rgba8(vec4 color);

/// Draws the stored initial values of the pool's particles [first, first +
/// count), whose spawn indices are instance.next_spawn + k: each from its own
/// ExtraStream, so they change no other attribute's draws.
void spawn_initial_values(EmitterInstance& instance, std::uint32_t first, std::uint32_t count);

/// What a sub-emitter's child may take from its parent; unset parts keep the
/// child's own draws.
struct InheritedValues {
    bool has_rotation = false, has_size = false, has_color = false;
    float rotation = 0.0f;      ///< rad
    float size = 1.0f;          ///< multiplier
    std::uint32_t color = ~0u;  ///< packed RGBA8
};

/// Overwrites particle `index`'s stored columns with the inherited values
/// (a column the child's emitter does not store is left alone).
void set_initial_columns(EmitterInstance& instance, std::uint32_t index, const InheritedValues& values);

/// Turns the spin angles by angular velocity x over_lifetime(age / lifetime)
/// over the update [t0, t1]. The curve is read at the update's middle age,
/// which makes the angle exact wherever the curve is linear over the update.
/// Nothing to do while rotation is off. Allocates nothing.
void rotate_particles(EmitterInstance& instance, double t0, double t1);

}  // namespace mote::detail
