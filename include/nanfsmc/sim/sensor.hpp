// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The rig's level sensor between the plant's true output and what the controller reads. Per sample
// and output channel, from the delayed true output y_d (sim/transport_delay.hpp):
//   low-pass (the sensor amplifier):  y_f <- y_f + (1 - a_s)(y_d - y_f),  a_s = exp(-Ts / sensor_tau_s)
//   noise std:    sigma = noise_std + noise_per_output |y_true| + noise_per_command |u_applied|
//   noise:        white: n = sigma xi;  coloured (first-order filtered white noise, corner
//                 frequency 1 / (2 pi noise_tau_s)): n <- a_n n + sqrt(1 - a_n^2) sigma xi,
//                 a_n = exp(-Ts / noise_tau_s), so its stationary std is sigma
//   quantization (the ADC): y_m = q round((y_f + n) / q)
// with xi standard normal from the rig's seeded stream. Every stage is off at its default (0), and
// then the measurement is y_d + noise_std xi, the same numbers drawn in the same order as the
// plain rig. u_applied is the pump's output of the previous sample (the flow now running), so the
// noise can follow the pump's outflow; |y_true| lets it follow the level (the drainage).
// Configured once; `measure` neither allocates nor throws.
#include <cmath>

#include "nanfsmc/sim/gaussian_noise.hpp"
#include "nanfsmc/sim/rig.hpp"

namespace nanfsmc {

/// The rig's sensor model from the delayed true output to the measurement: low-pass, white or coloured
/// noise scaled by level and flow, quantization (RigConfig; all off at 0 but white noise_std).
/// \tparam Vector an Eigen vector of outputs.
template <typename Vector>
class SensorModel {
 public:
  /// The scalar type.
  using Scalar = typename Vector::Scalar;
  /// A sensor from the rig's settings, its low-pass started at initial_output.
  SensorModel(const RigConfig<Scalar>& rig, const Vector& initial_output)
      : rig_(rig), noise_(rig.seed), y_f_(initial_output), n_(Vector::Zero(initial_output.size())) {
    a_s_ = rig.sensor_tau_s > Scalar(0) ? std::exp(-rig.Ts_s / rig.sensor_tau_s) : Scalar(0);
    a_n_ = rig.noise_tau_s > Scalar(0) ? std::exp(-rig.Ts_s / rig.noise_tau_s) : Scalar(0);
    b_n_ = std::sqrt(Scalar(1) - a_n_ * a_n_);
    scaled_ = rig.noise_per_output > Scalar(0) || rig.noise_per_command > Scalar(0);
  }

  /// The measurement of sample k from the delayed true output, the true output now and the
  /// command the actuator applied in sample k - 1 (its first input channel's magnitude).
  Vector measure(const Vector& y_delayed, const Vector& y_true, Scalar u_applied_prev) {
    Vector y = y_delayed;
    if (rig_.sensor_tau_s > Scalar(0)) {
      y_f_ += (Scalar(1) - a_s_) * (y_delayed - y_f_);
      y = y_f_;
    }
    for (int c = 0; c < y.size(); ++c) {
      Scalar sigma = rig_.noise_std;
      if (scaled_) sigma += rig_.noise_per_output * std::fabs(y_true(c)) + rig_.noise_per_command * std::fabs(u_applied_prev);
      if (!(sigma > Scalar(0))) continue;
      if (rig_.noise_tau_s > Scalar(0)) {
        const Scalar xi = Scalar(noise_.standard_normal());
        n_(c) = started_ ? a_n_ * n_(c) + b_n_ * sigma * xi : sigma * xi;  // starts stationary
        y(c) += n_(c);
      } else {
        y(c) += Scalar(noise_(double(sigma)));
      }
    }
    started_ = true;
    if (rig_.quantization > Scalar(0))
      for (int c = 0; c < y.size(); ++c) y(c) = rig_.quantization * std::round(y(c) / rig_.quantization);
    return y;
  }

 private:
  RigConfig<Scalar> rig_;
  GaussianNoise noise_;
  Vector y_f_, n_;
  Scalar a_s_ = 0, a_n_ = 0, b_n_ = 1;
  bool scaled_ = false, started_ = false;
};

}  // namespace nanfsmc
