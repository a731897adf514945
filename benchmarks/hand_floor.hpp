#pragma once
// The hand floor: the same NANFSMC equations as the library's step, written for this one
// configuration (2 inputs, paper table, gamma = 0, no boundary layer, per-sample law, update then
// output) with nothing the library does for generality or safety beyond the input checks: the
// centres on 16 padded lanes and the vectorized exp of core/lane_exp.hpp (Eq. 8), interpolation with
// precomputed slopes for the table (Eq. 30).
// What is left is the arithmetic of the equations; the benchmark compares the library against it.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "nanfsmc/core/adaptive_neural_smc.hpp"
#include "nanfsmc/core/lane_exp.hpp"

namespace nanfsmc::bench {

template <typename S, int N, int B>
class HandFloor {
  static constexpr int L = (N + 15) / 16 * 16;
  using A = Eigen::Array<S, L, 1>;

 public:
  using Params = typename Nanfsmc<S, N, B>::Params;
  explicit HandFloor(const Params& p) : p_(p) {
    c0_.setZero(); c1_.setZero(); k_.setZero(); w_.setZero(); mask_.setZero();
    for (int i = 0; i < N; ++i) {
      c0_(i) = p.rbf.centres(0, i);
      c1_(i) = p.rbf.centres(1, i);
      k_(i) = S(1) / (S(2) * p.rbf.rho(i) * p.rbf.rho(i));
      mask_(i) = S(1);
    }
    for (int i = 0; i + 1 < B; ++i) slope_[i] = (p.gain.delta_bar[i + 1] - p.gain.delta_bar[i]) / (p.gain.e[i + 1] - p.gain.e[i]);
  }

  S step(S reference, S measurement, S dt) {
    if (!(std::isfinite(dt) && dt > 0 && std::isfinite(reference) && std::isfinite(measurement))) return u_last_;
    const S e2 = reference - measurement;
    const S tau = p_.derivative.tau_s;
    const S e2_dot = primed_ ? (tau * d_ + (e2 - x_prev_)) / (tau + dt) : S(0);
    const S eb = p_.surface.k_e2 * e2, ebd = p_.surface.k_e2dot * e2_dot;
    const S s = ebd + p_.surface.k1 * eb;
    S arg[L], hv[L];
    Eigen::Map<A> arg_map(arg);
    arg_map = -((c0_ - eb).square() + (c1_ - ebd).square()) * k_;
    detail::lane_exp(arg, hv);
    const A h = Eigen::Map<const A>(hv) * mask_;
    const bool startup = elapsed_ < p_.startup.duration_s;
    const S q = startup ? p_.startup.Q_inv : p_.law.Q_inv;
    const A w = w_ + (q * s) * h;
    const S u_hat = (h * w).sum();
    S delta = p_.startup.delta_bar;
    if (!startup) {
      const S x = std::fabs(e2);
      if (!(x < p_.gain.e[B - 1])) delta = p_.gain.delta_bar[B - 1];
      else {
        int i = 0;
        for (int k = 1; k < B - 1; ++k) i += x >= p_.gain.e[k];
        delta = p_.gain.delta_bar[i] + (x - p_.gain.e[i]) * slope_[i];
      }
    }
    S u = u_hat + (s > 0 ? delta : (s < 0 ? -delta : S(0)));
    if (!std::isfinite(u)) return u_last_;
    u = std::clamp(u, p_.u_min, p_.u_max);
    w_ = w;
    x_prev_ = e2;
    d_ = e2_dot;
    primed_ = true;
    elapsed_ += dt;
    u_last_ = u;
    return u;
  }

 private:
  Params p_;
  A c0_, c1_, k_, w_, mask_;
  S slope_[B]{};
  S x_prev_ = 0, d_ = 0, elapsed_ = 0, u_last_ = 0;
  bool primed_ = false;
};

}  // namespace nanfsmc::bench
