// The spin of version 7's rotation (initial_columns.hpp): a pass of its own
// after the motion, for every path (free, inter-collisions, collision groups),
// since all of them end in finish_update. Each particle's angle depends on its
// own values only, so the pass is the same whatever the thread count.

#include <limits>

#include "mote/curve.hpp"

#include "emitter_instance.hpp"
#include "initial_columns.hpp"
#include "kernels.hpp"

namespace mote::detail {

void rotate_particles(EmitterInstance& instance, double t0, double t1) {
    ParticlePool& pool = instance.pool;
    if (!pool.rotation.stored || pool.size == 0) return;
    const EmitterDesc& d = instance.active;
    const Curve& curve = d.instantiation.rotation.over_lifetime;
    const auto dt = static_cast<float>(t1 - t0);
    const std::uint32_t n = pool.size;
    float* __restrict angle = pool.rotation.data.data();
    const ColumnRef spin = column_ref(pool.angular_velocity, constant_angular_velocity(d));
    if (curve.keys.empty()) {
        if (spin.data != nullptr) {
            const float* __restrict w = spin.data;
#pragma omp simd
            for (std::uint32_t i = 0; i < n; ++i) angle[i] += w[i] * dt;
        } else {
            const float turn = spin.constant * dt;
            if (turn == 0.0f) return;
#pragma omp simd
            for (std::uint32_t i = 0; i < n; ++i) angle[i] += turn;
        }
        return;
    }
    // The curve's walk over its keys does not vectorise; the rest of the
    // update dwarfs it. An infinite lifetime reads the curve at 0.
    const ColumnRef lifetime = column_ref(pool.lifetime, constant_lifetime(d));
    const double middle = 0.5 * (t0 + t1);
    const float* __restrict birth = pool.birth_time.data();
    for (std::uint32_t i = 0; i < n; ++i) {
        const auto age = static_cast<float>(middle - static_cast<double>(birth[i]));
        const float life = lifetime[i];
        const float t = life < std::numeric_limits<float>::infinity() ? age / life : 0.0f;
        angle[i] += spin[i] * evaluate(curve, t) * dt;
    }
}

}  // namespace mote::detail
