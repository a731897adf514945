// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The robust preset's numbers (presets/robust.hpp) as compile-time constants, without std::vector,
// std::string or a heap: what firmware includes. presets/robust.hpp builds its run-time Params from
// these same functions; kNanfsmc<Scalar> is the robust NANFSMC as a constexpr value, verified at
// compile time where it is used (Controller::Verified), and NanfsmcConstexprController<Scalar> the
// firmware controller configured from it (the PIL application of firmware/app/).
#include "nanfsmc/presets/paper_constexpr.hpp"

namespace nanfsmc::robust {

/// Adaptation settings chosen by scripts/choose_robust.cpp (see docs/howto/robust.md).
constexpr double kNu = 0.05;           ///< e-modification leakage nu
constexpr double kSigma = 0.0;         ///< sigma-modification leakage
constexpr double kDeadZone = 0.005;    ///< dead zone on |S|
constexpr double kWMax = 10.0;         ///< ||w||_2 <= w_max [V]

/// Plausibility guards of the coupled tank (30 cm tanks, level in cm, pump in V).
template <typename Scalar>
constexpr typename StepGuard<Scalar>::Params coupled_tank_guard() {
  typename StepGuard<Scalar>::Params g{};
  g.measurement_min = Scalar(-5);
  g.measurement_max = Scalar(35);
  g.measurement_rate_max = Scalar(500);
  g.reference_min = Scalar(0);
  g.reference_max = Scalar(28);
  g.hold_timeout_s = Scalar(5);
  g.safe_command = Scalar(0);
  return g;
}

/// Bounded-adaptation options on top of any adaptive controller's parameters (Params or
/// ConstexprParams).
template <typename Params>
constexpr void make_robust(Params& p) {
  using Scalar = decltype(p.u_max);
  p.law.nu = Scalar(kNu);
  p.law.sigma = Scalar(kSigma);
  p.law.dead_zone = Scalar(kDeadZone);
  p.law.w_max = Scalar(kWMax);
  p.law.projection = WeightProjection::ball;
  p.freeze_adaptation_when_saturated = true;
  p.guard = coupled_tank_guard<Scalar>();
}

/// The robust NANFSMC (paper::kNanfsmc plus make_robust) as a constexpr value.
template <typename Scalar>
inline constexpr typename paper::NanfsmcController<Scalar>::ConstexprParams kNanfsmc = [] {
  auto p = paper::kNanfsmc<Scalar>;
  make_robust(p);
  return p;
}();

/// The robust NANFSMC with kNanfsmc's settings as compile-time constants and the TS table's
/// interpolation fixed (as paper::NanfsmcConstexprController): configured by
/// configure(Verified<kNanfsmc<Scalar>>{}) only.
template <typename Scalar>
using NanfsmcConstexprController =
    AdaptiveNeuralSmc<Scalar, paper::kNeurons, FuzzyGain<Scalar, paper::kBreakpoints, FuzzyInference::interpolation>, 2,
                      ConstexprSettings<kNanfsmc<Scalar>>>;

}  // namespace nanfsmc::robust
