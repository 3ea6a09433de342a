#include "state_hash.hpp"

#include "emitter_instance.hpp"

namespace mote::detail {
namespace {

template <typename T>
std::span<const T> live(const std::vector<T>& column, std::uint32_t size) {
    return {column.data(), column.empty() ? 0 : size};
}

}  // namespace

void hash_instance(StateHasher& h, const EmitterInstance& instance) {
    h.add(instance.ordinal);
    h.add(instance.stream_key);
    h.add(static_cast<std::uint32_t>(instance.state));
    h.add(instance.clock);
    h.add(instance.flow_carry);
    h.add(instance.next_spawn);
    h.add(instance.transform.position);
    h.add(instance.transform.orientation);
    h.add(instance.velocity);
    const ParticlePool& pool = instance.pool;
    const std::uint32_t n = pool.size;
    h.add(n);
    for (const auto* column : {&pool.x, &pool.y, &pool.z, &pool.vx, &pool.vy, &pool.vz, &pool.birth_time}) {
        h.add_span(live(*column, n));
    }
    h.add_span(live(pool.id, n));
    for (const auto* column : {&pool.lifetime, &pool.inv_mass, &pool.radius, &pool.restitution}) {
        h.add(column->stored);
        if (column->stored) h.add_span(live(column->data, n));
    }
    // Version 7's columns join the hash only when stored, so every state of
    // before hashes as it did; each is tagged so that one cannot pass for another.
    std::uint32_t tag = 0x7000u;
    for (const auto* column : {&pool.rotation, &pool.angular_velocity, &pool.scale}) {
        ++tag;
        if (!column->stored) continue;
        h.add(tag);
        h.add_span(live(column->data, n));
    }
    if (pool.color.stored) {
        h.add(tag + 1);
        h.add_span(live(pool.color.data, n));
    }
    // Only while stored, so the hashes of worlds without capped links stay as they were.
    if (pool.sub_spawned.stored) h.add_span(live(pool.sub_spawned.data, n));
}

}  // namespace mote::detail
