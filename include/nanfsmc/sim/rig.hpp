#pragma once
// The virtual rig: what belongs to the experiment and not to any controller.
// Sample time Ts, RK4 sub-steps inside it (zero-order hold), a transport delay on the
// measurement, seeded Gaussian sensor noise, and pump limits [u_min, u_max].
#include <cmath>
#include <cstdint>

#include "nanfsmc/core/config_error.hpp"

namespace nanfsmc {

/// Which output the error indices are computed on.
enum class MetricSignal {
  measured,  ///< what the rig's sensor shows (delayed, noisy): what a real experiment can compute
  truth,     ///< the plant's true output
};

template <typename Scalar>
struct RigConfig {
  Scalar Ts_s = Scalar(0.01);       ///< sample time [s]; the paper gives none: 100 Hz (note 2)
  int substeps = 4;                 ///< RK4 steps per sample (>= 1)
  Scalar delay_s = Scalar(0);       ///< measurement transport delay [s], rounded to samples
  Scalar noise_std = Scalar(0);  ///< sensor noise standard deviation [output unit]
  std::uint64_t seed = 1;           ///< noise seed
  Scalar u_min = Scalar(0);       ///< input limits [input unit]: a pump cannot drain
  Scalar u_max = Scalar(12);      ///< not in the paper; figures stay below ~6 V (note 9)
  int record_every = 1;             ///< keep every n-th sample in the trace (>= 1)

  int delay_samples() const { return static_cast<int>(std::lround(delay_s / Ts_s)); }

  static ConfigError validate(const RigConfig& r) {
    if (auto e = detail::require_positive("Ts_s", r.Ts_s)) return e;
    if (r.substeps < 1) return detail::error("substeps", r.substeps, "must be >= 1");
    if (auto e = detail::require_non_negative("delay_s", r.delay_s)) return e;
    if (auto e = detail::require_non_negative("noise_std", r.noise_std)) return e;
    if (auto e = detail::require_finite("u_min", r.u_min)) return e;
    if (auto e = detail::require_positive("u_max", r.u_max)) return e;
    if (!(r.u_max > r.u_min)) return detail::error("u_max", double(r.u_max), "must be > u_min");
    if (r.record_every < 1) return detail::error("record_every", r.record_every, "must be >= 1");
    return {};
  }
};

}  // namespace nanfsmc
