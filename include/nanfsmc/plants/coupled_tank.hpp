// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Coupled tank system (CTS), paper Eq. (1)/(3) and Table I:
//   x1_dot = (Kp u - b1 C1 sqrt(2 g x1)) / A1
//   x2_dot = (b1 C1 sqrt(2 g x1) - b2 C2 sqrt(2 g x2)) / A2,      y = x2
// x in [cm], u in [V]. The discharge coefficients C1, C2 are the rig's truth and are never seen
// by the controllers; C1 = C2 = 0.55 fits the steady pump voltages of Fig. 15
// (Kp u = b2 C2 sqrt(2 g x2) at 13, 17 and 22 cm). sqrt is taken of max(x, 0): an empty tank has no outflow (and a finite, if steep,
// derivative); `project` keeps levels in [0, height_cm] (overflow beyond the tank top).
#include <cmath>
#include <limits>

#include "nanfsmc/core/config_error.hpp"
#include "nanfsmc/plants/plant.hpp"

namespace nanfsmc {

/// The coupled tank system of the paper, Eq. (1)/(3) and Table I: two tanks in series, a pump
/// into tank 1, y = x2 (level of tank 2). State x = (x1, x2) [cm], input u [V]. \tparam Scalar_ float or double.
template <typename Scalar_>
class CoupledTank : public PlantTypes<Scalar_, 2, 1, 1> {
 public:
  /// The dimensions and vector types (2 states, 1 input, 1 output).
  using Base = PlantTypes<Scalar_, 2, 1, 1>;
  using typename Base::Input;
  using typename Base::Output;
  using typename Base::Scalar;
  using typename Base::State;
  static constexpr const char* output_unit = "cm";  ///< unit of y (references, errors)
  static constexpr const char* input_unit = "V";    ///< unit of u (commands)

  /// Geometry and coefficients (Table I; C1, C2 and the height are not in the paper).
  struct Params {
    Scalar A1_cm2 = Scalar(16.619);    ///< Table I
    Scalar A2_cm2 = Scalar(16.619);    ///< Table I
    Scalar b1_cm2 = Scalar(0.5);       ///< Table I
    Scalar b2_cm2 = Scalar(0.33);      ///< Table I
    Scalar C1 = Scalar(0.55);          ///< not in the paper: fitted to Fig. 15
    Scalar C2 = Scalar(0.55);          ///< not in the paper: fitted to Fig. 15
    Scalar g_cm_s2 = Scalar(981);      ///< Table I
    Scalar Kp_cm3_s_V = Scalar(10.42); ///< pump gain, Table I
    Scalar height_cm = Scalar(30);     ///< not in the paper (Quanser tanks: 30 cm); overflow level
  };

  /// Checks every field; the error names the first bad parameter and its value.
  static ConfigError validate(const Params& p) {
    if (auto e = detail::require_positive("A1_cm2", p.A1_cm2)) return e;
    if (auto e = detail::require_positive("A2_cm2", p.A2_cm2)) return e;
    if (auto e = detail::require_positive("b1_cm2", p.b1_cm2)) return e;
    if (auto e = detail::require_positive("b2_cm2", p.b2_cm2)) return e;
    if (auto e = detail::require_positive("C1", p.C1)) return e;
    if (auto e = detail::require_positive("C2", p.C2)) return e;
    if (auto e = detail::require_positive("g_cm_s2", p.g_cm_s2)) return e;
    if (auto e = detail::require_positive("Kp_cm3_s_V", p.Kp_cm3_s_V)) return e;
    if (auto e = detail::require_positive("height_cm", p.height_cm)) return e;
    return {};
  }

  CoupledTank() = default;
  /// Throws std::invalid_argument naming the bad parameter.
  explicit CoupledTank(const Params& p) : p_(p) { throw_if_error(validate(p)); }
  /// The parameters.
  const Params& params() const { return p_; }

  /// Outflow of tank i [cm^3/s]: b C sqrt(2 g max(x, 0)).
  /// (max(x, 0) without a libm call, the rig's inner loop; a NaN level stays NaN, so a NaN state
  /// gives a NaN derivative, not the finite one of an empty tank.)
  Scalar outflow1(Scalar x1) const { return p_.b1_cm2 * p_.C1 * std::sqrt(Scalar(2) * p_.g_cm_s2 * non_negative(x1)); }
  /// Outflow of tank 2 [cm^3/s]: b2 C2 sqrt(2 g max(x2, 0)).
  Scalar outflow2(Scalar x2) const { return p_.b2_cm2 * p_.C2 * std::sqrt(Scalar(2) * p_.g_cm_s2 * non_negative(x2)); }

  /// Eq. (1).
  State derivative(const State& x, const Input& u) const {
    const Scalar q1 = outflow1(x(0)), q2 = outflow2(x(1));
    State d;
    d(0) = (p_.Kp_cm3_s_V * u(0) - q1) / p_.A1_cm2;
    d(1) = (q1 - q2) / p_.A2_cm2;
    return d;
  }
  Output output(const State& x) const { return Output::Constant(x(1)); }  ///< y = x2 [cm]
  /// Keeps the levels in [0, height_cm] (an empty tank, overflow).
  void project(State& x) const { x = x.cwiseMax(Scalar(0)).cwiseMin(p_.height_cm); }

  /// Steady pump voltage holding tank 2 at level2_cm: Kp u = b2 C2 sqrt(2 g x2).
  /// Throws std::invalid_argument for a non-finite level.
  Scalar steady_voltage_V(Scalar level2_cm) const {
    throw_if_error(detail::require_finite("level2_cm", level2_cm));
    return outflow2(level2_cm) / p_.Kp_cm3_s_V;
  }
  /// Equilibrium state for a constant voltage voltage_V >= 0 (a negative one is taken as 0).
  /// Throws std::invalid_argument for a non-finite voltage.
  State equilibrium(Scalar voltage_V) const {
    throw_if_error(detail::require_finite("voltage_V", voltage_V));
    const Scalar q = p_.Kp_cm3_s_V * std::fmax(voltage_V, Scalar(0));
    State x;
    const Scalar bc1 = p_.b1_cm2 * p_.C1, bc2 = p_.b2_cm2 * p_.C2;
    x(0) = q * q / (bc1 * bc1 * Scalar(2) * p_.g_cm_s2);
    x(1) = q * q / (bc2 * bc2 * Scalar(2) * p_.g_cm_s2);
    return x;
  }
  /// Stored water volume [cm^3] (for mass-balance checks).
  Scalar volume_cm3(const State& x) const { return p_.A1_cm2 * x(0) + p_.A2_cm2 * x(1); }

 private:
  static Scalar non_negative(Scalar x) { return x > Scalar(0) ? x : (x != x ? x : Scalar(0)); }
  Params p_{};
};

}  // namespace nanfsmc
