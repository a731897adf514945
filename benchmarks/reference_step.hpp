// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The straightforward NANFSMC step: the paper's equations written out as they read, with no
// layout or inference tricks -- one std::exp per neuron (Eq. 8), the Sugeno weighted average over
// all 2N-1 mirrored sets (Eq. 30). The reference the library's fast paths are tested against
// (tests/core/test_fast_paths.cpp) and the "straightforward" peer in bench_step.
// Same state machine as AdaptiveNeuralSmc: filtered derivative, start-up schedule with the same
// compensated clock, per-sample adaptation, update then output, sgn(S), limits.
#include <algorithm>
#include <cmath>

#include "nanfsmc/core/adaptive_neural_smc.hpp"

namespace nanfsmc::bench {

template <typename S, int N, int B>
class ReferenceStep {
 public:
  using Params = typename Nanfsmc<S, N, B>::Params;
  explicit ReferenceStep(const Params& p) : p_(p) { u_last_ = std::clamp(S(0), p.u_min, p.u_max); }

  S step(S reference, S measurement, S dt) {
    if (!(std::isfinite(dt) && dt > 0 && std::isfinite(reference) && std::isfinite(measurement))) return u_last_;
    const S e2 = reference - measurement;                                                   // (17)
    const S tau = p_.derivative.tau_s;
    const S e2_dot = primed_ ? (tau * d_ + (e2 - x_prev_)) / (tau + dt) : S(0);
    const S eb = p_.surface.k_e2 * e2, ebd = p_.surface.k_e2dot * e2_dot;
    const S s = ebd + p_.surface.k1 * eb;                                                  // (16)
    S h[N];
    for (int i = 0; i < N; ++i) {                                                          // (8)
      const S a = eb - p_.rbf.centres(0, i), b = ebd - p_.rbf.centres(1, i);
      h[i] = std::exp(-(a * a + b * b) / (S(2) * p_.rbf.rho(i) * p_.rbf.rho(i)));
    }
    const bool startup = elapsed_ < p_.startup.duration_s;
    const S q = startup ? p_.startup.Q_inv : p_.law.Q_inv;
    S w[N], u_hat = 0;
    for (int i = 0; i < N; ++i) w[i] = w_[i] + q * s * h[i];                              // (26)
    for (int i = 0; i < N; ++i) u_hat += h[i] * w[i];                                      // (6)
    const S delta = startup ? p_.startup.delta_bar : weighted_average(e2);                 // (30)
    const S sgn = s > 0 ? S(1) : (s < 0 ? S(-1) : S(0));
    S u = u_hat + delta * sgn;                                                             // (28), (13), gamma = 0
    if (!std::isfinite(u)) return u_last_;
    u = std::clamp(u, p_.u_min, p_.u_max);
    for (int i = 0; i < N; ++i) w_[i] = w[i];
    x_prev_ = e2;
    d_ = e2_dot;
    primed_ = true;
    const S y = dt - carry_, t = elapsed_ + y;
    carry_ = (t - elapsed_) - y;
    elapsed_ = t;
    u_last_ = u;
    return u;
  }

  /// Eq. (30): sum over the 2N-1 sets E_0, +-E_1 .. +-E_{N-1} of mu delta / sum of mu.
  S weighted_average(S e) const {
    const auto& t = p_.gain;
    S num = 0, den = 0;
    for (int i = 0; i < B; ++i)
      for (int side = 0; side < (i == 0 ? 1 : 2); ++side) {
        const S x = side == 0 ? e : -e;
        S mu;
        if (i == 0) mu = x <= -t.e[1] || x >= t.e[1] ? S(0) : (x <= 0 ? (x + t.e[1]) / t.e[1] : (t.e[1] - x) / t.e[1]);
        else if (i == B - 1) mu = x >= t.e[i] ? S(1) : (x <= t.e[i - 1] ? S(0) : (x - t.e[i - 1]) / (t.e[i] - t.e[i - 1]));
        else if (x <= t.e[i - 1] || x >= t.e[i + 1]) mu = S(0);
        else mu = x <= t.e[i] ? (x - t.e[i - 1]) / (t.e[i] - t.e[i - 1]) : (t.e[i + 1] - x) / (t.e[i + 1] - t.e[i]);
        num += mu * t.delta_bar[i];
        den += mu;
      }
    return den > 0 ? num / den : t.delta_bar[B - 1];
  }
  const S* weights() const { return w_; }

 private:
  Params p_;
  S w_[N]{};
  S x_prev_ = 0, d_ = 0, elapsed_ = 0, carry_ = 0, u_last_ = 0;
  bool primed_ = false;
};

}  // namespace nanfsmc::bench
