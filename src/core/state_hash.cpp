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
    // Only while stored, so the hashes of worlds without capped links stay as they were.
    if (pool.sub_spawned.stored) h.add_span(live(pool.sub_spawned.data, n));
}

}  // namespace mote::detail
