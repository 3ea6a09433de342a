#pragma once
// One exported frame: every emitter's particles, read where they lie in the
// world's columns, with what each writer needs per particle.

#include <charconv>
#include <cstdint>
#include <string>
#include <vector>

#include "mote/mote.hpp"

namespace mote::cli::exporting {

struct EmitterParticles {
    std::string name;
    ParticleView view;  ///< valid until the world steps again
};

struct Frame {
    std::int64_t frame = 0;                  ///< frames stepped so far
    double time = 0.0;                       ///< the scene clock (unit: s)
    std::vector<EmitterParticles> emitters;  ///< in scene order: index k is emitter k

    std::uint64_t size() const {
        std::uint64_t n = 0;
        for (const EmitterParticles& e : emitters) n += e.view.size();
        return n;
    }
};

/// One particle as every format writes it: world space, whatever the
/// emitter's simulation space. Lifetime is +infinity when infinite.
struct Row {
    vec3 position;                ///< (unit: m)
    vec3 velocity;                ///< (unit: m/s)
    float age, lifetime, radius;  ///< (unit: s, s, m)
    std::uint32_t id;
};

inline Row row(const ParticleView& v, std::size_t i) {
    const vec3 velocity = v.space == SimulationSpace::local ? v.transform.orientation * v.velocity(i) : v.velocity(i);
    return {v.world_position(i), velocity, v.age(i), v.lifetime[i], v.radius[i], v.id[i]};
}

/// Appends the shortest text that reads back as `value`: files keep floats exactly.
inline void append_number(std::string& out, float value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr);
}

inline void append_number(std::string& out, std::uint64_t value) {
    char buffer[24];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr);
}

/// A name on one line of a header: control characters become spaces.
inline std::string one_line(const std::string& name) {
    std::string text = name;
    for (char& c : text) {
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
    }
    return text;
}

}  // namespace mote::cli::exporting
