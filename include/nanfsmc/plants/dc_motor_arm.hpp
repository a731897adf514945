// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// DC-motor position loop with an arm: a geared DC motor (armature inductance neglected) turning a
// rigid arm against gravity and Coulomb friction. It has the form of paper Eq. (4), y'' = a(x) + b(x) u,
// with y = theta:
//   theta_dot = omega
//   omega_dot = a(x) + b u,  a(x) = -(B + eta Kg^2 kt km / R) omega / J - m g l sin(theta) / J
//                                   - tau_c tanh(omega / omega_s) / J,   b = eta Kg kt / (R J) > 0
// eta = eta_g eta_m. theta = 0 is the arm hanging down. Internally SI (rad, rad/s); the state and
// the output are in degrees so that references and error indices read naturally:
//   x = (theta [deg], omega [deg/s]),  u = armature voltage [V] (bidirectional, e.g. [-12, 12]),
//   y = theta [deg].
// Default numbers: a Quanser SRV02-like servo (R = 2.6 ohm, kt = km = 7.68e-3, Kg = 70,
// eta_g = 0.9, eta_m = 0.69) with a 0.1 kg arm, centre of mass at 0.1 m.
// `project` applies the mechanical stops at +-theta_stop_deg (the arm stops: omega = 0).
#include <cmath>

#include "nanfsmc/core/config_error.hpp"
#include "nanfsmc/plants/plant.hpp"

namespace nanfsmc {

/// A geared DC motor turning an arm against gravity and Coulomb friction, in the form
/// y'' = a(x) + b u of Eq. (4): a plant beyond tanks. State x = (theta [deg], omega [deg/s]), input u [V].
/// \tparam Scalar_ float or double.
template <typename Scalar_>
class DcMotorArm : public PlantTypes<Scalar_, 2, 1, 1> {
 public:
  /// The dimensions and vector types (2 states, 1 input, 1 output).
  using Base = PlantTypes<Scalar_, 2, 1, 1>;
  using typename Base::Input;
  using typename Base::Output;
  using typename Base::Scalar;
  using typename Base::State;
  static constexpr const char* output_unit = "deg";  ///< unit of y (references, errors)
  static constexpr const char* input_unit = "V";    ///< unit of u (commands)

  /// Motor, gear and arm (SI units as named).
  struct Params {
    Scalar R_ohm = Scalar(2.6);             ///< armature resistance [ohm]
    Scalar kt_Nm_A = Scalar(7.68e-3);       ///< torque constant [N m/A]
    Scalar km_Vs_rad = Scalar(7.68e-3);     ///< back-EMF constant [V s/rad]
    Scalar Kg = Scalar(70);                 ///< gear ratio
    Scalar eta_g = Scalar(0.9);             ///< gearbox efficiency
    Scalar eta_m = Scalar(0.69);            ///< motor efficiency
    Scalar J_kgm2 = Scalar(3.0e-3);         ///< inertia at the load side (gear + arm) [kg m^2]
    Scalar B_Nms_rad = Scalar(0.015);       ///< viscous friction at the load side [N m s/rad]
    Scalar m_kg = Scalar(0.1);              ///< arm mass [kg]
    Scalar l_m = Scalar(0.1);               ///< pivot to centre of mass [m]
    Scalar g_m_s2 = Scalar(9.81);           ///< gravity [m/s^2]
    Scalar tau_c_Nm = Scalar(0.01);         ///< Coulomb friction [N m]
    Scalar omega_s_rad_s = Scalar(0.05);    ///< tanh smoothing speed of the Coulomb friction [rad/s]
    Scalar theta_stop_deg = Scalar(170);    ///< mechanical stops [deg]
  };

  /// Checks every field; the error names the first bad parameter and its value.
  static ConfigError validate(const Params& p) {
    if (auto e = detail::require_positive("R_ohm", p.R_ohm)) return e;
    if (auto e = detail::require_positive("kt_Nm_A", p.kt_Nm_A)) return e;
    if (auto e = detail::require_non_negative("km_Vs_rad", p.km_Vs_rad)) return e;
    if (auto e = detail::require_positive("Kg", p.Kg)) return e;
    if (!(p.eta_g > Scalar(0) && p.eta_g <= Scalar(1))) return detail::error("eta_g", double(p.eta_g), "must be in (0, 1]");
    if (!(p.eta_m > Scalar(0) && p.eta_m <= Scalar(1))) return detail::error("eta_m", double(p.eta_m), "must be in (0, 1]");
    if (auto e = detail::require_positive("J_kgm2", p.J_kgm2)) return e;
    if (auto e = detail::require_non_negative("B_Nms_rad", p.B_Nms_rad)) return e;
    if (auto e = detail::require_non_negative("m_kg", p.m_kg)) return e;
    if (auto e = detail::require_non_negative("l_m", p.l_m)) return e;
    if (auto e = detail::require_non_negative("g_m_s2", p.g_m_s2)) return e;
    if (auto e = detail::require_non_negative("tau_c_Nm", p.tau_c_Nm)) return e;
    if (auto e = detail::require_positive("omega_s_rad_s", p.omega_s_rad_s)) return e;
    if (auto e = detail::require_positive("theta_stop_deg", p.theta_stop_deg)) return e;
    return {};
  }

  DcMotorArm() = default;
  /// Throws std::invalid_argument naming the bad parameter.
  explicit DcMotorArm(const Params& p) : p_(p) { throw_if_error(validate(p)); }
  /// The parameters.
  const Params& params() const { return p_; }

  /// pi / 180.
  static constexpr Scalar rad_per_deg() { return Scalar(3.14159265358979323846 / 180.0); }

  /// b of Eq. (4) [rad/s^2 per V] (constant for this plant).
  Scalar b() const { return p_.eta_g * p_.eta_m * p_.Kg * p_.kt_Nm_A / (p_.R_ohm * p_.J_kgm2); }
  /// a(x) of Eq. (4) [rad/s^2], theta [rad], omega [rad/s].
  Scalar a(Scalar theta_rad, Scalar omega_rad_s) const {
    const Scalar damping = p_.B_Nms_rad + p_.eta_g * p_.eta_m * p_.Kg * p_.Kg * p_.kt_Nm_A * p_.km_Vs_rad / p_.R_ohm;
    return -(damping * omega_rad_s + p_.m_kg * p_.g_m_s2 * p_.l_m * std::sin(theta_rad) +
             p_.tau_c_Nm * std::tanh(omega_rad_s / p_.omega_s_rad_s)) / p_.J_kgm2;
  }

  /// x_dot = (omega, a(x) + b u) [deg/s, deg/s^2].
  State derivative(const State& x, const Input& u) const {
    const Scalar k = rad_per_deg();
    State d;
    d(0) = x(1);
    d(1) = (a(x(0) * k, x(1) * k) + b() * u(0)) / k;  // [deg/s^2]
    return d;
  }
  Output output(const State& x) const { return Output::Constant(x(0)); }  ///< theta [deg]
  /// Stops the arm at +-theta_stop_deg (the mechanical stops).
  void project(State& x) const {
    if (x(0) > p_.theta_stop_deg) { x(0) = p_.theta_stop_deg; x(1) = std::fmin(x(1), Scalar(0)); }
    if (x(0) < -p_.theta_stop_deg) { x(0) = -p_.theta_stop_deg; x(1) = std::fmax(x(1), Scalar(0)); }
  }
  /// Voltage holding the arm at rest at theta_deg (gravity balanced; Coulomb friction ignored).
  Scalar holding_voltage_V(Scalar theta_deg) const {
    return p_.m_kg * p_.g_m_s2 * p_.l_m * std::sin(theta_deg * rad_per_deg()) / (p_.J_kgm2 * b());
  }

 private:
  Params p_{};
};

}  // namespace nanfsmc
