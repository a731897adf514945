// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What one control step computed, for traces and plots (read after `step`). Errors are in the
// plant's output unit, commands in its input unit (plants/plant.hpp: output_unit, input_unit).
#include "nanfsmc/core/status.hpp"

namespace nanfsmc {

/// One channel of the adaptive neural sliding-mode controller (ANSMC / NANFSMC).
template <typename Scalar>
struct ChannelDiagnostics {
  Scalar e2 = 0;            ///< e2 = y_d - y, Eq. (17) [output unit]
  Scalar e2_dot = 0;        ///< filtered e2_dot [output unit/s]
  Scalar S = 0;             ///< sliding surface, Eq. (16)
  Scalar u_hat = 0;         ///< RBF output u_hat, Eq. (6) [input unit]
  Scalar u_sd = 0;          ///< SMC term u_sd, Eq. (28) [input unit]
  Scalar delta_bar = 0;     ///< robustness gain in use [input unit]
  Scalar Q_inv = 0;         ///< adaptation gain in use
  Scalar command = 0;       ///< u = u_hat + u_sd after limits, Eq. (13) [input unit]
  /// Status flags of the step.
  Status status = Status::ok;
};

/// The PID baseline, Eq. (31): u = p + i + d, then clipped.
template <typename Scalar>
struct PidDiagnostics {
  Scalar e2 = 0;            ///< e2 = y_d - y, Eq. (17) [output unit]
  Scalar e2_dot = 0;        ///< filtered e2_dot [output unit/s]
  Scalar p = 0;             ///< kp e2 [input unit]
  Scalar i = 0;             ///< ki int e2 dt [input unit]
  Scalar d = 0;             ///< kd e2_dot [input unit] (derivative on the measurement: kd d(-y)/dt)
  Scalar raw_command = 0;   ///< p + i + d before the limits [input unit]
  Scalar command = 0;       ///< command after limits [input unit]
  /// Status flags of the step.
  Status status = Status::ok;
};

}  // namespace nanfsmc
