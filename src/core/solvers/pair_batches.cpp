#include "solvers/pair_batches.hpp"

#include <bit>

#include "simd.hpp"
#include "solvers/lanes.hpp"
#include "solvers/pair_constraints.hpp"

namespace mote::detail {
namespace {

#if MOTE_HAS_LANES
#define KERNEL_ATTR
#define KERNEL_NAME(name) name##_sse2
#define KERNEL_LANES Lanes4
#include "solvers/pair_batch_kernel.inl"
#undef KERNEL_ATTR
#undef KERNEL_NAME
#undef KERNEL_LANES
#endif

#if MOTE_HAS_AVX2_KERNELS
#define KERNEL_ATTR __attribute__((target("avx2")))
#define KERNEL_NAME(name) name##_avx2
#define KERNEL_LANES Lanes8
#include "solvers/pair_batch_kernel.inl"
#undef KERNEL_ATTR
#undef KERNEL_NAME
#undef KERNEL_LANES
#endif

}  // namespace

template <class T, bool First>
std::uint32_t solve_batched_positions(CollisionParticles& p, const LayerPairs& l, float* incoming) {
#if MOTE_HAS_AVX2_KERNELS
    if (simd() == Simd::avx2) return position_batches_avx2<T, First>(p, l, incoming);
#endif
#if MOTE_HAS_LANES
    return position_batches_sse2<T, First>(p, l, incoming);
#else
    std::uint32_t touching = 0;
    for (std::uint32_t k = 0; k < l.size(); ++k) {
        if (l.pairs[k].a != kNoParticle)
            touching += solve_pair_position<T, First>(p, l.pairs[k].a, l.pairs[k].b, incoming[k]);
    }
    return touching;
#endif
}

template <class T>
void solve_batched_velocities(CollisionParticles& p, const LayerPairs& l, const float* incoming) {
#if MOTE_HAS_AVX2_KERNELS
    if (simd() == Simd::avx2) return velocity_batches_avx2<T>(p, l, incoming);
#endif
#if MOTE_HAS_LANES
    velocity_batches_sse2<T>(p, l, incoming);
#else
    for (std::uint32_t k = 0; k < l.size(); ++k) {
        if (l.pairs[k].a != kNoParticle) solve_pair_velocity<T>(p, l.pairs[k].a, l.pairs[k].b, incoming[k]);
    }
#endif
}

// (The arguments are template arguments: parentheses would not compile.)
// NOLINTBEGIN(bugprone-macro-parentheses)
#define MOTE_INSTANTIATE(R, M, D)                                                                                      \
    template std::uint32_t solve_batched_positions<PairTraits<R, M, D>, true>(CollisionParticles&, const LayerPairs&,  \
                                                                              float*);                                 \
    template std::uint32_t solve_batched_positions<PairTraits<R, M, D>, false>(CollisionParticles&, const LayerPairs&, \
                                                                               float*);                                \
    template void solve_batched_velocities<PairTraits<R, M, D>>(CollisionParticles&, const LayerPairs&, const float*);
// NOLINTEND(bugprone-macro-parentheses)
MOTE_INSTANTIATE(false, false, false)
MOTE_INSTANTIATE(false, false, true)
MOTE_INSTANTIATE(false, true, false)
MOTE_INSTANTIATE(false, true, true)
MOTE_INSTANTIATE(true, false, false)
MOTE_INSTANTIATE(true, false, true)
MOTE_INSTANTIATE(true, true, false)
MOTE_INSTANTIATE(true, true, true)
#undef MOTE_INSTANTIATE

}  // namespace mote::detail
