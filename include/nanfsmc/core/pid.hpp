#pragma once
// PID baseline, paper Eq. (31):  u = kp e2 + ki int e2 dt + kd e2_dot,  clipped to [u_min, u_max].
// e2_dot is the filtered derivative of DerivativeFilter (tau_s; 0 = raw difference).
// Anti-windup is an option: the paper does not mention one.
//  - none:             the integrator runs free (Eq. (31) as written)
//  - clamping:         conditional integration: no integration while clipped in the same direction
//  - back_calculation: int += (e2 + kt (u_sat - u_raw) / ki) dt, tracking gain kt [1/s]
// Real-time contract as for AdaptiveNeuralSmc: no allocation, no exceptions, bounded time.
#include <algorithm>
#include <cmath>

#include "nanfsmc/core/config_error.hpp"
#include "nanfsmc/core/derivative_filter.hpp"
#include "nanfsmc/core/diagnostics.hpp"
#include "nanfsmc/core/status.hpp"

namespace nanfsmc {

enum class AntiWindup { none, clamping, back_calculation };
enum class DerivativeOn { error, measurement };

template <typename Scalar_>
class Pid {
 public:
  using Scalar = Scalar_;
  using Diagnostics = ChannelDiagnostics<Scalar>;

  struct Params {
    Scalar kp = Scalar(1);        ///< [V/cm]
    Scalar ki = Scalar(0.0458);   ///< [V/(cm s)]
    Scalar kd = Scalar(1.2);      ///< [V s/cm]
    typename DerivativeFilter<Scalar>::Params derivative{};
    Scalar u_min_V = Scalar(0);
    Scalar u_max_V = Scalar(12);
    AntiWindup anti_windup = AntiWindup::none;
    Scalar kt = Scalar(1);        ///< back-calculation tracking gain [1/s] (> 0)
    DerivativeOn derivative_on = DerivativeOn::error;  ///< Eq. (31): on the error
  };

  static ConfigError validate(const Params& p) {
    if (auto e = detail::require_non_negative("kp", p.kp)) return e;
    if (auto e = detail::require_non_negative("ki", p.ki)) return e;
    if (auto e = detail::require_non_negative("kd", p.kd)) return e;
    if (auto e = DerivativeFilter<Scalar>::validate(p.derivative)) return e;
    if (auto e = detail::require_finite("u_min_V", p.u_min_V)) return e;
    if (auto e = detail::require_positive("u_max_V", p.u_max_V)) return e;
    if (!(p.u_max_V > p.u_min_V)) return detail::error("u_max_V", double(p.u_max_V), "must be > u_min_V");
    if (auto e = detail::require_positive("kt", p.kt)) return e;
    return {};
  }

  explicit Pid(const Params& p) { throw_if_error(configure(p)); }
  Pid() = default;
  ConfigError configure(const Params& p) {
    if (auto e = validate(p)) return e;
    p_ = p;
    derivative_.set_params(p.derivative);
    reset();
    return {};
  }
  void reset() {
    integral_ = 0;
    derivative_.reset();
    u_last_ = std::clamp(Scalar(0), p_.u_min_V, p_.u_max_V);
    diag_ = Diagnostics{};
    diag_.u_V = u_last_;
  }

  StepResult<Scalar> step(Scalar yd_cm, Scalar y_cm, Scalar dt_s) noexcept {
    Status st = Status::ok;
    if (!(std::isfinite(dt_s) && dt_s > Scalar(0))) st |= Status::dt_invalid;
    if (!std::isfinite(y_cm)) st |= Status::measurement_invalid;
    if (!std::isfinite(yd_cm)) st |= Status::reference_invalid;
    if (is_fault(st)) return reject(st);

    const Scalar e2 = yd_cm - y_cm;
    const Scalar d_in = p_.derivative_on == DerivativeOn::error ? e2 : -y_cm;
    const Scalar d = derivative_.peek(d_in, dt_s);
    const Scalar i_prop = integral_ + e2 * dt_s;
    Scalar u_raw = p_.kp * e2 + p_.ki * i_prop + p_.kd * d;
    Scalar integral = i_prop;
    Scalar u = std::clamp(u_raw, p_.u_min_V, p_.u_max_V);
    if (u_raw > p_.u_max_V) st |= Status::saturated_high;
    if (u_raw < p_.u_min_V) st |= Status::saturated_low;
    switch (p_.anti_windup) {
      case AntiWindup::none: break;
      case AntiWindup::clamping:
        if ((has(st, Status::saturated_high) && e2 > 0) || (has(st, Status::saturated_low) && e2 < 0)) integral = integral_;
        break;
      case AntiWindup::back_calculation:
        if (p_.ki > Scalar(0)) integral += p_.kt * (u - u_raw) / p_.ki * dt_s;
        break;
    }
    if (!std::isfinite(u_raw) || !std::isfinite(integral)) return reject(Status::internal_fault);

    derivative_.commit(d_in, d);
    integral_ = integral;
    u_last_ = u;
    diag_ = Diagnostics{e2, p_.derivative_on == DerivativeOn::error ? d : -d, Scalar(0), u_raw, Scalar(0), Scalar(0), Scalar(0), u, st};
    return {u, st};
  }

  const Diagnostics& diagnostics() const { return diag_; }
  const Params& params() const { return p_; }
  Scalar integral() const { return integral_; }  ///< int e2 dt [cm s]
  Scalar last_command_V() const { return u_last_; }

 private:
  StepResult<Scalar> reject(Status st) {
    diag_.status = st;
    diag_.u_V = u_last_;
    return {u_last_, st};
  }
  Params p_{};
  DerivativeFilter<Scalar> derivative_{};
  Scalar integral_ = 0;
  Scalar u_last_ = 0;
  Diagnostics diag_{};
};

}  // namespace nanfsmc
