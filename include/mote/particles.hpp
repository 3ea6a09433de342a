#pragma once
/// Read access to one emitter's particles for a host's renderer: contiguous
/// arrays, valid until the next World::step or edit of the world.

#include <cstdint>
#include <span>

#include "mote/emitter_desc.hpp"
#include "mote/math.hpp"

namespace mote {

/// A per-particle attribute that may be stored, or constant for the whole
/// emitter (columns an emitter does not need are not stored).
struct FloatColumn {
    std::span<const float> values;  ///< empty when constant
    float constant = 0.0f;
    bool is_constant() const { return values.empty(); }
    float operator[](std::size_t i) const { return values.empty() ? constant : values[i]; }
};

/// Positions and velocities are in the simulation space: the emitter's frame
/// when `space` is local (use `transform` to place them), the world otherwise.
struct ParticleView {
    std::span<const float> x, y, z;     ///< position (unit: m)
    std::span<const float> vx, vy, vz;  ///< velocity (unit: m/s)
    /// Emitter time at which each particle was born. The age is derived from
    /// it instead of being stored and rewritten every step. (unit: s)
    std::span<const float> birth_time;
    FloatColumn lifetime;               ///< (unit: s); +infinity when infinite
    FloatColumn radius;                 ///< collider radius, 0 for points and colliderless (unit: m)
    std::span<const std::uint32_t> id;  ///< spawn index in the emitter's stream, unique until 2^32 spawns
    // Version 7, stored only while the emitter's Instantiation enables them:
    FloatColumn rotation{};       ///< spin angle (unit: rad); constant 0 when rotation is off
    FloatColumn scale{{}, 1.0f};  ///< size multiplier (Instantiation::size) of the look's scale; constant 1 when off
    /// Colour tint, linear RGBA8 packed with red in the low byte; empty when
    /// off (white). color_at() unpacks it.
    std::span<const std::uint32_t> color{};
    double time = 0.0;  ///< the emitter's clock now (unit: s)
    SimulationSpace space = SimulationSpace::global;
    Transform transform;  ///< the instance's transform

    std::size_t size() const { return x.size(); }
    float age(std::size_t i) const { return static_cast<float>(time - static_cast<double>(birth_time[i])); }
    vec3 position(std::size_t i) const { return {x[i], y[i], z[i]}; }
    vec3 velocity(std::size_t i) const { return {vx[i], vy[i], vz[i]}; }
    vec4 color_at(std::size_t i) const {
        if (color.empty()) return vec4{1.0f};
        const std::uint32_t c = color[i];
        return vec4{float(c & 0xffu), float((c >> 8) & 0xffu), float((c >> 16) & 0xffu), float(c >> 24)} / 255.0f;
    }
    /// The particle's position in the world, whatever the simulation space.
    vec3 world_position(std::size_t i) const {
        const vec3 p = position(i);
        return space == SimulationSpace::local ? transform.position + transform.orientation * p : p;
    }
};

}  // namespace mote
