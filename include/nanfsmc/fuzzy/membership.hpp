// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Membership functions of the Takagi-Sugeno gain table, Sec. III.B / Fig. 7.
#include <limits>

/// Membership functions of fuzzy sets.
namespace nanfsmc::fuzzy {

/// Triangle with feet a < c and peak b (a <= b <= c):
///   mu(x) = (x-a)/(b-a) on [a,b], (c-x)/(c-b) on [b,c], 0 elsewhere.
template <typename Scalar>
struct Triangle {
  /// @{
  /// Left foot a, peak b, right foot c.
  Scalar a, b, c;
  /// @}
  /// The membership mu(x) in [0, 1].
  constexpr Scalar operator()(Scalar x) const {
    if (x <= a || x >= c) return x == b ? Scalar(1) : Scalar(0);
    return x <= b ? (x - a) / (b - a) : (c - x) / (c - b);
  }
};

/// Trapezoid with feet a, d and plateau [b, c]; a = -inf (or d = +inf) makes a shoulder,
/// flat at 1 beyond the plateau (the outermost sets of Fig. 7).
template <typename Scalar>
struct Trapezoid {
  /// @{
  /// Left foot a, plateau [b, c], right foot d.
  Scalar a, b, c, d;
  /// @}
  /// The membership mu(x) in [0, 1].
  constexpr Scalar operator()(Scalar x) const {
    if (x >= b && x <= c) return Scalar(1);
    if (x < b) return (x <= a) ? Scalar(0) : (x - a) / (b - a);
    return (x >= d) ? Scalar(0) : (d - x) / (d - c);
  }
  /// +infinity, for a shoulder (a = -inf() or d = inf()).
  static constexpr Scalar inf() { return std::numeric_limits<Scalar>::infinity(); }
};

}  // namespace nanfsmc::fuzzy
