#pragma once
// The paper preset: every number the paper fixes, and for each choice it leaves open the reading
// documented in README "Choices the paper leaves open". References are to the paper's equations,
// tables and sections.
#include <array>
#include <cmath>
#include <string>

#include "nanfsmc/core/adaptive_neural_smc.hpp"
#include "nanfsmc/core/pid.hpp"
#include "nanfsmc/plants/coupled_tank.hpp"

namespace nanfsmc::paper {

constexpr int kNeurons = 15;      ///< Sec. III.A
constexpr int kBreakpoints = 16;  ///< Sec. III.B: e_0 .. e_15

template <typename Scalar>
using NanfsmcController = Nanfsmc<Scalar, kNeurons, kBreakpoints>;
template <typename Scalar>
using AnsmcController = Ansmc<Scalar, kNeurons>;

/// Table I with C1 = C2 = 0.55 (fitted to the steady voltages of Fig. 15).
template <typename Scalar>
typename CoupledTank<Scalar>::Params coupled_tank() { return {}; }

/// RBF centres on a 5 x 3 grid, e_bar in {-1,-0.5,0,0.5,1}, e_bar_dot in {-0.1,0,0.1} (Fig. 5),
/// equal widths rho^2 = 0.35 (Sec. IV).
template <typename Scalar>
typename RbfNetwork<Scalar, 2, kNeurons>::Params rbf() {
  using Rbf = RbfNetwork<Scalar, 2, kNeurons>;
  typename Rbf::Params p;
  throw_if_error(Rbf::grid_centres({std::vector<Scalar>{Scalar(-1), Scalar(-0.5), Scalar(0), Scalar(0.5), Scalar(1)},
                                  std::vector<Scalar>{Scalar(-0.1), Scalar(0), Scalar(0.1)}}, p.centres));
  p.set_equal_width(std::sqrt(Scalar(0.35)));
  return p;
}

/// The fuzzy table of Sec. III.B / Fig. 7.
template <typename Scalar>
typename TsGainTable<Scalar, kBreakpoints>::Params fuzzy_table() {
  return {{Scalar(0), Scalar(0.1), Scalar(0.15), Scalar(0.2), Scalar(0.25), Scalar(0.3), Scalar(0.35), Scalar(0.4),
           Scalar(0.6), Scalar(0.8), Scalar(1.2), Scalar(1.6), Scalar(2), Scalar(2.5), Scalar(3), Scalar(4)},
          {Scalar(0.04), Scalar(0.06), Scalar(0.08), Scalar(0.1), Scalar(0.2), Scalar(0.23), Scalar(0.24), Scalar(0.25),
           Scalar(0.26), Scalar(0.3), Scalar(0.34), Scalar(0.38), Scalar(0.42), Scalar(0.46), Scalar(0.5), Scalar(0.6)}};
}

/// Shared part of NANFSMC and ANSMC (Sec. IV): k1 = 0.1, k = 1/30, rho^2 = 0.35, Q^-1 = 0.012
/// after an 11 s start-up with Q^-1 = 0.046 and delta_bar = 0.3; per-sample adaptation; gamma = 0;
/// derivative filter tau = 1 s; pump limits [0, 12] V.
template <typename Controller>
typename Controller::Params adaptive_common() {
  using Scalar = typename Controller::Scalar;
  typename Controller::Params p;
  p.rbf = rbf<Scalar>();
  p.surface = {Scalar(0.1), Scalar(1.0 / 30.0), Scalar(1.0 / 30.0), false};
  p.derivative.tau_s = Scalar(1);
  p.law.Q_inv = Scalar(0.012);
  p.law.form = AdaptationForm::per_sample;
  p.smc = {Scalar(0), Scalar(1), Scalar(0)};
  p.startup = {Scalar(11), Scalar(0.046), Scalar(0.3)};
  p.u_min = Scalar(0);
  p.u_max = Scalar(12);
  return p;
}

template <typename Scalar>
typename NanfsmcController<Scalar>::Params nanfsmc() {
  auto p = adaptive_common<NanfsmcController<Scalar>>();
  p.gain = fuzzy_table<Scalar>();
  return p;
}

template <typename Scalar>
typename AnsmcController<Scalar>::Params ansmc() {
  auto p = adaptive_common<AnsmcController<Scalar>>();
  p.gain.delta_bar = Scalar(0.1);
  return p;
}

/// Table II gains (kp [V/cm], ki [V/(cm s)], kd [V s/cm]) of cases 1..7; case 1 is the one chosen.
constexpr std::array<std::array<double, 3>, 7> kPidCases = {{{1.0, 0.0458, 1.2},
                                                             {1.1, 0.0458, 1.2},
                                                             {0.9, 0.0458, 1.2},
                                                             {1.0, 0.0458, 1.3},
                                                             {1.0, 0.0458, 1.1},
                                                             {1.0, 0.0448, 1.2},
                                                             {1.0, 0.0468, 1.2}}};

/// PID of Eq. (31), Table II case `case_no` (1..7), derivative filter tau = 1 s, limits [0, 12] V,
/// no anti-windup (Eq. (31) as written; see README).
template <typename Scalar>
typename Pid<Scalar>::Params pid(int case_no = 1) {
  typename Pid<Scalar>::Params p;
  if (case_no < 1 || case_no > 7) throw_if_error(detail::error("case_no", case_no, "Table II has cases 1..7"));
  const auto& g = kPidCases[std::size_t(case_no - 1)];
  p.kp = Scalar(g[0]);
  p.ki = Scalar(g[1]);
  p.kd = Scalar(g[2]);
  p.derivative.tau_s = Scalar(1);
  p.u_min = Scalar(0);
  p.u_max = Scalar(12);
  p.anti_windup = AntiWindup::none;
  return p;
}

}  // namespace nanfsmc::paper
