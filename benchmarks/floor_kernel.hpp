// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The floor of the control step: the paper's NANFSMC step (Sec. IV configuration: 15 Gaussian
// neurons on the 5 x 3 grid with rho^2 = 0.35, the 31-set TS table evaluated by interpolation,
// gamma = 0, per-sample law, update then output, the 11 s start-up, limits [0, 12] V, the filtered
// derivative with tau = 1 s) written for speed and nothing else: every parameter is a compile-time
// constant (centres, widths, gains, the table's breakpoints with their differences), there are no
// checks (the inputs are assumed finite and dt > 0), no status, no diagnostics, no state copy and
// no generality. It computes what the library's step computes, operation for operation, so that
// its result is the library's bit for bit (bench_step checks this on the benchmark inputs before it
// times anything):
//  - Eq. (8) on the library's padded lanes with the lane exp of core/lane_exp.hpp (its clamp below
//    the normal range stays: without it the compiler fuses the argument's product into the
//    reduction, a different rounding);
//  - Eq. (6) in the library's summation order (per packet, then the halving tree);
//  - Eq. (30): the segment of |e2| by one comparison of |e2| against all breakpoints at once (a
//    count, no dependent loads), then the library's interpolation expression on the stored
//    differences of the table (the same values the library subtracts per step).
#include <cstddef>

#include "nanfsmc/core/lane_exp.hpp"
#include "nanfsmc/core/rbf_network.hpp"
#include "nanfsmc/presets/paper_constexpr.hpp"

namespace nanfsmc::bench {

template <typename S>
class FloorKernel {
  using Net = RbfNetwork<S, 2, paper::kNeurons>;
  static constexpr std::size_t L = Net::kLanes;                 // 16 with SIMD (15 neurons + 1 padding lane)
  static constexpr std::size_t P = std::size_t(Net::Packet);    // the library's summation packet
  static constexpr std::size_t B = std::size_t(paper::kBreakpoints);

  struct Lanes {
    alignas(64) S v[L];
  };
  struct Table {
    S v[B];
  };
  // Eq. (8)'s constants on the lanes: centre coordinates, 1 / (2 rho^2) (0 on padding), the mask.
  static constexpr Lanes lanes(int what) {
    Lanes l{};
    for (std::size_t i = 0; i < L; ++i) {
      const bool real = i < std::size_t(paper::kNeurons);
      const S rho = S(paper::kRho);
      if (what == 0) l.v[i] = real ? paper::kCentresIn<S>[i][0] : S(0);
      if (what == 1) l.v[i] = real ? paper::kCentresIn<S>[i][1] : S(0);
      if (what == 2) l.v[i] = real ? S(1) / (S(2) * rho * rho) : S(0);
      if (what == 3) l.v[i] = real ? S(1) : S(0);
    }
    return l;
  }
  static constexpr Lanes kC0 = lanes(0), kC1 = lanes(1), kK = lanes(2), kMask = lanes(3);
  // Eq. (30)'s table: breakpoints, gains, and the differences of neighbours (last entry repeated).
  static constexpr Table table(int what) {
    Table t{};
    const auto& e = paper::kTableEIn<S>;
    const auto& d = paper::kTableDeltaBarIn<S>;
    for (std::size_t i = 0; i < B; ++i) {
      const std::size_t j = i + 1 < B ? i + 1 : i;
      if (what == 0) t.v[i] = e[i];
      if (what == 1) t.v[i] = d[i];
      if (what == 2) t.v[i] = d[j] - d[i];
      if (what == 3) t.v[i] = e[j] - e[i];
    }
    return t;
  }
  static constexpr Table kE = table(0), kD = table(1), kDD = table(2), kDE = table(3);
  static constexpr S kKe2 = S(paper::kKE2), kKe2dot = S(paper::kKE2Dot), kK1 = S(paper::kK1);
  static constexpr S kTau = S(paper::kDerivativeTau_s), kT0 = S(paper::kStartupDuration_s);
  static constexpr S kQ = S(paper::kQInv), kQ0 = S(paper::kStartupQInv), kDelta0 = S(paper::kStartupDeltaBar);
  static constexpr S kUMin = S(paper::kUMin_V), kUMax = S(paper::kUMax_V);

 public:
  S step(S reference, S measurement, S dt) {
    const S e2 = reference - measurement;                                                 // (17)
    const S e2_dot = primed_ * ((kTau * d_ + (e2 - x_prev_)) / (kTau + dt));            // filtered derivative
    const S eb = kKe2 * e2, ebd = kKe2dot * e2_dot;
    const S s = ebd + kK1 * eb;                                                           // (16)
    S arg[L], e[L], h[L];
    for (std::size_t i = 0; i < L; ++i) {
      const S a = kC0.v[i] - eb;
      S q = a * a;
      const S b = kC1.v[i] - ebd;
      q += b * b;
      arg[i] = -q * kK.v[i];
    }
    detail::lane_exp(arg, e);                                                              // (8)
    for (std::size_t i = 0; i < L; ++i) h[i] = kMask.v[i] > S(0) ? e[i] : S(0);
    const bool startup = elapsed_ < kT0;
    const S g = (startup ? kQ0 : kQ) * s;
    for (std::size_t i = 0; i < L; ++i) w_[i] += g * h[i];                               // (26)
    const S u_hat = Net::lane_output(h, w_);                                              // (6)
    const S x = e2 < S(0) ? -e2 : e2;                                                     // (30)
    int n = 0;
    for (std::size_t k = 1; k + 1 < B; ++k) n += x >= kE.v[k];
    const std::size_t i = std::size_t(n);
    const S table = x < kE.v[B - 1] ? kD.v[i] + (x - kE.v[i]) * kDD.v[i] / kDE.v[i] : kD.v[B - 1];
    const S delta = startup ? kDelta0 : table;
    const S sgn = S(int(s > S(0)) - int(s < S(0)));
    S u = u_hat + delta * sgn;                                                            // (28), (13)
    u = u > kUMax ? kUMax : u;
    u = u < kUMin ? kUMin : u;
    x_prev_ = e2;
    d_ = e2_dot;
    primed_ = S(1);
    const S y = dt - carry_, t = elapsed_ + y;                                            // the start-up clock
    carry_ = (t - elapsed_) - y;
    elapsed_ = t;
    return u;
  }

 private:
  template <std::size_t Q>
  static S fold(const S (&a)[Q]) {
    if constexpr (Q == 1) {
      return a[0];
    } else {
      S b[Q / 2];
      for (std::size_t j = 0; j < Q / 2; ++j) b[j] = a[j] + a[j + Q / 2];
      return fold<Q / 2>(b);
    }
  }
  alignas(64) S w_[L] = {};
  S x_prev_ = 0, d_ = 0, primed_ = 0, elapsed_ = 0, carry_ = 0;
};

}  // namespace nanfsmc::bench
