#pragma once
// Adaptive law of the RBF output weights, paper Eq. (26):  w_dot = Q^-1 h S,  w(0) = 0.
//
// Two discrete forms (paper-reading note 3):
//  - continuous: w <- w + Q^-1 h S dt   (Euler integration of Eq. (26) as written)
//  - per_sample: w <- w + Q^-1 h S      (no dt factor, as usual on microcontrollers)
// per_sample is the same law with an effective continuous gain Q^-1 / Ts. The paper preset uses
// per_sample: with the continuous form and S ~ 0.02, u_hat would need minutes to reach the ~3 V
// the pump needs, contradicting the fast start of Figs. 11-12.
#include <limits>

#include "nanfsmc/core/config_error.hpp"

namespace nanfsmc {

enum class AdaptationForm { continuous, per_sample };

template <typename Scalar>
struct AdaptiveLaw {
  struct Params {
    Scalar Q_inv = Scalar(0.012);  ///< adaptation gain Q^-1 after start-up (> 0)
    AdaptationForm form = AdaptationForm::per_sample;
    /// Optional bound |w_i| <= w_max (projection); +inf (default) is the paper's law.
    Scalar w_max = std::numeric_limits<Scalar>::infinity();
  };
  static ConfigError validate(const Params& p) {
    if (auto e = detail::require_positive("Q_inv", p.Q_inv)) return e;
    if (!(p.w_max > Scalar(0))) return detail::error("w_max", double(p.w_max), "must be > 0 (or +inf)");
    return {};
  }

  /// One update of w with gain Q_inv (which may come from the start-up schedule).
  template <typename Weights, typename Activations>
  static void update(const Params& p, Scalar Q_inv, Weights& w, const Activations& h, Scalar S, Scalar dt_s) {
    const Scalar step = p.form == AdaptationForm::continuous ? Q_inv * S * dt_s : Q_inv * S;
    w.noalias() += step * h;
    if (p.w_max < std::numeric_limits<Scalar>::infinity()) w = w.cwiseMax(-p.w_max).cwiseMin(p.w_max);
  }
};

}  // namespace nanfsmc
