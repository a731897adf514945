// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Operating points and linearization of the quadruple-tank process (Johansson 2000, Sec. II-III).
//  - equilibrium: tanks 3, 4 from their own balance, then 1, 2 (closed form):
//      a3 sqrt(2 g h3) = (1-gamma2) k2 v2,   a1 sqrt(2 g h1) = gamma1 k1 v1 + a3 sqrt(2 g h3), ...
//  - inverse: lower-tank levels (h1, h2) -> voltages, from
//      [gamma1, 1-gamma2; 1-gamma1, gamma2] (k1 v1, k2 v2)^T = (a1 sqrt(2 g h1), a2 sqrt(2 g h2))^T
//  - linearization in deviation variables x = h - h0, u = v - v0, y = kc (h1, h2) [V]:
//      T_i = A_i/a_i sqrt(2 h0_i / g)
//      A = [-1/T1 0 A3/(A1 T3) 0; 0 -1/T2 0 A4/(A2 T4); 0 0 -1/T3 0; 0 0 0 -1/T4]
//      B = [gamma1 k1/A1 0; 0 gamma2 k2/A2; 0 (1-gamma2) k2/A3; (1-gamma1) k1/A4 0],  C = [kc 0 0 0; 0 kc 0 0]
//  - G(s) = C (sI - A)^-1 B, computed from A, B, C (Johansson's printed G12, G21 carry k1/k2 the
//    wrong way round; they are exact only for k1 = k2, see tests/reference/make_quadruple_tank_reference.py)
//  - transmission zeros: det G(s) = 0 <=> (1 + s T3)(1 + s T4) = eta, eta = (1-g1)(1-g2)/(g1 g2);
//    both real; one in the right half plane iff gamma1 + gamma2 < 1 (non-minimum phase)
//  - RGA = G0 .* (G0^-1)^T, with G0 = -C A^-1 B; lambda = RGA_11 = g1 g2 / (g1 + g2 - 1)
// Configuration-time helpers (they may use Eigen's dense solvers), not for the control step.
#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <cmath>
#include <complex>
#include <limits>

#include "nanfsmc/plants/quadruple_tank.hpp"

namespace nanfsmc {

/// Equilibrium levels h0 [cm] for constant pump voltages v [V] (negative voltages taken as 0).
/// Levels above the tank height are returned as computed (the tank would overflow). Throws
/// std::invalid_argument for a non-finite voltage.
template <typename Scalar>
typename QuadrupleTank<Scalar>::State quadruple_tank_equilibrium(const typename QuadrupleTank<Scalar>::Params& p,
                                                               const typename QuadrupleTank<Scalar>::Input& v_V) {
  for (int i = 0; i < 2; ++i) throw_if_error(detail::require_finite("v_V", v_V(i), i));
  const Scalar f1 = p.k1_cm3_Vs * std::fmax(v_V(0), Scalar(0)), f2 = p.k2_cm3_Vs * std::fmax(v_V(1), Scalar(0));
  const Scalar q3 = (Scalar(1) - p.gamma2) * f2, q4 = (Scalar(1) - p.gamma1) * f1;  // = a3 sqrt(2 g h3), a4 sqrt(2 g h4)
  const Scalar q1 = p.gamma1 * f1 + q3, q2 = p.gamma2 * f2 + q4;
  const Scalar q[4] = {q1, q2, q3, q4};
  typename QuadrupleTank<Scalar>::State h;
  for (int i = 0; i < 4; ++i) {
    const Scalar r = q[i] / p.outlet(i);
    h(i) = r * r / (Scalar(2) * p.g_cm_s2);
  }
  return h;
}

/// An operating point: voltages v [V] and the equilibrium levels h [cm] they give.
template <typename Scalar>
struct QuadrupleTankOperatingPoint {
  /// The voltages (v1, v2) [V].
  typename QuadrupleTank<Scalar>::Input v_V;
  /// The equilibrium levels (h1..h4) [cm].
  typename QuadrupleTank<Scalar>::State h_cm;
  /// v finite and >= 0 and every level within [0, height_cm]. False e.g. when gamma1 + gamma2 = 1
  /// (singular) or when the lower-tank levels asked for need a negative pump flow.
  bool feasible = false;
};

/// Voltages that hold the lower tanks at (h1_cm, h2_cm) at equilibrium, with the upper levels.
/// Throws std::invalid_argument for a non-finite level.
template <typename Scalar>
QuadrupleTankOperatingPoint<Scalar> quadruple_tank_operating_point(const typename QuadrupleTank<Scalar>::Params& p,
                                                                   Scalar h1_cm, Scalar h2_cm) {
  throw_if_error(detail::require_finite("h1_cm", h1_cm));
  throw_if_error(detail::require_finite("h2_cm", h2_cm));
  QuadrupleTankOperatingPoint<Scalar> op;
  const Scalar q1 = p.outlet1_cm2 * std::sqrt(Scalar(2) * p.g_cm_s2 * std::fmax(h1_cm, Scalar(0)));
  const Scalar q2 = p.outlet2_cm2 * std::sqrt(Scalar(2) * p.g_cm_s2 * std::fmax(h2_cm, Scalar(0)));
  const Scalar det = p.gamma1 + p.gamma2 - Scalar(1);  // det [g1, 1-g2; 1-g1, g2]
  const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
  if (det == Scalar(0)) {
    op.v_V.setConstant(nan);
    op.h_cm.setConstant(nan);
    return op;
  }
  const Scalar f1 = (p.gamma2 * q1 - (Scalar(1) - p.gamma2) * q2) / det;  // k1 v1
  const Scalar f2 = (p.gamma1 * q2 - (Scalar(1) - p.gamma1) * q1) / det;  // k2 v2
  op.v_V(0) = f1 / p.k1_cm3_Vs;
  op.v_V(1) = f2 / p.k2_cm3_Vs;
  op.h_cm = quadruple_tank_equilibrium<Scalar>(p, op.v_V);
  op.h_cm(0) = std::fmax(h1_cm, Scalar(0));  // exact by construction when v >= 0
  op.h_cm(1) = std::fmax(h2_cm, Scalar(0));
  op.feasible = op.v_V.allFinite() && (op.v_V.array() >= Scalar(0)).all() &&
                (op.h_cm.array() <= p.height_cm).all();
  return op;
}

/// Linear model at an operating point (Johansson Sec. III), with its frequency-domain views.
template <typename Scalar>
struct QuadrupleTankLinearization {
  /// The plant's parameters.
  using Params = typename QuadrupleTank<Scalar>::Params;
  /// A state deviation (4 levels).
  using State = Eigen::Matrix<Scalar, 4, 1>;
  /// An input deviation (2 voltages).
  using Input = Eigen::Matrix<Scalar, 2, 1>;
  /// The 4 x 4 system matrix.
  using MatrixA = Eigen::Matrix<Scalar, 4, 4>;
  /// The 4 x 2 input matrix.
  using MatrixB = Eigen::Matrix<Scalar, 4, 2>;
  /// The 2 x 4 output matrix.
  using MatrixC = Eigen::Matrix<Scalar, 2, 4>;
  /// A 2 x 2 real matrix (RGA, G(0)).
  using Matrix2 = Eigen::Matrix<Scalar, 2, 2>;
  /// A complex scalar (s, zeros).
  using Complex = std::complex<Scalar>;
  /// A 2 x 2 complex matrix (G(s)).
  using ComplexMatrix2 = Eigen::Matrix<Complex, 2, 2>;

  /// The plant's parameters at linearization.
  Params plant{};
  Input v0_V = Input::Zero();  ///< operating voltages [V]
  State h0_cm = State::Zero(); ///< equilibrium levels [cm]
  State T_s = State::Zero();   ///< time constants T_i [s]
  /// The system matrix A (deviations of the levels).
  MatrixA A = MatrixA::Zero();
  /// The input matrix B.
  MatrixB B = MatrixB::Zero();
  MatrixC C = MatrixC::Zero();  ///< kc on h1, h2: y in [V]

  /// G(s) = C (sI - A)^-1 B [V/V].
  ComplexMatrix2 transfer_matrix(Complex s) const {
    using CM4 = Eigen::Matrix<Complex, 4, 4>;
    const CM4 M = s * CM4::Identity() - A.template cast<Complex>();
    const Eigen::Matrix<Complex, 4, 2> X = M.partialPivLu().solve(B.template cast<Complex>());
    return C.template cast<Complex>() * X;
  }
  /// Steady-state gain G(0) = -C A^-1 B.
  Matrix2 dc_gain() const { return -C * A.partialPivLu().solve(B); }
  /// Relative gain array G0 .* (G0^-1)^T.
  Matrix2 rga() const {
    const Matrix2 G0 = dc_gain();
    return G0.cwiseProduct(G0.inverse().transpose());
  }
  /// lambda = RGA_11 = gamma1 gamma2 / (gamma1 + gamma2 - 1) (Johansson Sec. IV).
  Scalar lambda() const { return plant.gamma1 * plant.gamma2 / (plant.gamma1 + plant.gamma2 - Scalar(1)); }
  /// The two transmission zeros, sorted by real part: roots of
  /// g1 g2 T3 T4 s^2 + g1 g2 (T3 + T4) s + g1 g2 - (1-g1)(1-g2) = 0 (always real).
  /// NaN when gamma1 gamma2 = 0 (no finite zeros).
  std::array<Complex, 2> transmission_zeros() const {
    const Scalar g12 = plant.gamma1 * plant.gamma2;
    const Scalar a = g12 * T_s(2) * T_s(3), b = g12 * (T_s(2) + T_s(3));
    const Scalar c = g12 - (Scalar(1) - plant.gamma1) * (Scalar(1) - plant.gamma2);
    const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
    if (!(a > Scalar(0))) return {Complex(nan, nan), Complex(nan, nan)};
    const Scalar disc = b * b - Scalar(4) * a * c;  // = g12^2 ((T3 - T4)^2 + 4 T3 T4 eta) >= 0
    const Scalar r = std::sqrt(std::fmax(disc, Scalar(0)));
    // numerically stable pair: q = -(b + r)/2, z1 = q/a, z2 = c/q
    const Scalar q = -(b + r) / Scalar(2);
    Scalar z1 = q / a, z2 = q != Scalar(0) ? c / q : Scalar(0);
    if (z2 < z1) std::swap(z1, z2);
    return {Complex(z1, 0), Complex(z2, 0)};
  }
  /// True when every transmission zero lies in the open left half plane (gamma1 + gamma2 > 1).
  bool minimum_phase() const {
    const auto z = transmission_zeros();
    return z[0].real() < Scalar(0) && z[1].real() < Scalar(0);
  }
};

/// Linearization at the equilibrium of the voltages v0_V.
template <typename Scalar>
QuadrupleTankLinearization<Scalar> quadruple_tank_linearize(const typename QuadrupleTank<Scalar>::Params& p,
                                                            const typename QuadrupleTank<Scalar>::Input& v0_V) {
  QuadrupleTankLinearization<Scalar> L;
  L.plant = p;
  L.v0_V = v0_V;
  L.h0_cm = quadruple_tank_equilibrium<Scalar>(p, v0_V);
  for (int i = 0; i < 4; ++i) L.T_s(i) = p.A(i) / p.outlet(i) * std::sqrt(Scalar(2) * L.h0_cm(i) / p.g_cm_s2);
  const auto& T = L.T_s;
  L.A.setZero();
  L.A(0, 0) = -Scalar(1) / T(0);
  L.A(1, 1) = -Scalar(1) / T(1);
  L.A(2, 2) = -Scalar(1) / T(2);
  L.A(3, 3) = -Scalar(1) / T(3);
  L.A(0, 2) = p.A3_cm2 / (p.A1_cm2 * T(2));
  L.A(1, 3) = p.A4_cm2 / (p.A2_cm2 * T(3));
  L.B.setZero();
  L.B(0, 0) = p.gamma1 * p.k1_cm3_Vs / p.A1_cm2;
  L.B(1, 1) = p.gamma2 * p.k2_cm3_Vs / p.A2_cm2;
  L.B(2, 1) = (Scalar(1) - p.gamma2) * p.k2_cm3_Vs / p.A3_cm2;
  L.B(3, 0) = (Scalar(1) - p.gamma1) * p.k1_cm3_Vs / p.A4_cm2;
  L.C.setZero();
  L.C(0, 0) = p.kc_V_cm;
  L.C(1, 1) = p.kc_V_cm;
  return L;
}

}  // namespace nanfsmc
