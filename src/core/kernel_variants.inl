// Compiles the kernel source MOTE_KERNEL_FILE twice inside the including
// namespace: for the x86-64 baseline (names ending _sse2) and, where the
// compiler can, for AVX2 (_avx2). simd.hpp picks one at run time. The
// kernel names its functions KERNEL_NAME(f) and marks them KERNEL_ATTR.
// Include it once per kernel, after defining MOTE_KERNEL_FILE.

#ifndef MOTE_KERNEL_FILE
#error "define MOTE_KERNEL_FILE before including kernel_variants.inl"
#endif

#define KERNEL_ATTR
#define KERNEL_NAME(name) name##_sse2
#include MOTE_KERNEL_FILE
#undef KERNEL_ATTR
#undef KERNEL_NAME
#if MOTE_HAS_AVX2_KERNELS
#define KERNEL_ATTR __attribute__((target("avx2")))
#define KERNEL_NAME(name) name##_avx2
#include MOTE_KERNEL_FILE
#undef KERNEL_ATTR
#undef KERNEL_NAME
#endif
#undef MOTE_KERNEL_FILE
