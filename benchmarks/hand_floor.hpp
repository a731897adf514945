// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The hand floor: the same NANFSMC equations as the library's step, written for this one
// configuration (2 inputs, paper table, gamma = 0, no boundary layer, per-sample law, update then
// output) with nothing the library does for generality or safety beyond the input checks: the
// centres, widths and weights on 16 padded lanes in plain arrays, the vectorized exp of
// core/lane_exp.hpp (Eq. 8), interpolation with precomputed slopes (Eq. 30), no diagnostics, no
// state copy. What is left is the arithmetic of the equations; the benchmark compares the library
// against it.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "nanfsmc/core/adaptive_neural_smc.hpp"
#include "nanfsmc/core/lane_exp.hpp"

namespace nanfsmc::bench {

template <typename S, int N, int B>
class HandFloor {
  static constexpr int L = (N + 15) / 16 * 16;

 public:
  using Params = typename Nanfsmc<S, N, B>::Params;
  explicit HandFloor(const Params& p)
      : k_e2_(p.surface.k_e2), k_e2dot_(p.surface.k_e2dot), k1_(p.surface.k1), tau_(p.derivative.tau_s),
        q_(p.law.Q_inv), q0_(p.startup.Q_inv), d0_(p.startup.delta_bar), t0_(p.startup.duration_s),
        u_min_(p.u_min), u_max_(p.u_max) {
    for (int i = 0; i < L; ++i) {
      const bool real = i < N;
      c0_[i] = real ? p.rbf.centres(0, i) : S(0);
      c1_[i] = real ? p.rbf.centres(1, i) : S(0);
      k_[i] = real ? S(1) / (S(2) * p.rbf.rho(i) * p.rbf.rho(i)) : S(0);
      mask_[i] = real ? S(1) : S(0);
      w_[i] = 0;
    }
    for (int i = 0; i < B; ++i) {
      e_[i] = p.gain.e[std::size_t(i)];
      d_[i] = p.gain.delta_bar[std::size_t(i)];
      slope_[i] = i + 1 < B ? (p.gain.delta_bar[std::size_t(i + 1)] - d_[i]) / (p.gain.e[std::size_t(i + 1)] - e_[i]) : S(0);
    }
  }

  S step(S reference, S measurement, S dt) {
    if (!(std::isfinite(dt) && dt > 0 && std::isfinite(reference) && std::isfinite(measurement))) return u_last_;
    const S e2 = reference - measurement;
    const S e2_dot = primed_ ? (tau_ * dd_ + (e2 - x_prev_)) / (tau_ + dt) : S(0);
    const S eb = k_e2_ * e2, ebd = k_e2dot_ * e2_dot;
    const S s = ebd + k1_ * eb;
    S arg[L], h[L], w[L];
    for (int i = 0; i < L; ++i) {
      const S a = c0_[i] - eb, b = c1_[i] - ebd;
      arg[i] = -(a * a + b * b) * k_[i];
    }
    detail::lane_exp(arg, h);
    const bool startup = elapsed_ < t0_;
    const S qs = (startup ? q0_ : q_) * s;
    for (int i = 0; i < L; ++i) {
      h[i] *= mask_[i];
      w[i] = w_[i] + qs * h[i];
    }
    const S u_hat = Eigen::Map<const Eigen::Array<S, L, 1>>(h).matrix().dot(Eigen::Map<const Eigen::Array<S, L, 1>>(w).matrix());
    S delta = d0_;
    if (!startup) {
      const S x = std::fabs(e2);
      if (!(x < e_[B - 1])) delta = d_[B - 1];
      else {
        int n = 0;
        for (int k = 0; k < B; ++k) n += x >= e_[k];
        delta = d_[n - 1] + (x - e_[n - 1]) * slope_[n - 1];
      }
    }
    S u = u_hat + (s > 0 ? delta : (s < 0 ? -delta : S(0)));
    if (!std::isfinite(u)) return u_last_;
    u = std::clamp(u, u_min_, u_max_);
    for (int i = 0; i < L; ++i) w_[i] = w[i];
    x_prev_ = e2;
    dd_ = e2_dot;
    primed_ = true;
    elapsed_ += dt;
    u_last_ = u;
    return u;
  }

 private:
  alignas(64) S c0_[L], c1_[L], k_[L], mask_[L], w_[L];
  S e_[B], d_[B], slope_[B];
  S k_e2_, k_e2dot_, k1_, tau_, q_, q0_, d0_, t0_, u_min_, u_max_;
  S x_prev_ = 0, dd_ = 0, elapsed_ = 0, u_last_ = 0;
  bool primed_ = false;
};

}  // namespace nanfsmc::bench
