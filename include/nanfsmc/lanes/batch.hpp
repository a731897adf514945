// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// SIMD lanes: N independent closed loops stepped at once, one loop per lane of a batch of doubles.
//
// The batch is GCC's `std::experimental::fixed_size_simd<T, N>` (Parallelism TS 2, <experimental/simd>,
// in libstdc++ since GCC 11). Why this one and not xsimd or Highway: it ships with the compiler (no
// new package, nothing to download), its value semantics are those of a scalar (operators, where,
// abs/sqrt/isfinite overloads), fixed_size<N> gives the same type whatever the target (SSE2 without
// -march: two 128-bit registers for N = 4; AVX2 or AVX-512: one register), and it is the interface
// C++26 standardizes as std::simd. Optional: nothing in the core includes this header, so the
// firmware and the scalar step never see a SIMD type.
//
// The functions here are the whole vocabulary of the lane code:
//   select(m, a, b)   the per-lane conditional; for a scalar, the plain m ? a : b
//   any(m) / all(m)   reductions of a mask; for a bool, the bool
//   lane_count<V>     N for a batch, 1 for a scalar
//   lane(v, l)        lane l of v (v itself for a scalar)
//   flag(st, m, bit)  Status bit added to the lanes of m (statuses are kept per lane)
#if !defined(__has_include)
#error "nanfsmc/lanes: needs __has_include"
#endif
#if !__has_include(<experimental/simd>)
#error "nanfsmc/lanes: needs <experimental/simd> (libstdc++ of GCC 11 or newer)"
#endif
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <experimental/simd>
#include <type_traits>

#include "nanfsmc/core/status.hpp"

// The lane code's hot functions are flattened: every call inside them (the batch operators of the
// fixed_size ABI, which libstdc++ declares inline but not always_inline) is inlined into them;
// as calls, each operation goes through memory (measured: 4x slower lane step).
// Not under AddressSanitizer: an instrumented flattened step takes GCC about 25 min to compile at
// -O1 (the sanitizer build, scripts/sanitize.sh), and there speed is not the point.
#if defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__)
#define NANFSMC_LANES_FLATTEN __attribute__((flatten))
#else
#define NANFSMC_LANES_FLATTEN
#endif

/// SIMD lanes: N closed loops per batch (see lanes/batch.hpp).
namespace nanfsmc::lanes {

/// The Parallelism TS 2 namespace of the batch type.
namespace stdx = std::experimental;

/// A batch of N values of T, one per lane.
template <typename T, int N>
using Batch = stdx::simd<T, stdx::simd_abi::deduce_t<T, std::size_t(N)>>;
/// The mask of a comparison of two Batch<T, N>.
template <typename T, int N>
using Mask = typename Batch<T, N>::mask_type;

/// Lanes of V: N for a batch, 1 for a scalar.
template <typename V, typename = void>
struct lane_count_of : std::integral_constant<int, 1> {};
/// Lanes of a batch V: its size.
template <typename V>
struct lane_count_of<V, std::enable_if_t<stdx::is_simd_v<V>>> : std::integral_constant<int, int(V::size())> {};
/// Lanes of V: N for a batch, 1 for a scalar.
template <typename V>
inline constexpr int lane_count = lane_count_of<V>::value;

/// The per-lane conditional m ? a : b; for a scalar (a bool mask) the plain conditional.
template <typename T>
constexpr T select(bool m, const T& a, const T& b) {
  return m ? a : b;
}
/// The per-lane conditional: lane l is a[l] where m[l], else b[l].
template <typename T, typename Abi>
stdx::simd<T, Abi> select(const stdx::simd_mask<T, Abi>& m, const stdx::simd<T, Abi>& a, const stdx::simd<T, Abi>& b) {
  stdx::simd<T, Abi> r = b;
  stdx::where(m, r) = a;
  return r;
}
/// True when some lane of m is set (a bool: itself).
constexpr bool any(bool m) { return m; }
/// True when every lane of m is set (a bool: itself).
constexpr bool all(bool m) { return m; }
/// True when some lane of m is set.
template <typename T, typename Abi>
bool any(const stdx::simd_mask<T, Abi>& m) {
  return stdx::any_of(m);
}
/// True when every lane of m is set.
template <typename T, typename Abi>
bool all(const stdx::simd_mask<T, Abi>& m) {
  return stdx::all_of(m);
}

/// Lane l of a batch.
template <typename T, typename Abi>
T lane(const stdx::simd<T, Abi>& v, int l) {
  return v[std::size_t(l)];
}
/// Lane l of a mask.
template <typename T, typename Abi>
bool lane(const stdx::simd_mask<T, Abi>& m, int l) {
  return m[std::size_t(l)];
}

/// A batch from N values (lane l = values[l]).
template <typename T, int N>
Batch<T, N> load(const std::array<T, std::size_t(N)>& values) {
  return Batch<T, N>(values.data(), stdx::element_aligned);
}
/// A batch whose lane l is f(l).
template <typename T, int N, typename F>
Batch<T, N> gather(F&& f) {
  return Batch<T, N>([&](auto l) { return T(f(int(l))); });
}

/// std::clamp(v, lo, hi) per lane, with the same comparisons (v < lo ? lo : (hi < v ? hi : v);
/// a NaN lane stays NaN).
template <typename V>
V clamp(const V& v, const V& lo, const V& hi) {
  return select(v < lo, lo, select(hi < v, hi, v));
}
/// std::fmax(a, 0) per lane: a where a > 0, else 0 (also for a NaN a, as fmax).
template <typename V>
V fmax0(const V& a) {
  return select(a > V(0), a, V(0));
}

/// Per-lane statuses of N loops.
template <int N>
using Statuses = std::array<Status, std::size_t(N)>;
/// Adds `bit` to the statuses of the lanes set in m.
template <int N, typename M>
void flag(Statuses<N>& st, const M& m, Status bit) {
  if (!any(m)) return;  // the usual case: no lane has it
  for (int l = 0; l < N; ++l)
    if (m[std::size_t(l)]) st[std::size_t(l)] |= bit;
}
/// The mask of the lanes whose status has a fault bit (is_fault).
template <typename T, int N>
Mask<T, N> fault_mask(const Statuses<N>& st) {
  Mask<T, N> m(false);
  for (int l = 0; l < N; ++l) m[std::size_t(l)] = is_fault(st[std::size_t(l)]);
  return m;
}

}  // namespace nanfsmc::lanes
