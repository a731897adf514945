// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// NANFSMC_STEP_INLINE marks the parts of the control step (guard screen, Eq. (16), Eq. (8),
// Eq. (26), Eq. (6), Eq. (28), Eq. (30) by interpolation, the derivative filter). With SIMD (SSE2,
// AVX, NEON) they are always inlined into the step: as calls, their lane arrays leave the vector
// registers for memory, and GCC's inliner leaves them as calls in a large translation unit
// (bench_step, the Python module: the step measured 1.6x slower there, docs/benchmarks.md).
// Without SIMD (a Cortex-M4 image) the compiler decides: forced inlining there measured more
// instructions per step (scripts/firmware_size.sh).
// Under AddressSanitizer the compiler decides too: forced inlining of instrumented code multiplies
// the sanitizer build's compile time, and there speed is not the point.
#if defined(__GNUC__) && (defined(__SSE2__) || defined(__AVX__) || defined(__ARM_NEON)) && \
    !defined(__SANITIZE_ADDRESS__)
#define NANFSMC_STEP_INLINE inline __attribute__((always_inline))
#else
#define NANFSMC_STEP_INLINE inline
#endif
