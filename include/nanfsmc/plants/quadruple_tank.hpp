// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Quadruple-tank process, Johansson, IEEE TCST 8(3) 2000, Eq. (1) there (the paper's Fig. 2):
//   h1_dot = -a1/A1 sqrt(2 g h1) + a3/A1 sqrt(2 g h3) + gamma1 k1/A1 v1
//   h2_dot = -a2/A2 sqrt(2 g h2) + a4/A2 sqrt(2 g h4) + gamma2 k2/A2 v2
//   h3_dot = -a3/A3 sqrt(2 g h3) + (1 - gamma2) k2/A3 v2
//   h4_dot = -a4/A4 sqrt(2 g h4) + (1 - gamma1) k1/A4 v1
// State x = (h1, h2, h3, h4) [cm] (tanks 1, 2 lower, 3, 4 upper), input u = (v1, v2) pump voltages
// [V]. Pump 1 feeds tank 1 (fraction gamma1) and the upper tank 4 diagonally opposite (1 - gamma1);
// pump 2 feeds tank 2 (gamma2) and tank 3 (1 - gamma2). Tank 3 drains into tank 1, tank 4 into 2.
//
// Output: y = (h1, h2) in [cm], so that references and error indices are levels in cm as for the
// coupled tank. Johansson's measured output is kc (h1, h2) [V]; kc is kept as a parameter and is
// the gain of the linearization's C matrix (plants/quadruple_tank_linearization.hpp), as in his
// paper. sqrt is taken of max(h, 0); `project` clamps levels to [0, height_cm] (overflow).
#include <cmath>

#include "nanfsmc/core/config_error.hpp"
#include "nanfsmc/plants/plant.hpp"

namespace nanfsmc {

/// Johansson's quadruple-tank process (IEEE TCST 8(3), 2000, Eq. (1)): four tanks, two pumps,
/// outputs the lower levels (h1, h2) [cm]. State x = (h1, h2, h3, h4) [cm], input u = (v1, v2) [V].
/// \tparam Scalar_ float or double.
template <typename Scalar_>
class QuadrupleTank : public PlantTypes<Scalar_, 4, 2, 2> {
 public:
  /// The dimensions and vector types (4 states, 2 inputs, 2 outputs).
  using Base = PlantTypes<Scalar_, 4, 2, 2>;
  using typename Base::Input;
  using typename Base::Output;
  using typename Base::Scalar;
  using typename Base::State;
  static constexpr const char* output_unit = "cm";  ///< unit of y (references, errors)
  static constexpr const char* input_unit = "V";    ///< unit of u (commands)

  /// Defaults: Johansson's geometry with the minimum-phase setting P- (presets/quadruple_tank.hpp).
  struct Params {
    /// @{
    /// Cross sections A1..A4 [cm^2].
    Scalar A1_cm2 = Scalar(28), A2_cm2 = Scalar(32), A3_cm2 = Scalar(28), A4_cm2 = Scalar(32);  ///< cross sections
    /// @}
    /// @{
    /// Outlet holes a1..a4 of Eq. (1) [cm^2].
    Scalar outlet1_cm2 = Scalar(0.071), outlet2_cm2 = Scalar(0.057), outlet3_cm2 = Scalar(0.071), outlet4_cm2 = Scalar(0.057);  ///< outlet holes a1..a4 of Eq. (1)
    /// @}
    Scalar k1_cm3_Vs = Scalar(3.33);  ///< pump 1 gain [cm^3/(V s)]
    Scalar k2_cm3_Vs = Scalar(3.35);  ///< pump 2 gain [cm^3/(V s)]
    Scalar gamma1 = Scalar(0.70);     ///< valve 1: fraction of pump 1 flow into tank 1, in [0, 1]
    Scalar gamma2 = Scalar(0.60);     ///< valve 2: fraction of pump 2 flow into tank 2, in [0, 1]
    Scalar kc_V_cm = Scalar(0.5);     ///< level sensor gain [V/cm] (linearization C only)
    Scalar g_cm_s2 = Scalar(981);     ///< gravity [cm/s^2]
    Scalar height_cm = Scalar(20);    ///< tank height: overflow level [cm]

    /// Cross section A_(i+1) [cm^2], i = 0..3.
    Scalar A(int i) const { const Scalar v[4] = {A1_cm2, A2_cm2, A3_cm2, A4_cm2}; return v[i]; }
    /// Outlet hole a_(i+1) [cm^2], i = 0..3.
    Scalar outlet(int i) const { const Scalar v[4] = {outlet1_cm2, outlet2_cm2, outlet3_cm2, outlet4_cm2}; return v[i]; }
  };

  /// Checks every field; the error names the first bad parameter and its value.
  static ConfigError validate(const Params& p) {
    if (auto e = detail::require_positive("A1_cm2", p.A1_cm2)) return e;
    if (auto e = detail::require_positive("A2_cm2", p.A2_cm2)) return e;
    if (auto e = detail::require_positive("A3_cm2", p.A3_cm2)) return e;
    if (auto e = detail::require_positive("A4_cm2", p.A4_cm2)) return e;
    if (auto e = detail::require_positive("outlet1_cm2", p.outlet1_cm2)) return e;
    if (auto e = detail::require_positive("outlet2_cm2", p.outlet2_cm2)) return e;
    if (auto e = detail::require_positive("outlet3_cm2", p.outlet3_cm2)) return e;
    if (auto e = detail::require_positive("outlet4_cm2", p.outlet4_cm2)) return e;
    if (auto e = detail::require_positive("k1_cm3_Vs", p.k1_cm3_Vs)) return e;
    if (auto e = detail::require_positive("k2_cm3_Vs", p.k2_cm3_Vs)) return e;
    if (!(p.gamma1 >= Scalar(0) && p.gamma1 <= Scalar(1))) return detail::error("gamma1", double(p.gamma1), "must be in [0, 1]");
    if (!(p.gamma2 >= Scalar(0) && p.gamma2 <= Scalar(1))) return detail::error("gamma2", double(p.gamma2), "must be in [0, 1]");
    if (auto e = detail::require_positive("kc_V_cm", p.kc_V_cm)) return e;
    if (auto e = detail::require_positive("g_cm_s2", p.g_cm_s2)) return e;
    if (auto e = detail::require_positive("height_cm", p.height_cm)) return e;
    return {};
  }

  QuadrupleTank() = default;
  /// Throws std::invalid_argument naming the bad parameter.
  explicit QuadrupleTank(const Params& p) : p_(p) { throw_if_error(validate(p)); }
  /// The parameters.
  const Params& params() const { return p_; }

  /// Outflow of tank i (0-based) [cm^3/s]: a_i sqrt(2 g max(h_i, 0)); NaN for a NaN level.
  Scalar outflow(int i, Scalar h_cm) const {
    return p_.outlet(i) * std::sqrt(Scalar(2) * p_.g_cm_s2 * (h_cm != h_cm ? h_cm : std::fmax(h_cm, Scalar(0))));
  }

  /// Johansson Eq. (1).
  State derivative(const State& x, const Input& u) const {
    const Scalar q1 = outflow(0, x(0)), q2 = outflow(1, x(1)), q3 = outflow(2, x(2)), q4 = outflow(3, x(3));
    const Scalar f1 = p_.k1_cm3_Vs * u(0), f2 = p_.k2_cm3_Vs * u(1);  // pump flows [cm^3/s]
    State d;
    d(0) = (-q1 + q3 + p_.gamma1 * f1) / p_.A1_cm2;
    d(1) = (-q2 + q4 + p_.gamma2 * f2) / p_.A2_cm2;
    d(2) = (-q3 + (Scalar(1) - p_.gamma2) * f2) / p_.A3_cm2;
    d(3) = (-q4 + (Scalar(1) - p_.gamma1) * f1) / p_.A4_cm2;
    return d;
  }
  /// y = (h1, h2) [cm] (multiply by kc for Johansson's [V]).
  Output output(const State& x) const { return Output(x(0), x(1)); }
  /// Keeps the levels in [0, height_cm].
  void project(State& x) const { x = x.cwiseMax(Scalar(0)).cwiseMin(p_.height_cm); }

  /// Stored water volume [cm^3] (for mass-balance checks).
  Scalar volume_cm3(const State& x) const {
    return p_.A1_cm2 * x(0) + p_.A2_cm2 * x(1) + p_.A3_cm2 * x(2) + p_.A4_cm2 * x(3);
  }

 private:
  Params p_{};
};

}  // namespace nanfsmc
