#pragma once
// Counter-based randomness: a particle's random values are a pure function of
// (emitter seed, spawn index, attribute). Nothing is carried from one draw to
// the next, so values cannot depend on the number of threads, on how a frame
// was cut into updates, or on which other attributes the emitter samples.
// The mixer is splitmix64's finaliser (Steele, Lea and Flood, 2014), which
// passes BigCrush on consecutive counters.

#include <cstdint>

namespace mote::detail {

enum class RandomStream : std::uint32_t {
    lifetime,
    shape_a,
    shape_b,
    shape_c,
    velocity_x,
    velocity_y,
    velocity_z,
    mass,
    radius,
    restitution,
    count,
};

constexpr std::uint64_t mix64(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

constexpr std::uint64_t random_bits(std::uint64_t seed, std::uint64_t spawn_index, RandomStream stream) {
    const std::uint64_t key = mix64(seed + 0x9E3779B97F4A7C15ull);
    const std::uint64_t counter =
        spawn_index * static_cast<std::uint64_t>(RandomStream::count) + static_cast<std::uint64_t>(stream);
    return mix64(key ^ mix64(counter + 0x632BE59BD9B4E019ull));
}

/// A float uniform in [0, 1): the top 24 bits, so every value is exact.
constexpr float random_unit(std::uint64_t seed, std::uint64_t spawn_index, RandomStream stream) {
    return static_cast<float>(random_bits(seed, spawn_index, stream) >> 40) * (1.0f / 16777216.0f);
}

}  // namespace mote::detail

namespace mote::detail {

/// Version 7's draws. They live in a stream of their own (another key, their
/// own counter), so that adding them changed none of the values above: every
/// scene of before keeps its particles bit for bit. Append only.
enum class ExtraStream : std::uint32_t {
    direction_a,  ///< randomize: the random direction
    direction_b,
    speed,             ///< along_shape's speed
    shape_d,           ///< shapes needing a fourth number (a mesh's triangle, a box edge)
    rotation,          ///< initial angle
    angular_velocity,  ///< initial angular velocity
    size,              ///< initial size
    color,             ///< initial colour's blend
    distance_a,        ///< rate over distance: spare draws for the path
    count,
};

/// A float uniform in [0, 1) from version 7's stream.
constexpr float random_extra(std::uint64_t seed, std::uint64_t spawn_index, ExtraStream stream) {
    const std::uint64_t key = mix64(seed ^ 0xA0761D6478BD642Full);
    const std::uint64_t counter =
        spawn_index * static_cast<std::uint64_t>(ExtraStream::count) + static_cast<std::uint64_t>(stream);
    return static_cast<float>(mix64(key ^ mix64(counter + 0xE7037ED1A0B428DBull)) >> 40) * (1.0f / 16777216.0f);
}

/// A float uniform in [0, 1) keyed by anything but a spawn index: a burst's
/// shot (burst, cycle, shot) or a sub-emitter's event (parent particle, event
/// kind, child link). `salt` separates the uses; `a`, `b` are the counters.
constexpr float random_keyed(std::uint64_t seed, std::uint64_t salt, std::uint64_t a, std::uint64_t b) {
    const std::uint64_t key = mix64(seed ^ mix64(salt + 0x8EBC6AF09C88C6E3ull));
    return static_cast<float>(mix64(key ^ mix64(a * 0x9E3779B97F4A7C15ull + mix64(b + 1))) >> 40) *
           (1.0f / 16777216.0f);
}

/// Salt that gives each instance of a shared desc its own stream.
constexpr std::uint64_t mix_ordinal(std::uint64_t ordinal) { return mix64(ordinal * 0xD1B54A32D192ED03ull + 1); }

}  // namespace mote::detail
