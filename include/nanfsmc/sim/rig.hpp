// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The virtual rig: what belongs to the experiment and not to any controller.
// Sample time Ts, RK4 sub-steps inside it (zero-order hold), a transport delay on the
// measurement, seeded Gaussian sensor noise, and pump limits [u_min, u_max].
#include <climits>
#include <cmath>
#include <cstdint>

#include "nanfsmc/core/config_error.hpp"

namespace nanfsmc {

/// Which output the error indices are computed on.
enum class MetricSignal {
  measured,  ///< what the rig's sensor shows (delayed, noisy): what a real experiment can compute
  truth,     ///< the plant's true output
};

/// The virtual rig: sample time, RK4 sub-steps, transport delay, seeded sensor noise, input limits,
/// and the optional sensor and actuator effects. Its units are the plant's (output unit, input unit).
/// \tparam Scalar float or double.
template <typename Scalar>
struct RigConfig {
  Scalar Ts_s = Scalar(0.01);       ///< sample time [s]; the paper gives none: 100 Hz, usual for such a rig
  int substeps = 4;                 ///< RK4 steps per sample (>= 1)
  Scalar delay_s = Scalar(0);       ///< measurement transport delay [s], rounded to samples
  Scalar noise_std = Scalar(0);  ///< sensor noise standard deviation [output unit]
  std::uint64_t seed = 1;           ///< noise seed
  Scalar u_min = Scalar(0);       ///< input limits [input unit]: a pump cannot drain
  Scalar u_max = Scalar(12);      ///< not in the paper; the paper's figures stay below ~6 V
  int record_every = 1;             ///< keep every n-th sample in the trace (>= 1)

  // Rig effects beyond delay and white noise (sim/sensor.hpp, sim/actuator.hpp); all off at 0.
  Scalar sensor_tau_s = Scalar(0);       ///< first-order low-pass of the sensor amplifier [s]
  Scalar noise_tau_s = Scalar(0);        ///< coloured noise: time constant of its first-order filter [s] (0: white)
  Scalar noise_per_output = Scalar(0);   ///< extra noise std per output unit of |true output| [1]
  Scalar noise_per_command = Scalar(0);  ///< extra noise std per input unit of |applied command| [output unit / input unit]
  Scalar quantization = Scalar(0);       ///< ADC step of the measurement [output unit] (0: none)
  Scalar pump_tau_s = Scalar(0);         ///< first-order lag of the actuator [s]
  Scalar pump_dead_zone = Scalar(0);     ///< actuator dead zone [input unit]

  /// delay_s / Ts_s rounded to whole samples; valid after `validate` (which checks it fits an int).
  int delay_samples() const {
    const double n = std::round(double(delay_s) / double(Ts_s));
    return n >= 0 && n <= double(INT_MAX) ? static_cast<int>(n) : 0;
  }

  /// Number of samples in duration_s (rounded, as the closed loop runs them): an error when
  /// duration_s is not finite, shorter than one sample, or the count does not fit a long.
  ConfigError sample_count(Scalar duration_s, long& out) const {
    out = 0;
    if (auto e = detail::require_positive("duration_s", duration_s)) return e;
    if (!(Ts_s > Scalar(0)) || !detail::finite(Ts_s)) return detail::error("Ts_s", double(Ts_s), "must be finite and > 0");
    if (duration_s < Ts_s) return detail::error("duration_s", double(duration_s), "must be >= Ts_s (at least one sample)");
    const double n = std::floor(double(duration_s) / double(Ts_s) + 0.5);
    // LONG_MAX is not exact in double: compare with 2^63 (or 2^31) from below
    if (!(n < double(LONG_MAX))) return detail::error("duration_s", double(duration_s), "duration_s / Ts_s does not fit a long");
    out = static_cast<long>(n);
    return {};
  }

  /// Checks every field; the error names the first bad parameter and its value.
  static ConfigError validate(const RigConfig& r) {
    if (auto e = detail::require_positive("Ts_s", r.Ts_s)) return e;
    if (r.substeps < 1) return detail::error("substeps", r.substeps, "must be >= 1");
    if (auto e = detail::require_non_negative("delay_s", r.delay_s)) return e;
    if (!(std::round(double(r.delay_s) / double(r.Ts_s)) <= double(INT_MAX)))
      return detail::error("delay_s", double(r.delay_s), "delay_s / Ts_s does not fit an int (samples)");
    if (auto e = detail::require_non_negative("noise_std", r.noise_std)) return e;
    if (auto e = detail::require_finite("u_min", r.u_min)) return e;
    if (auto e = detail::require_positive("u_max", r.u_max)) return e;
    if (!(r.u_max > r.u_min)) return detail::error("u_max", double(r.u_max), "must be > u_min");
    if (r.record_every < 1) return detail::error("record_every", r.record_every, "must be >= 1");
    if (auto e = validate_effects(r)) return e;
    return {};
  }

  /// The rig effects of sim/sensor.hpp and sim/actuator.hpp: each finite and >= 0; the dead zone
  /// narrower than the input range, 1 / quantization finite.
  static ConfigError validate_effects(const RigConfig& r) {
    if (auto e = detail::require_non_negative("sensor_tau_s", r.sensor_tau_s)) return e;
    if (auto e = detail::require_non_negative("noise_tau_s", r.noise_tau_s)) return e;
    if (auto e = detail::require_non_negative("noise_per_output", r.noise_per_output)) return e;
    if (auto e = detail::require_non_negative("noise_per_command", r.noise_per_command)) return e;
    if (auto e = detail::require_non_negative("quantization", r.quantization)) return e;
    if (auto e = detail::require_non_negative("pump_tau_s", r.pump_tau_s)) return e;
    if (auto e = detail::require_non_negative("pump_dead_zone", r.pump_dead_zone)) return e;
    // a dead zone as wide as the input range would leave the pump at rest for every command
    const Scalar reach = std::fmax(std::fabs(r.u_min), std::fabs(r.u_max));
    if (r.pump_dead_zone > Scalar(0) && !(r.pump_dead_zone < reach))
      return detail::error("pump_dead_zone", double(r.pump_dead_zone), "must be < max(|u_min|, |u_max|): the pump would never deliver");
    if (r.quantization > Scalar(0) && !detail::finite(Scalar(1) / r.quantization))
      return detail::error("quantization", double(r.quantization), "too small: 1 / quantization overflows");
    return {};
  }
};

}  // namespace nanfsmc
