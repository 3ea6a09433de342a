#pragma once
// Structure of arrays: one contiguous column per attribute, so each phase of an
// update streams through exactly the data it needs. Columns for values that are
// fixed for the whole emitter (lifetime, mass, radius, restitution) exist only
// while the desc makes them random; otherwise the constant is used.
// Capacity grows geometrically outside the hot loops and never shrinks while
// the emitter plays, so a warm emitter allocates nothing per update.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace mote::detail {

/// A column that is stored only while its attribute varies per particle.
struct OptionalColumn {
    bool stored = false;
    std::vector<float> data;
};

/// The same for whole numbers: version 7's colour tint, packed RGBA8.
struct OptionalUintColumn {
    bool stored = false;
    std::vector<std::uint32_t> data;
};

struct ParticlePool {
    std::uint32_t size = 0;

    std::vector<float> x, y, z;
    std::vector<float> vx, vy, vz;
    std::vector<float> birth_time;
    std::vector<std::uint32_t> id;

    OptionalColumn lifetime;
    OptionalColumn inv_mass;
    OptionalColumn radius;
    OptionalColumn restitution;
    // Version 7's initial values (initial_columns.hpp says when each is stored).
    OptionalColumn rotation;          // spin angle (rad)
    OptionalColumn angular_velocity;  // rad/s
    OptionalColumn scale;             // size multiplier (Instantiation::size)
    OptionalUintColumn color;         // tint, RGBA8 with red in the low byte
    /// Children each particle has made (SubEmitterDesc::max_per_parent), as
    /// exact whole floats: stored only while a capped collision link needs it.
    OptionalColumn sub_spawned;

    std::uint32_t capacity() const { return static_cast<std::uint32_t>(x.size()); }

    /// Makes room for at least `needed` particles (never more than `limit`).
    void reserve(std::uint32_t needed, std::uint32_t limit);

    /// Adds or drops an optional column; a new column is filled with `fill`.
    void set_stored(OptionalColumn& column, bool stored, float fill);
    void set_stored(OptionalUintColumn& column, bool stored, std::uint32_t fill);

    /// The optional float columns, for the loops that treat them alike.
    std::array<OptionalColumn*, 8> float_columns() {
        return {&lifetime, &inv_mass, &radius, &restitution, &rotation, &angular_velocity, &scale, &sub_spawned};
    }
    std::array<const OptionalColumn*, 8> float_columns() const {
        return {&lifetime, &inv_mass, &radius, &restitution, &rotation, &angular_velocity, &scale, &sub_spawned};
    }

    /// Removes every particle whose flag is set, keeping the order of the rest.
    /// Returns how many were removed.
    std::uint32_t remove_flagged(std::span<const std::uint8_t> flags);

    /// Frees everything.
    void clear();
};

}  // namespace mote::detail
