#pragma once
// CLOD_MULTIVERSION before a function built from a vectorisable loop: GCC builds an AVX2 and a
// baseline (SSE2) version and picks one at load time for the CPU at hand. The build does not
// contract to FMA and IEEE add, multiply, divide and square root are correctly rounded in both,
// so the versions give the same bits.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define CLOD_MULTIVERSION __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
// Without the x86-64-v4 (AVX-512, FMA) version: GCC 12 vectorises a quaternion product there into
// vfmaddsub, a fused multiply-add, although the build asks for no contraction; that would give
// other bits than the other versions (validation.test_no_fma finds any FMA in the binary).
#define CLOD_MULTIVERSION_AVX2 __attribute__((target_clones("avx2", "default")))
#else
#define CLOD_MULTIVERSION
#define CLOD_MULTIVERSION_AVX2
#endif
