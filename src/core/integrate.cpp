#include "kernels.hpp"

namespace mote::detail {
namespace {

// One axis at a time: three independent streams the compiler vectorises.
void integrate_axis(float* __restrict position, float* __restrict velocity, std::uint32_t n, float a, float dt) {
    const float dv = a * dt;
    for (std::uint32_t i = 0; i < n; ++i) {
        velocity[i] += dv;
        position[i] += velocity[i] * dt;
    }
}

}  // namespace

void integrate(ParticlePool& pool, vec3 acceleration, float dt) {
    integrate_axis(pool.x.data(), pool.vx.data(), pool.size, acceleration.x, dt);
    integrate_axis(pool.y.data(), pool.vy.data(), pool.size, acceleration.y, dt);
    integrate_axis(pool.z.data(), pool.vz.data(), pool.size, acceleration.z, dt);
}

std::uint32_t flag_expired(const ParticlePool& pool, ColumnRef lifetime, float now, std::span<std::uint8_t> dead) {
    const float* birth = pool.birth_time.data();
    std::uint32_t expired = 0;
    if (lifetime.data != nullptr) {
        for (std::uint32_t i = 0; i < pool.size; ++i) {
            const bool out = now - birth[i] >= lifetime.data[i];
            dead[i] = static_cast<std::uint8_t>(dead[i] | out);
            expired += out;
        }
    } else {
        const float limit = lifetime.constant;
        for (std::uint32_t i = 0; i < pool.size; ++i) {
            const bool out = now - birth[i] >= limit;
            dead[i] = static_cast<std::uint8_t>(dead[i] | out);
            expired += out;
        }
    }
    return expired;
}

}  // namespace mote::detail
