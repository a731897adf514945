#pragma once
// The paper's controller numbers as compile-time constants, and the NANFSMC/ANSMC parameter sets
// built from them without std::vector, std::string or a heap: what firmware includes (presets/
// paper.hpp adds the PID cases, the plant, the rig and the benchmarks for the desktop, from these
// same constants). Sec. III-IV; the choices the paper leaves open are those of README "Choices the
// paper leaves open".
#include <array>
#include <cmath>

#include "nanfsmc/core/adaptive_neural_smc.hpp"

namespace nanfsmc::paper {

constexpr int kNeurons = 15;      ///< Sec. III.A
constexpr int kBreakpoints = 16;  ///< Sec. III.B: e_0 .. e_15

template <typename Scalar>
using NanfsmcController = Nanfsmc<Scalar, kNeurons, kBreakpoints>;
template <typename Scalar>
using AnsmcController = Ansmc<Scalar, kNeurons>;

/// RBF centre axes (Fig. 5): e_bar in {-1,-0.5,0,0.5,1}, e_bar_dot in {-0.1,0,0.1}; rho^2 (Sec. IV).
constexpr std::array<double, 5> kCentreAxisEBar{-1, -0.5, 0, 0.5, 1};
constexpr std::array<double, 3> kCentreAxisEBarDot{-0.1, 0, 0.1};
constexpr double kRho2 = 0.35;

/// The 5 x 3 grid of centres (e_bar, e_bar_dot), first input varying slowest.
constexpr std::array<std::array<double, 2>, kNeurons> kCentres = [] {
  std::array<std::array<double, 2>, kNeurons> c{};
  for (std::size_t i = 0; i < kCentreAxisEBar.size(); ++i)
    for (std::size_t j = 0; j < kCentreAxisEBarDot.size(); ++j)
      c[i * kCentreAxisEBarDot.size() + j] = {kCentreAxisEBar[i], kCentreAxisEBarDot[j]};
  return c;
}();
static_assert(kCentreAxisEBar.size() * kCentreAxisEBarDot.size() == kNeurons, "5 x 3 grid");

/// The fuzzy table of Sec. III.B / Fig. 7: breakpoints e_i [cm] and gains delta_bar_i [V].
constexpr std::array<double, kBreakpoints> kTableE{0, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.6, 0.8, 1.2, 1.6, 2, 2.5, 3, 4};
constexpr std::array<double, kBreakpoints> kTableDeltaBar{0.04, 0.06, 0.08, 0.1, 0.2, 0.23, 0.24, 0.25,
                                                          0.26, 0.3, 0.34, 0.38, 0.42, 0.46, 0.5, 0.6};

/// Sec. IV: k1, the normalization k = 1/30, Q^-1 after start-up, start-up (11 s, Q0^-1, delta_bar),
/// ANSMC's fixed delta_bar; and the open choices: derivative filter tau, pump limits [V].
constexpr double kK1 = 0.1, kKE2 = 1.0 / 30.0, kKE2Dot = 1.0 / 30.0;
constexpr double kQInv = 0.012, kStartupDuration_s = 11, kStartupQInv = 0.046, kStartupDeltaBar = 0.3;
constexpr double kAnsmcDeltaBar = 0.1;
constexpr double kDerivativeTau_s = 1, kUMin_V = 0, kUMax_V = 12;

/// A table in the controller's scalar type, converted at compile time (a float-only FPU then never
/// converts doubles at run time).
template <typename Scalar, std::size_t N>
constexpr std::array<Scalar, N> in_scalar(const std::array<double, N>& a) {
  std::array<Scalar, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = Scalar(a[i]);
  return out;
}
template <typename Scalar>
inline constexpr auto kCentresIn = [] {
  std::array<std::array<Scalar, 2>, kNeurons> c{};
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = in_scalar<Scalar>(kCentres[i]);
  return c;
}();
template <typename Scalar>
inline constexpr auto kTableEIn = in_scalar<Scalar>(kTableE);
template <typename Scalar>
inline constexpr auto kTableDeltaBarIn = in_scalar<Scalar>(kTableDeltaBar);

/// RBF centres on the 5 x 3 grid, equal widths rho^2 = 0.35.
template <typename Scalar>
typename RbfNetwork<Scalar, 2, kNeurons>::Params rbf() {
  typename RbfNetwork<Scalar, 2, kNeurons>::Params p;
  for (int i = 0; i < kNeurons; ++i)
    for (int j = 0; j < 2; ++j) p.centres(j, i) = kCentresIn<Scalar>[std::size_t(i)][std::size_t(j)];
  p.set_equal_width(std::sqrt(Scalar(kRho2)));
  return p;
}

/// The fuzzy table of Sec. III.B / Fig. 7.
template <typename Scalar>
typename TsGainTable<Scalar, kBreakpoints>::Params fuzzy_table() {
  typename TsGainTable<Scalar, kBreakpoints>::Params p;
  p.e = kTableEIn<Scalar>;
  p.delta_bar = kTableDeltaBarIn<Scalar>;
  return p;
}

/// Shared part of NANFSMC and ANSMC (Sec. IV): k1 = 0.1, k = 1/30, rho^2 = 0.35, Q^-1 = 0.012
/// after an 11 s start-up with Q^-1 = 0.046 and delta_bar = 0.3; per-sample adaptation; gamma = 0;
/// derivative filter tau = 1 s; pump limits [0, 12] V.
template <typename Controller>
typename Controller::Params adaptive_common() {
  using Scalar = typename Controller::Scalar;
  typename Controller::Params p;
  p.rbf = rbf<Scalar>();
  p.surface = {Scalar(kK1), Scalar(kKE2), Scalar(kKE2Dot), false};
  p.derivative.tau_s = Scalar(kDerivativeTau_s);
  p.law.Q_inv = Scalar(kQInv);
  p.law.form = AdaptationForm::per_sample;
  p.smc = {Scalar(0), Scalar(1), Scalar(0)};
  p.startup = {Scalar(kStartupDuration_s), Scalar(kStartupQInv), Scalar(kStartupDeltaBar)};
  p.u_min = Scalar(kUMin_V);
  p.u_max = Scalar(kUMax_V);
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
  p.gain.delta_bar = Scalar(kAnsmcDeltaBar);
  return p;
}

}  // namespace nanfsmc::paper
