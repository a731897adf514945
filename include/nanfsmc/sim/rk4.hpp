// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Fixed-step classical Runge-Kutta (RK4) over one sample period with a zero-order-hold input:
// `substeps` RK4 steps of h = dt_s / substeps, then plant.project(x) after each step.
#include "nanfsmc/plants/plant.hpp"

namespace nanfsmc {

/// One classical RK4 step of length h [s] of plant from x with input u held.
template <typename Plant>
typename Plant::State rk4_step(const Plant& plant, const typename Plant::State& x, const typename Plant::Input& u,
                               typename Plant::Scalar h) {
  using Scalar = typename Plant::Scalar;
  const auto k1 = plant.derivative(x, u);
  const auto k2 = plant.derivative((x + Scalar(0.5) * h * k1).eval(), u);
  const auto k3 = plant.derivative((x + Scalar(0.5) * h * k2).eval(), u);
  const auto k4 = plant.derivative((x + h * k3).eval(), u);
  typename Plant::State out = x + (h / Scalar(6)) * (k1 + Scalar(2) * k2 + Scalar(2) * k3 + k4);
  plant.project(out);
  return out;
}

/// Integrates plant over dt_s with the input held, in `substeps` RK4 steps.
template <typename Plant>
typename Plant::State integrate_zoh(const Plant& plant, typename Plant::State x, const typename Plant::Input& u,
                                    typename Plant::Scalar dt_s, int substeps) {
  static_assert(is_plant_v<Plant>, "integrate_zoh: type does not satisfy the plant interface (plants/plant.hpp)");
  const typename Plant::Scalar h = dt_s / typename Plant::Scalar(substeps);
  for (int i = 0; i < substeps; ++i) x = rk4_step(plant, x, u, h);
  return x;
}

/// integrate_zoh that asks stop() -> bool before each sub-step: false, x partly integrated, when it
/// said true (a cancel request that reaches inside a long sample). The same arithmetic otherwise.
template <typename Plant, typename Stop>
bool integrate_zoh_until(const Plant& plant, typename Plant::State& x, const typename Plant::Input& u,
                         typename Plant::Scalar dt_s, int substeps, Stop&& stop) {
  static_assert(is_plant_v<Plant>, "integrate_zoh_until: type does not satisfy the plant interface (plants/plant.hpp)");
  const typename Plant::Scalar h = dt_s / typename Plant::Scalar(substeps);
  for (int i = 0; i < substeps; ++i) {
    if (stop()) return false;
    x = rk4_step(plant, x, u, h);
  }
  return true;
}

}  // namespace nanfsmc
