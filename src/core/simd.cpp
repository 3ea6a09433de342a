#include "simd.hpp"

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace mote::detail {
namespace {

Simd best() {
#if MOTE_HAS_AVX2_KERNELS
    const char* wanted = std::getenv("MOTE_SIMD");
    if (wanted != nullptr && std::strcmp(wanted, "sse2") == 0) return Simd::sse2;
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx2")) return Simd::avx2;
#endif
    return Simd::sse2;
}

std::atomic<int> forced{-1};

}  // namespace

Simd simd() {
    static const Simd available = best();
    const int f = forced.load(std::memory_order_relaxed);
    if (f < 0) return available;
    return static_cast<Simd>(f) == Simd::avx2 && available != Simd::avx2 ? available : static_cast<Simd>(f);
}

void force_simd(std::optional<Simd> level) { forced.store(level ? static_cast<int>(*level) : -1); }

}  // namespace mote::detail
