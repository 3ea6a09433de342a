#include "particle_pool.hpp"

#include <algorithm>

namespace mote::detail {
namespace {

constexpr std::uint32_t kMinCapacity = 256;

template <typename T>
void remove_flagged_from(std::vector<T>& column, std::span<const std::uint8_t> flags, std::uint32_t size) {
    std::uint32_t write = 0;
    for (std::uint32_t read = 0; read < size; ++read) {
        column[write] = column[read];
        write += flags[read] == 0 ? 1u : 0u;
    }
}

}  // namespace

void ParticlePool::reserve(std::uint32_t needed, std::uint32_t limit) {
    if (needed <= capacity()) return;
    std::uint64_t grown = std::max<std::uint64_t>(kMinCapacity, capacity());
    while (grown < needed) grown *= 2;
    const auto target =
        static_cast<std::size_t>(std::max<std::uint64_t>(needed, std::min<std::uint64_t>(grown, limit)));
    for (auto* column : {&x, &y, &z, &vx, &vy, &vz, &birth_time}) column->resize(target);
    id.resize(target);
    for (auto* column : {&lifetime, &inv_mass, &radius, &restitution, &sub_spawned}) {
        if (column->stored) column->data.resize(target);
    }
}

void ParticlePool::set_stored(OptionalColumn& column, bool stored, float fill) {
    if (!stored) {
        column = {};
    } else if (!column.stored) {
        column.stored = true;
        column.data.assign(capacity(), fill);
    }
}

std::uint32_t ParticlePool::remove_flagged(std::span<const std::uint8_t> flags) {
    for (auto* column : {&x, &y, &z, &vx, &vy, &vz, &birth_time}) remove_flagged_from(*column, flags, size);
    for (auto* column : {&lifetime, &inv_mass, &radius, &restitution, &sub_spawned}) {
        if (column->stored) remove_flagged_from(column->data, flags, size);
    }
    remove_flagged_from(id, flags, size);
    std::uint32_t kept = 0;
    for (std::uint32_t i = 0; i < size; ++i) kept += flags[i] == 0 ? 1u : 0u;
    const std::uint32_t removed = size - kept;
    size = kept;
    return removed;
}

void ParticlePool::clear() { *this = ParticlePool{}; }

}  // namespace mote::detail
