// SPDX-License-Identifier: BSD-3-Clause
// Quadruple tank: plant, operating points and linearization against the independent computation
// committed in tests/reference (make_quadruple_tank_reference.py -> quadruple_tank_reference.json).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>

#include "mini_json.hpp"
#include "nanfsmc/plants/quadruple_tank.hpp"
#include "nanfsmc/plants/quadruple_tank_linearization.hpp"
#include "nanfsmc/presets/quadruple_tank.hpp"

using namespace nanfsmc;

namespace {
const mini_json::Value& reference() {
  static const mini_json::Value v = mini_json::parse_file(std::string(NANFSMC_MIMO_REFERENCE_DIR) + "/quadruple_tank_reference.json");
  return v;
}
QtsSetting setting_of(const std::string& name) { return name == "P-" ? QtsSetting::minimum_phase : QtsSetting::nonminimum_phase; }

/// |a - b| <= rel |b| + abs
::testing::AssertionResult near_rel(double a, double b, double rel, double abs_tol = 1e-14) {
  if (std::fabs(a - b) <= rel * std::fabs(b) + abs_tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " vs reference " << b << " (diff " << a - b << ")";
}

class QtsReference : public ::testing::TestWithParam<std::string> {};
}  // namespace

TEST_P(QtsReference, PresetMatchesReferenceParameters) {
  const auto& r = reference()["settings"][GetParam()];
  const auto p = quadruple_tank_params<double>(setting_of(GetParam()));
  const auto& rp = r["params"];
  EXPECT_DOUBLE_EQ(p.A1_cm2, rp["A1"].num());
  EXPECT_DOUBLE_EQ(p.A2_cm2, rp["A2"].num());
  EXPECT_DOUBLE_EQ(p.A3_cm2, rp["A3"].num());
  EXPECT_DOUBLE_EQ(p.A4_cm2, rp["A4"].num());
  EXPECT_DOUBLE_EQ(p.outlet1_cm2, rp["a1"].num());
  EXPECT_DOUBLE_EQ(p.outlet2_cm2, rp["a2"].num());
  EXPECT_DOUBLE_EQ(p.outlet3_cm2, rp["a3"].num());
  EXPECT_DOUBLE_EQ(p.outlet4_cm2, rp["a4"].num());
  EXPECT_DOUBLE_EQ(p.kc_V_cm, rp["kc"].num());
  EXPECT_DOUBLE_EQ(p.g_cm_s2, rp["g"].num());
  EXPECT_DOUBLE_EQ(p.k1_cm3_Vs, rp["k1"].num());
  EXPECT_DOUBLE_EQ(p.k2_cm3_Vs, rp["k2"].num());
  EXPECT_DOUBLE_EQ(p.gamma1, rp["gamma1"].num());
  EXPECT_DOUBLE_EQ(p.gamma2, rp["gamma2"].num());
  const auto v0 = quadruple_tank_v0<double>(setting_of(GetParam()));
  EXPECT_DOUBLE_EQ(v0(0), r["v0"][0].num());
  EXPECT_DOUBLE_EQ(v0(1), r["v0"][1].num());
}

TEST_P(QtsReference, LinearizationMatchesReference) {
  const auto& r = reference()["settings"][GetParam()];
  const auto s = setting_of(GetParam());
  const auto L = quadruple_tank_linearize<double>(quadruple_tank_params<double>(s), quadruple_tank_v0<double>(s));
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(near_rel(L.h0_cm(i), r["h0"][i].num(), 1e-12)) << "h0 " << i;
    EXPECT_TRUE(near_rel(L.T_s(i), r["T"][i].num(), 1e-12)) << "T " << i;
    for (int j = 0; j < 4; ++j) EXPECT_TRUE(near_rel(L.A(i, j), r["A"][i][j].num(), 1e-12)) << "A " << i << j;
    for (int j = 0; j < 2; ++j) EXPECT_TRUE(near_rel(L.B(i, j), r["B"][i][j].num(), 1e-12)) << "B " << i << j;
  }
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_TRUE(near_rel(L.C(i, j), r["C"][i][j].num(), 1e-12)) << "C " << i << j;
  const auto G0 = L.dc_gain();
  const auto rga = L.rga();
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      EXPECT_TRUE(near_rel(G0(i, j), r["G0"][i][j].num(), 1e-11)) << "G0 " << i << j;
      EXPECT_TRUE(near_rel(rga(i, j), r["rga"][i][j].num(), 1e-10)) << "rga " << i << j;
    }
  EXPECT_TRUE(near_rel(L.lambda(), r["lambda"].num(), 1e-12));
}

TEST_P(QtsReference, ZerosAndPhaseMatchReference) {
  const auto& r = reference()["settings"][GetParam()];
  const auto s = setting_of(GetParam());
  const auto L = quadruple_tank_linearize<double>(quadruple_tank_params<double>(s), quadruple_tank_v0<double>(s));
  const auto z = L.transmission_zeros();
  ASSERT_EQ(r["zeros"].size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(near_rel(z[std::size_t(i)].real(), r["zeros"][i][0].num(), 1e-9)) << "zero " << i;
    EXPECT_NEAR(z[std::size_t(i)].imag(), r["zeros"][i][1].num(), 1e-12);
    // independent consistency: det G(z) = 0 with G from A, B, C
    const auto Gz = L.transfer_matrix(z[std::size_t(i)]);
    EXPECT_LT(std::abs(Gz.determinant()), 1e-9 * std::abs(L.dc_gain().determinant()));
  }
  const bool rhp = r["zeros"][1][0].num() > 0;
  EXPECT_EQ(L.minimum_phase(), !rhp);
  EXPECT_EQ(L.minimum_phase(), s == QtsSetting::minimum_phase);
}

TEST_P(QtsReference, TransferMatrixMatchesReference) {
  const auto& r = reference()["settings"][GetParam()];
  const auto s = setting_of(GetParam());
  const auto L = quadruple_tank_linearize<double>(quadruple_tank_params<double>(s), quadruple_tank_v0<double>(s));
  ASSERT_GE(r["G_at"].size(), 1u);
  for (std::size_t k = 0; k < r["G_at"].size(); ++k) {
    const auto& ga = r["G_at"][k];
    const auto G = L.transfer_matrix(std::complex<double>(0, ga["omega"].num()));
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        EXPECT_TRUE(near_rel(G(i, j).real(), ga["re"][i][j].num(), 1e-10)) << "omega " << ga["omega"].num() << " re " << i << j;
        EXPECT_TRUE(near_rel(G(i, j).imag(), ga["im"][i][j].num(), 1e-10)) << "omega " << ga["omega"].num() << " im " << i << j;
      }
  }
  // G(0) from the transfer matrix equals dc_gain
  const auto G0c = L.transfer_matrix(0.0);
  EXPECT_NEAR((G0c.real() - L.dc_gain()).norm(), 0.0, 1e-12);
}

TEST_P(QtsReference, OperatingPointInverseMatchesReference) {
  const auto& r = reference()["settings"][GetParam()];
  const auto s = setting_of(GetParam());
  const auto p = quadruple_tank_params<double>(s);
  const auto& inv = r["inverse"];
  const auto op = quadruple_tank_operating_point<double>(p, inv["h12"][0].num(), inv["h12"][1].num());
  EXPECT_TRUE(op.feasible);
  EXPECT_TRUE(near_rel(op.v_V(0), inv["v"][0].num(), 1e-12));
  EXPECT_TRUE(near_rel(op.v_V(1), inv["v"][1].num(), 1e-12));
  EXPECT_TRUE(near_rel(op.h_cm(2), inv["h34"][0].num(), 1e-11));
  EXPECT_TRUE(near_rel(op.h_cm(3), inv["h34"][1].num(), 1e-11));
  // round trip through the forward equilibrium
  const auto h = quadruple_tank_equilibrium<double>(p, op.v_V);
  EXPECT_NEAR(h(0), inv["h12"][0].num(), 1e-10);
  EXPECT_NEAR(h(1), inv["h12"][1].num(), 1e-10);
}

TEST_P(QtsReference, PlantIsStationaryAtEquilibriumAndJacobianIsA) {
  const auto s = setting_of(GetParam());
  const auto p = quadruple_tank_params<double>(s);
  const QuadrupleTank<double> plant(p);
  const auto v0 = quadruple_tank_v0<double>(s);
  const auto L = quadruple_tank_linearize<double>(p, v0);
  EXPECT_LT(plant.derivative(L.h0_cm, v0).cwiseAbs().maxCoeff(), 1e-14);
  for (int j = 0; j < 4; ++j) {  // central differences of the nonlinear model
    const double d = 1e-6 * std::max(1.0, L.h0_cm(j));
    auto hp = L.h0_cm, hm = L.h0_cm;
    hp(j) += d;
    hm(j) -= d;
    const Eigen::Vector4d col = (plant.derivative(hp, v0) - plant.derivative(hm, v0)) / (2 * d);
    EXPECT_LT((col - L.A.col(j)).cwiseAbs().maxCoeff(), 1e-7 * L.A.cwiseAbs().maxCoeff()) << "column " << j;
  }
  for (int j = 0; j < 2; ++j) {
    auto vp = v0, vm = v0;
    vp(j) += 1e-6;
    vm(j) -= 1e-6;
    const Eigen::Vector4d col = (plant.derivative(L.h0_cm, vp) - plant.derivative(L.h0_cm, vm)) / 2e-6;
    EXPECT_LT((col - L.B.col(j)).cwiseAbs().maxCoeff(), 1e-7 * L.B.cwiseAbs().maxCoeff()) << "column " << j;
  }
  EXPECT_EQ(plant.output(L.h0_cm)(0), L.h0_cm(0));  // y = (h1, h2) [cm]; C carries kc
}

TEST_P(QtsReference, FloatInstantiationAgrees) {
  const auto& r = reference()["settings"][GetParam()];
  const auto s = setting_of(GetParam());
  const auto L = quadruple_tank_linearize<float>(quadruple_tank_params<float>(s), quadruple_tank_v0<float>(s));
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(near_rel(L.h0_cm(i), r["h0"][i].num(), 1e-5));
  const auto z = L.transmission_zeros();
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(near_rel(z[std::size_t(i)].real(), r["zeros"][i][0].num(), 1e-4));
  EXPECT_TRUE(near_rel(L.rga()(0, 0), r["rga"][0][0].num(), 1e-4));
  EXPECT_EQ(L.minimum_phase(), s == QtsSetting::minimum_phase);
}

INSTANTIATE_TEST_SUITE_P(Settings, QtsReference, ::testing::Values("P-", "P+"),
                         [](const auto& info) { return info.param == "P-" ? std::string("Pminus") : std::string("Pplus"); });

TEST(QuadrupleTank, ValidateNamesTheParameter) {
  auto p = quadruple_tank_minimum_phase<double>();
  p.gamma1 = 1.5;
  auto e = QuadrupleTank<double>::validate(p);
  ASSERT_FALSE(e.ok());
  EXPECT_STREQ(e.parameter, "gamma1");
  p = quadruple_tank_minimum_phase<double>();
  p.outlet3_cm2 = 0;
  e = QuadrupleTank<double>::validate(p);
  ASSERT_FALSE(e.ok());
  EXPECT_STREQ(e.parameter, "outlet3_cm2");
  EXPECT_THROW(QuadrupleTank<double>{p}, std::invalid_argument);
  EXPECT_TRUE(QuadrupleTank<double>::validate(quadruple_tank_nonminimum_phase<double>()).ok());
}

TEST(QuadrupleTank, LevelsNeverNegativeAndClampedToTankHeight) {
  const QuadrupleTank<float> plant(quadruple_tank_minimum_phase<float>());
  QuadrupleTank<float>::State x(-1.f, 5.f, 25.f, 0.f);
  const auto d = plant.derivative(x, QuadrupleTank<float>::Input(0.f, 0.f));
  EXPECT_TRUE(d.allFinite());
  EXPECT_FLOAT_EQ(d(0), plant.outflow(2, 25.f) / 28.f);  // empty: no own outflow, only tank 3's inflow
  EXPECT_EQ(plant.outflow(0, -1.f), 0.f);
  plant.project(x);
  EXPECT_EQ(x(0), 0.f);
  EXPECT_EQ(x(2), 20.f);
}

TEST(QuadrupleTank, MassBalance) {  // d/dt volume = pump flows - outflows of tanks 1, 2
  const auto p = quadruple_tank_nonminimum_phase<double>();
  const QuadrupleTank<double> plant(p);
  const QuadrupleTank<double>::State x(7, 9, 3, 4);
  const QuadrupleTank<double>::Input u(2.5, 4.0);
  const auto d = plant.derivative(x, u);
  const double dV = p.A1_cm2 * d(0) + p.A2_cm2 * d(1) + p.A3_cm2 * d(2) + p.A4_cm2 * d(3);
  EXPECT_NEAR(dV, p.k1_cm3_Vs * u(0) + p.k2_cm3_Vs * u(1) - plant.outflow(0, x(0)) - plant.outflow(1, x(1)), 1e-12);
}

TEST(QuadrupleTank, BenchmarkLevelsAreFeasibleInBothSettings) {
  for (auto s : {QtsSetting::minimum_phase, QtsSetting::nonminimum_phase}) {
    const auto p = quadruple_tank_params<double>(s);
    const auto sc = qts::benchmark<double>();
    for (double t : {0.0, 400.0, 800.0, 1200.0, 1799.0}) {
      const auto op = quadruple_tank_operating_point<double>(p, sc.reference[0].at(t), sc.reference[1].at(t));
      EXPECT_TRUE(op.feasible) << to_string(s) << " t = " << t;
      EXPECT_LT(op.v_V.maxCoeff(), qts::kPumpMax_V);
    }
  }
}

TEST(QuadrupleTank, InfeasibleOperatingPointIsReported) {
  // P-: lambda = 1.4; very different levels need a negative flow on one pump
  const auto op = quadruple_tank_operating_point<double>(quadruple_tank_minimum_phase<double>(), 2.0, 18.0);
  EXPECT_FALSE(op.feasible);
  auto p = quadruple_tank_minimum_phase<double>();
  p.gamma1 = 0.5;
  p.gamma2 = 0.5;  // gamma1 + gamma2 = 1: singular
  EXPECT_FALSE(quadruple_tank_operating_point<double>(p, 10.0, 10.0).feasible);
}
