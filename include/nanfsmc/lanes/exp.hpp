// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// exp(x) for x <= 0 on a batch of doubles: the arithmetic of core/lane_exp.hpp (Cody-Waite
// reduction, Taylor polynomial of degree 13 by Estrin's scheme, 2^n built in the exponent bits),
// operation for operation and in the same order, so that each lane gives the scalar step's bits.
// Used by the lane controller for the Gaussian activations of Eq. (8).
#include <cstdint>

#include "nanfsmc/lanes/batch.hpp"

namespace nanfsmc::lanes {

/// e^x per lane for x <= 0 (0 below the normal range, NaN stays NaN), as detail::lane_exp.
template <int N>
NANFSMC_LANES_FLATTEN inline Batch<double, N> exp_nonpositive(const Batch<double, N>& x) {
  using V = Batch<double, N>;
  using U = Batch<std::uint64_t, N>;
  constexpr double log2e = 1.4426950408889634074;
  constexpr double shifter = 6755399441055744.0;  // 1.5 * 2^52
  constexpr double ln2_hi = 6.93147180369123816490e-01;
  constexpr double ln2_lo = 1.90821492927058770002e-10;
  constexpr std::uint64_t shifter_bits = 0x4338000000000000ull;
  constexpr std::uint64_t bias = 1023;

  // below = x < lowest (false for NaN), from the bits without a mask: a comparison's mask of the
  // fixed_size ABI is a bitset, and turning it back into a vector costs more than this exp's
  // polynomial. x < lowest < 0 <=> sign set and lowest's magnitude < |x| <= inf.
  constexpr std::uint64_t lowest_bits = __builtin_bit_cast(std::uint64_t, -708.39);  // 2^n stays normal above it
  constexpr std::uint64_t abs_lowest = lowest_bits & ~(1ull << 63), inf_bits = 0x7FF0000000000000ull;
  const U xb = stdx::__proposed::simd_bit_cast<U>(x);
  const U a = xb & U(~(1ull << 63));
  const U below = (xb >> 63) & ((U(abs_lowest) - a) >> 63) & ((a - U(inf_bits + 1)) >> 63);  // 1 or 0
  const U all = U(0) - below;  // all ones where below
  const V xc = stdx::__proposed::simd_bit_cast<V>((xb & ~all) | (U(lowest_bits) & all));  // NaN stays NaN
  const V keep = stdx::__proposed::simd_bit_cast<V>(U(0x3FF0000000000000ull) & ~all);   // 0 below the normal range
  const V t = xc * V(log2e) + V(shifter);
  const V n = t - V(shifter);
  const V r = (xc - n * V(ln2_hi)) - n * V(ln2_lo);
  const V r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;  // Taylor coefficients 1/k!, Estrin's scheme
  const V a01 = V(1) + r, a23 = V(0.5) + V(1.0 / 6.0) * r;
  const V a45 = V(1.0 / 24.0) + V(1.0 / 120.0) * r, a67 = V(1.0 / 720.0) + V(1.0 / 5040.0) * r;
  const V a89 = V(1.0 / 40320.0) + V(1.0 / 362880.0) * r;
  const V a1011 = V(1.0 / 3628800.0) + V(1.0 / 39916800.0) * r;
  const V a1213 = V(1.0 / 479001600.0) + V(1.0 / 6227020800.0) * r;
  const V hi = (a89 + a1011 * r2) + a1213 * r4;
  const V q = a01 + (a23 * r2 + (r4 * (a45 + a67 * r2) + r8 * hi));
  const V p = q * keep;
  const U b = (stdx::__proposed::simd_bit_cast<U>(t) - U(shifter_bits) + U(bias)) << 52;  // 2^n, normal since xc >= lowest
  return p * stdx::__proposed::simd_bit_cast<V>(b);
}

}  // namespace nanfsmc::lanes
