// Version 7's initial values at spawn (initial_columns.hpp): each a draw of
// its own ExtraStream at the particle's spawn index, so a particle's angle,
// spin, size and tint are the same whichever update or thread spawned it, and
// adding them changed none of the older attributes.

#include <algorithm>
#include <cmath>

#include "emitter_instance.hpp"
#include "initial_columns.hpp"
#include "random.hpp"

namespace mote::detail {

bool stores_rotation(const EmitterDesc& d) { return d.instantiation.rotation.enabled; }
bool stores_angular_velocity(const EmitterDesc& d) {
    return d.instantiation.rotation.enabled && d.instantiation.rotation.angular_velocity.is_random();
}
bool stores_size(const EmitterDesc& d) { return d.instantiation.size.enabled; }
bool stores_color(const EmitterDesc& d) { return d.instantiation.color.enabled; }

float constant_angular_velocity(const EmitterDesc& d) {
    const Rotation& r = d.instantiation.rotation;
    return r.enabled && !r.angular_velocity.is_random() ? r.angular_velocity.value : 0.0f;
}

std::uint32_t pack_rgba8(vec4 color) {
    std::uint32_t packed = 0;
    for (int c = 0; c < 4; ++c) {
        // NaN fails the comparisons and becomes 0.
        const float v = color[c] > 0.0f ? std::min(color[c], 1.0f) : 0.0f;
        packed |= static_cast<std::uint32_t>(std::lround(v * 255.0f)) << (8 * c);
    }
    return packed;
}

void spawn_initial_values(EmitterInstance& instance, std::uint32_t first, std::uint32_t count) {
    ParticlePool& pool = instance.pool;
    const Instantiation& in = instance.active.instantiation;
    const std::uint64_t key = instance.stream_key;
    const std::uint64_t base = instance.next_spawn;
    if (pool.rotation.stored) {
        for (std::uint32_t k = 0; k < count; ++k) {
            pool.rotation.data[first + k] = in.rotation.angle.at(random_extra(key, base + k, ExtraStream::rotation));
        }
    }
    if (pool.angular_velocity.stored) {
        for (std::uint32_t k = 0; k < count; ++k) {
            const float u = random_extra(key, base + k, ExtraStream::angular_velocity);
            pool.angular_velocity.data[first + k] = in.rotation.angular_velocity.at(u);
        }
    }
    if (pool.scale.stored) {
        for (std::uint32_t k = 0; k < count; ++k) {
            pool.scale.data[first + k] = in.size.value.at(random_extra(key, base + k, ExtraStream::size));
        }
    }
    if (pool.color.stored) {
        const InitialColor& c = in.color;
        for (std::uint32_t k = 0; k < count; ++k) {
            const float u = random_extra(key, base + k, ExtraStream::color);
            pool.color.data[first + k] = pack_rgba8(c.min + (c.max - c.min) * u);
        }
    }
}

void set_initial_columns(EmitterInstance& instance, std::uint32_t index, const InheritedValues& values) {
    ParticlePool& pool = instance.pool;
    if (values.has_rotation && pool.rotation.stored) pool.rotation.data[index] = values.rotation;
    if (values.has_size && pool.scale.stored) pool.scale.data[index] = values.size;
    if (values.has_color && pool.color.stored) pool.color.data[index] = values.color;
}

}  // namespace mote::detail
