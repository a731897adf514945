// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The rig's pump between the command (after the rig's limits [u_min, u_max]) and the plant's input.
// Per sample and input channel:
//   dead zone:  v = 0 for |u| <= d, else u - d sgn(u)        (d = pump_dead_zone: the voltage the
//               pump needs before it delivers any flow; the flow gain above it is the plant's)
//   lag:        p <- p + (1 - a)(v - p),  a = exp(-Ts / pump_tau_s), p(0) = 0 (pump at rest)
// and the plant integrates over the sample with p held (ZOH). Both stages are off at their
// default (0): then the plant receives the command itself, bit for bit.
// Configured once; `apply` neither allocates nor throws.
#include <cmath>

#include "nanfsmc/sim/rig.hpp"

namespace nanfsmc {

/// The rig's pump model between the command and the plant input: dead zone, then first-order lag
/// (RigConfig::pump_dead_zone, pump_tau_s; both off at 0). \tparam Vector an Eigen vector of commands.
template <typename Vector>
class ActuatorModel {
 public:
  /// The scalar type.
  using Scalar = typename Vector::Scalar;
  /// A pump per input, at rest, from the rig's settings.
  ActuatorModel(const RigConfig<Scalar>& rig, int inputs)
      : dead_zone_(rig.pump_dead_zone), lag_(rig.pump_tau_s > Scalar(0)), p_(Vector::Zero(inputs)) {
    a_ = lag_ ? std::exp(-rig.Ts_s / rig.pump_tau_s) : Scalar(0);
  }

  /// What the plant receives in this sample for the command u.
  Vector apply(const Vector& u) {
    if (!(dead_zone_ > Scalar(0)) && !lag_) return u;
    Vector v = u;
    if (dead_zone_ > Scalar(0))
      for (int i = 0; i < v.size(); ++i)
        v(i) = std::fabs(u(i)) <= dead_zone_ ? Scalar(0) : u(i) - std::copysign(dead_zone_, u(i));
    if (lag_) {
      p_ += (Scalar(1) - a_) * (v - p_);
      return p_;
    }
    return v;
  }

 private:
  Scalar dead_zone_;
  bool lag_;
  Vector p_;
  Scalar a_ = 0;
};

}  // namespace nanfsmc
