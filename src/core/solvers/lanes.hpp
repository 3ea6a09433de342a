#pragma once
// Packs of float lanes for the batched pair kernels (pair_batch_kernel.inl):
// the same operations on 4 lanes (SSE2, the x86-64 baseline) or 8 (AVX2), so
// one kernel source serves both. Every operation is the IEEE operation the
// scalar code does, lane by lane, and lesser/greater match select.hpp's
// (NaN and signed zeros included), so a lane gives the scalar result's bits.

#include <cstdint>

#include "simd.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if MOTE_HAS_AVX2_KERNELS
#include <immintrin.h>
#endif

#if defined(__SSE2__)
#define MOTE_HAS_LANES 1
#else
#define MOTE_HAS_LANES 0
#endif

#if defined(__GNUC__) || defined(__clang__)
#define MOTE_LANE inline __attribute__((always_inline))
#define MOTE_LANE_AVX2 inline __attribute__((always_inline, target("avx2")))
#else
#define MOTE_LANE inline
#define MOTE_LANE_AVX2 inline
#endif

namespace mote::detail {

#if MOTE_HAS_LANES

struct Lanes4 {
    using V = __m128;
    static constexpr int width = 4;
    static MOTE_LANE V set(float a) { return _mm_set1_ps(a); }
    static MOTE_LANE V load(const float* p) { return _mm_loadu_ps(p); }
    static MOTE_LANE void store(float* p, V v) { _mm_storeu_ps(p, v); }
    static MOTE_LANE V gather(const float* base, const std::uint32_t* i) {
        return _mm_set_ps(base[i[3]], base[i[2]], base[i[1]], base[i[0]]);
    }
    static MOTE_LANE __m128i words(const std::uint32_t* w) {
        return _mm_loadu_si128(reinterpret_cast<const __m128i*>(w));
    }
    /// Lanes whose word of `w` has bit 31 set (kTeleported).
    static MOTE_LANE V top_bit(const std::uint32_t* w) { return _mm_castsi128_ps(_mm_srai_epi32(words(w), 31)); }
    /// Lanes whose word of `w` is 0.
    static MOTE_LANE V zero(const std::uint32_t* w) {
        return _mm_castsi128_ps(_mm_cmpeq_epi32(words(w), _mm_setzero_si128()));
    }
    static MOTE_LANE V add(V a, V b) { return _mm_add_ps(a, b); }
    static MOTE_LANE V sub(V a, V b) { return _mm_sub_ps(a, b); }
    static MOTE_LANE V mul(V a, V b) { return _mm_mul_ps(a, b); }
    static MOTE_LANE V div(V a, V b) { return _mm_div_ps(a, b); }
    static MOTE_LANE V sqrt(V a) { return _mm_sqrt_ps(a); }
    static MOTE_LANE V neg(V a) { return _mm_xor_ps(a, _mm_set1_ps(-0.0f)); }
    static MOTE_LANE V eq(V a, V b) { return _mm_cmpeq_ps(a, b); }
    static MOTE_LANE V lt(V a, V b) { return _mm_cmplt_ps(a, b); }
    static MOTE_LANE V le(V a, V b) { return _mm_cmple_ps(a, b); }
    static MOTE_LANE V gt(V a, V b) { return _mm_cmpgt_ps(a, b); }
    static MOTE_LANE V both(V a, V b) { return _mm_and_ps(a, b); }
    static MOTE_LANE V either(V a, V b) { return _mm_or_ps(a, b); }
    static MOTE_LANE V all() { return _mm_castsi128_ps(_mm_set1_epi32(-1)); }
    static MOTE_LANE V none() { return _mm_setzero_ps(); }
    /// m ? a : b per lane (m all ones or all zeros).
    static MOTE_LANE V select(V m, V a, V b) { return _mm_or_ps(_mm_and_ps(m, a), _mm_andnot_ps(m, b)); }
    /// b < a ? b : a, as select.hpp's lesser.
    static MOTE_LANE V lesser(V a, V b) { return _mm_min_ps(b, a); }
    /// a < b ? b : a, as select.hpp's greater.
    static MOTE_LANE V greater(V a, V b) { return _mm_max_ps(b, a); }
    static MOTE_LANE unsigned bits(V m) { return static_cast<unsigned>(_mm_movemask_ps(m)); }
};

#endif

#if MOTE_HAS_AVX2_KERNELS

struct Lanes8 {
    using V = __m256;
    static constexpr int width = 8;
    static MOTE_LANE_AVX2 V set(float a) { return _mm256_set1_ps(a); }
    static MOTE_LANE_AVX2 V load(const float* p) { return _mm256_loadu_ps(p); }
    static MOTE_LANE_AVX2 void store(float* p, V v) { _mm256_storeu_ps(p, v); }
    static MOTE_LANE_AVX2 V gather(const float* base, const std::uint32_t* i) {
        return _mm256_set_ps(base[i[7]], base[i[6]], base[i[5]], base[i[4]], base[i[3]], base[i[2]], base[i[1]],
                             base[i[0]]);
    }
    static MOTE_LANE_AVX2 __m256i words(const std::uint32_t* w) {
        return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(w));
    }
    static MOTE_LANE_AVX2 V top_bit(const std::uint32_t* w) {
        return _mm256_castsi256_ps(_mm256_srai_epi32(words(w), 31));
    }
    static MOTE_LANE_AVX2 V zero(const std::uint32_t* w) {
        return _mm256_castsi256_ps(_mm256_cmpeq_epi32(words(w), _mm256_setzero_si256()));
    }
    static MOTE_LANE_AVX2 V add(V a, V b) { return _mm256_add_ps(a, b); }
    static MOTE_LANE_AVX2 V sub(V a, V b) { return _mm256_sub_ps(a, b); }
    static MOTE_LANE_AVX2 V mul(V a, V b) { return _mm256_mul_ps(a, b); }
    static MOTE_LANE_AVX2 V div(V a, V b) { return _mm256_div_ps(a, b); }
    static MOTE_LANE_AVX2 V sqrt(V a) { return _mm256_sqrt_ps(a); }
    static MOTE_LANE_AVX2 V neg(V a) { return _mm256_xor_ps(a, _mm256_set1_ps(-0.0f)); }
    static MOTE_LANE_AVX2 V eq(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_EQ_OQ); }
    static MOTE_LANE_AVX2 V lt(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_LT_OQ); }
    static MOTE_LANE_AVX2 V le(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_LE_OQ); }
    static MOTE_LANE_AVX2 V gt(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
    static MOTE_LANE_AVX2 V both(V a, V b) { return _mm256_and_ps(a, b); }
    static MOTE_LANE_AVX2 V either(V a, V b) { return _mm256_or_ps(a, b); }
    static MOTE_LANE_AVX2 V all() { return _mm256_castsi256_ps(_mm256_set1_epi32(-1)); }
    static MOTE_LANE_AVX2 V none() { return _mm256_setzero_ps(); }
    static MOTE_LANE_AVX2 V select(V m, V a, V b) { return _mm256_blendv_ps(b, a, m); }
    static MOTE_LANE_AVX2 V lesser(V a, V b) { return _mm256_min_ps(b, a); }
    static MOTE_LANE_AVX2 V greater(V a, V b) { return _mm256_max_ps(b, a); }
    static MOTE_LANE_AVX2 unsigned bits(V m) { return static_cast<unsigned>(_mm256_movemask_ps(m)); }
};

#endif

}  // namespace mote::detail
