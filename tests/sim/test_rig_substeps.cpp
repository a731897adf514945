// SPDX-License-Identifier: BSD-3-Clause
// How many RK4 sub-steps per sample the rig needs: the level with 1, 2 and 4 sub-steps against a
// reference of 64, on both benchmarks, open loop (the steady pump voltage of each reference level
// held, the disturbances poured in) and closed loop (PID case 1, NANFSMC, ANSMC on the calibrated
// rig, noise and delay on), and the quadruple tank's closed loop on its rig. The rig's default
// (paper::kRigSubsteps) must keep the largest level error below kTolerance_cm = 1e-4 cm: well
// below the sensor noise (sigma = 0.55 cm) and below the last digit the paper tables print
// (0.001 cm for MAE, 0.1 cm s for IAE over 800 s). The table of errors is printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "nanfsmc/presets/quadruple_tank.hpp"
#include "nanfsmc/simulation.hpp"

using namespace nanfsmc;

namespace {
constexpr double kTolerance_cm = 1e-4;
constexpr int kReferenceSubsteps = 64;
constexpr int kTried[] = {1, 2, 4};

/// Largest |a_k - b_k| over two traces of the same length.
double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double m = 0;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) m = std::fmax(m, std::fabs(a[k] - b[k]));
  return m;
}

/// Open loop: tank 2's level over a benchmark with the pump held at the steady voltage of the
/// reference, disturbances applied as the closed loop applies them.
std::vector<double> open_loop(int benchmark, int substeps) {
  const CoupledTank<double> plant(paper::coupled_tank<double>());
  const auto sc = paper::benchmark<double>(benchmark);
  const auto rig = paper::rig<double>();
  long n = 0;
  throw_if_error(rig.sample_count(sc.duration_s, n));
  CoupledTank<double>::State x = CoupledTank<double>::State::Zero();
  std::vector<double> y;
  std::size_t next = 0;
  for (long k = 0; k < n; ++k) {
    y.push_back(plant.output(x)(0));
    CoupledTank<double>::Input u;
    u(0) = plant.steady_voltage_V(sc.reference[0].at(double(k) * rig.Ts_s));
    x = integrate_zoh(plant, x, u, rig.Ts_s, substeps);
    while (next < sc.disturbances.size() && sc.disturbances[next].t_s <= double(k + 1) * rig.Ts_s + 1e-9) {
      x(sc.disturbances[next].state_index) += sc.disturbances[next].delta;
      plant.project(x);
      ++next;
    }
  }
  return y;
}

template <typename Controller>
std::vector<double> closed_loop(const typename Controller::Params& p, int benchmark, int substeps) {
  const CoupledTank<double> plant(paper::coupled_tank<double>());
  Controller c(p);
  auto rig = paper::calibrated_rig<double>(1);
  rig.substeps = substeps;
  return run_closed_loop(plant, c, paper::benchmark<double>(benchmark), rig).output_true;
}

std::vector<double> quadruple_tank(QtsSetting s, int substeps) {
  auto rig = qts::rig<double>(1);
  rig.substeps = substeps;
  const auto tr = qts::run<double>(s, QtsController::nanfsmc, qts::benchmark<double>(), rig);
  return tr.output_true;  // both levels, interleaved
}

/// Checks one case: prints max |dy| for each tried sub-step count, and requires the error to
/// shrink with more sub-steps and the rig's default to stay within the tolerance.
template <typename Run>
void check(const std::string& name, Run run) {
  const auto ref = run(kReferenceSubsteps);
  std::string line = name + ": max |y - y_64| [cm]:";
  double err[3];
  for (int i = 0; i < 3; ++i) {
    err[i] = max_diff(run(kTried[i]), ref);
    char buf[48];
    std::snprintf(buf, sizeof buf, "  %d sub-steps %.2e", kTried[i], err[i]);
    line += buf;
  }
  std::printf("%s\n", line.c_str());
  EXPECT_GT(err[0], err[2]) << name << ": more sub-steps must be more accurate (the comparison measures something)";
  for (int i = 0; i < 3; ++i) {
    if (kTried[i] >= paper::kRigSubsteps) {
      EXPECT_LT(err[i], kTolerance_cm) << name << ", " << kTried[i] << " sub-steps";
    }
  }
}
}  // namespace

TEST(RigSubsteps, DefaultIsOneOfTheTriedCounts) {
  EXPECT_EQ(paper::rig<double>().substeps, paper::kRigSubsteps);
  EXPECT_EQ(qts::rig<double>().substeps, paper::kRigSubsteps);
  bool tried = false;
  for (int s : kTried) tried = tried || s == paper::kRigSubsteps;
  EXPECT_TRUE(tried);
}

TEST(RigSubsteps, OpenLoopLevelWithinTolerance) {
  for (int b = 1; b <= 2; ++b) check("benchmark " + std::to_string(b) + " open loop", [&](int s) { return open_loop(b, s); });
}

TEST(RigSubsteps, ClosedLoopLevelWithinTolerance) {
  for (int b = 1; b <= 2; ++b) {
    const std::string bench = "benchmark " + std::to_string(b);
    check(bench + " PID", [&](int s) { return closed_loop<Pid<double>>(paper::pid<double>(1), b, s); });
    check(bench + " NANFSMC", [&](int s) { return closed_loop<paper::NanfsmcController<double>>(paper::nanfsmc<double>(), b, s); });
    check(bench + " ANSMC", [&](int s) { return closed_loop<paper::AnsmcController<double>>(paper::ansmc<double>(), b, s); });
  }
}

TEST(RigSubsteps, QuadrupleTankClosedLoopWithinTolerance) {
  check("QTS P- NANFSMC", [](int s) { return quadruple_tank(QtsSetting::minimum_phase, s); });
  check("QTS P+ NANFSMC", [](int s) { return quadruple_tank(QtsSetting::nonminimum_phase, s); });
}
