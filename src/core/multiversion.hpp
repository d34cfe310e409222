#pragma once
// CLOD_MULTIVERSION before a function built from a vectorisable loop: GCC builds an AVX2 and a
// baseline (SSE2) version and picks one at load time for the CPU at hand. The build does not
// contract to FMA and IEEE add, multiply, divide and square root are correctly rounded in both,
// so the versions give the same bits.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define CLOD_MULTIVERSION __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define CLOD_MULTIVERSION
#endif
