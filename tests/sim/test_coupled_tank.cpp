// SPDX-License-Identifier: BSD-3-Clause
// Coupled tank, Eq. (1): against an independent DOP853 integration (tests/reference/
// make_coupled_tank_reference.py), mass balance, steady voltage, non-negative levels.
#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "nanfsmc/simulation.hpp"

using namespace nanfsmc;

namespace {
std::vector<std::vector<double>> read_csv(const std::string& name) {
  std::ifstream f(std::string(NANFSMC_TEST_DATA_DIR) + "/" + name);
  EXPECT_TRUE(f.good()) << name;
  std::vector<std::vector<double>> rows;
  std::string line;
  bool header = true;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) { header = false; continue; }
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

CoupledTank<double> unbounded_tank() {
  auto p = paper::coupled_tank<double>();
  p.height_cm = std::numeric_limits<double>::max();  // the reference has no tank top (a finite height: inf is refused)
  return CoupledTank<double>(p);
}
}  // namespace

TEST(CoupledTank, MatchesIndependentIntegration) {
  const auto rows = read_csv("coupled_tank_reference.csv");
  ASSERT_GT(rows.size(), 50u);
  const auto plant = unbounded_tank();
  std::map<int, std::vector<std::vector<double>>> cases;
  for (const auto& r : rows) cases[int(r[0])].push_back(r);
  ASSERT_EQ(cases.size(), 4u);
  const double Ts = 0.01;
  int compared = 0;
  for (auto& [id, rs] : cases) {
    CoupledTank<double>::State x(rs[0][3], rs[0][4]);
    double t = 0;
    for (std::size_t i = 1; i < rs.size(); ++i) {
      const double t_next = rs[i][1];
      const CoupledTank<double>::Input u = CoupledTank<double>::Input::Constant(rs[i - 1][2]);  // u applied from t_{i-1}
      const int n = int(std::lround((t_next - t) / Ts));
      for (int k = 0; k < n; ++k) x = integrate_zoh(plant, x, u, Ts, 4);
      t = t_next;
      // RK4 at 2.5 ms is far more accurate than this away from an empty tank; sqrt(x) at x = 0 is
      // not smooth, so a start from (or a pass through) an empty tank costs accuracy.
      const bool near_empty = rs[i][3] < 0.5 || rs[i][4] < 0.5;
      const double tol = near_empty ? 2e-3 : 1e-5;
      EXPECT_NEAR(x(0), rs[i][3], tol) << "case " << id << " t " << t;
      EXPECT_NEAR(x(1), rs[i][4], tol) << "case " << id << " t " << t;
      ++compared;
    }
  }
  EXPECT_GT(compared, 90);
}

TEST(CoupledTank, MassBalance) {
  // d/dt (A1 x1 + A2 x2) = Kp u - q2: integrate q2 by the trapezoid rule on a fine grid.
  const auto plant = unbounded_tank();
  const auto& p = plant.params();
  CoupledTank<double>::State x(3.0, 8.0);
  const CoupledTank<double>::Input u = CoupledTank<double>::Input::Constant(2.7);
  const double V0 = plant.volume_cm3(x), dt = 0.001;
  double out = 0;
  for (int k = 0; k < 200000; ++k) {
    const double q_a = plant.outflow2(x(1));
    x = integrate_zoh(plant, x, u, dt, 1);
    out += 0.5 * (q_a + plant.outflow2(x(1))) * dt;
  }
  const double in = p.Kp_cm3_s_V * 2.7 * 200.0;
  EXPECT_NEAR(plant.volume_cm3(x), V0 + in - out, 1e-4 * in);
}

TEST(CoupledTank, SteadyVoltageFromEq1) {
  const auto plant = unbounded_tank();
  for (const auto& r : read_csv("coupled_tank_steady.csv")) {
    EXPECT_NEAR(plant.steady_voltage_V(r[0]), r[1], 1e-8) << r[0];
    const auto x = plant.equilibrium(r[1]);
    EXPECT_NEAR(x(1), r[0], 1e-6);
    EXPECT_NEAR(x(0), r[2], 1e-6);
    // it is a fixed point of Eq. (1)
    EXPECT_LT(plant.derivative(x, CoupledTank<double>::Input::Constant(r[1])).norm(), 1e-9);
  }
  // Fig. 15 readings (~2.8 V at 13 cm, ~3.2 V at 17 cm, ~3.6 V at 22 cm) are what C = 0.55 gives
  EXPECT_NEAR(plant.steady_voltage_V(13), 2.8, 0.05);
  EXPECT_NEAR(plant.steady_voltage_V(17), 3.2, 0.05);
  EXPECT_NEAR(plant.steady_voltage_V(22), 3.6, 0.05);
}

TEST(CoupledTank, LevelsNeverNegativeAndEmptyTankIsFinite) {
  CoupledTank<double> plant;
  CoupledTank<double>::State x(0.0, 0.0);
  const auto d = plant.derivative(x, CoupledTank<double>::Input::Zero());
  EXPECT_EQ(d(0), 0.0);
  EXPECT_EQ(d(1), 0.0);
  x << 0.001, 0.002;
  for (int k = 0; k < 1000; ++k) {
    x = integrate_zoh(plant, x, CoupledTank<double>::Input::Zero(), 0.01, 4);
    ASSERT_GE(x.minCoeff(), 0.0);
    ASSERT_TRUE(x.allFinite());
  }
  x << 29.0, 29.0;  // the tank top (30 cm) clips
  x = integrate_zoh(plant, x, CoupledTank<double>::Input::Constant(12.0), 10.0, 100);
  EXPECT_LE(x.maxCoeff(), 30.0);
  static_assert(is_plant_v<CoupledTank<double>> && is_plant_v<CoupledTank<float>>);
  CoupledTank<float> pf;
  const auto df = pf.derivative(CoupledTank<float>::State(4.f, 5.f), CoupledTank<float>::Input::Constant(3.f));
  const auto dd = plant.derivative(CoupledTank<double>::State(4, 5), CoupledTank<double>::Input::Constant(3));
  EXPECT_NEAR(df(0), dd(0), 1e-5);
}
