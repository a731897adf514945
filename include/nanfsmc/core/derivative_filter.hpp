#pragma once
// Filtered ("dirty") derivative: tau * d' + d = dx/dt, backward Euler per sample:
//   d_k = (tau d_{k-1} + (x_k - x_{k-1})) / (tau + dt)
// tau_s = 0 gives the raw backward difference (x_k - x_{k-1}) / dt. The paper does not say how
// e2_dot is formed; on a noisy level a raw difference at 100 Hz amplifies 0.1 cm of noise to
// ~14 cm/s, so the presets use tau_s = 1 s.
#include "nanfsmc/core/config_error.hpp"

namespace nanfsmc {

template <typename Scalar>
class DerivativeFilter {
 public:
  struct Params {
    Scalar tau_s = Scalar(1);  ///< filter time constant [s], >= 0
  };
  static constexpr ConfigError validate(const Params& p) { return detail::require_non_negative("derivative_tau_s", p.tau_s); }

  DerivativeFilter() = default;
  explicit DerivativeFilter(const Params& p) : p_(p) { throw_if_error(validate(p)); }
  void set_params(const Params& p) { p_ = p; }
  const Params& params() const { return p_; }

  /// The derivative that `commit` would store for input x after dt_s; pure.
  Scalar peek(Scalar x, Scalar dt_s) const {
    if (!primed_) return Scalar(0);
    return (p_.tau_s * d_ + (x - x_prev_)) / (p_.tau_s + dt_s);
  }
  void commit(Scalar x, Scalar d) {
    x_prev_ = x;
    d_ = d;
    primed_ = true;
  }
  Scalar update(Scalar x, Scalar dt_s) {
    const Scalar d = peek(x, dt_s);
    commit(x, d);
    return d;
  }
  Scalar value() const { return d_; }
  void reset() { primed_ = false; d_ = Scalar(0); x_prev_ = Scalar(0); }

  /// The filter's whole memory: the last input x_{k-1}, the last derivative d_{k-1}, and whether
  /// there is a last sample (before the first one the derivative is 0).
  struct State {
    Scalar x_prev = 0;
    Scalar d = 0;
    bool primed = false;
  };
  State state() const { return {x_prev_, d_, primed_}; }
  static ConfigError validate_state(const State& s) {
    if (auto e = detail::require_finite("derivative_x_prev", s.x_prev)) return e;
    return detail::require_finite("derivative_d", s.d);
  }
  void set_state(const State& s) {
    x_prev_ = s.x_prev;
    d_ = s.d;
    primed_ = s.primed;
  }

 private:
  Params p_{};
  Scalar x_prev_ = 0, d_ = 0;
  bool primed_ = false;
};

}  // namespace nanfsmc
