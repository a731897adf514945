#pragma once
// What one control step computed, for traces and plots (read after `step`).
#include "nanfsmc/core/status.hpp"

namespace nanfsmc {

template <typename Scalar>
struct ChannelDiagnostics {
  Scalar e2_cm = 0;         ///< e2 = y_d - y, Eq. (17) [cm]
  Scalar e2_dot_cm_s = 0;   ///< filtered e2_dot [cm/s]
  Scalar S = 0;             ///< sliding surface, Eq. (16) (0 for PID)
  Scalar u_hat_V = 0;       ///< RBF output u_hat, Eq. (6) [V] (PID: P + I + D before limits)
  Scalar u_sd_V = 0;        ///< SMC term u_sd, Eq. (28) [V] (0 for PID)
  Scalar delta_bar = 0;     ///< robustness gain in use [V] (0 for PID)
  Scalar Q_inv = 0;         ///< adaptation gain in use (0 for PID)
  Scalar u_V = 0;           ///< command after limits [V]
  Status status = Status::ok;
};

}  // namespace nanfsmc
