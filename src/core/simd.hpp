#pragma once
// Which instruction set the vectorised kernels run with. The build targets
// the x86-64 baseline (SSE2) so binaries run anywhere; the hottest kernels are
// compiled a second time for AVX2 and picked at run time when the CPU has it.
// Both do the same IEEE operations lane by lane (no fused multiply-add:
// contraction is off), so a simulation gives the same bits either way, which
// the tests check by forcing each.

#include <cstdint>
#include <optional>

#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
#define MOTE_HAS_AVX2_KERNELS 1
#else
#define MOTE_HAS_AVX2_KERNELS 0
#endif

namespace mote::detail {

enum class Simd : std::uint8_t { sse2, avx2 };

/// The instruction set the kernels use now: the best this CPU has, unless
/// forced. The environment variable MOTE_SIMD=sse2 forces SSE2 too.
Simd simd();

/// For tests: runs the kernels with `level` (if the CPU has it), or with the
/// best again when empty.
void force_simd(std::optional<Simd> level);

}  // namespace mote::detail
