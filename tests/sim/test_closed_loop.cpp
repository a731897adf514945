// SPDX-License-Identifier: BSD-3-Clause
// Closed loop on the calibrated rig: every controller reaches and holds every reference level, and
// a sensor drop-out on the rig never gives a NaN command.
#include <gtest/gtest.h>

#include <cmath>
#include <string_view>

#include "nanfsmc/simulation.hpp"

using namespace nanfsmc;

namespace {
// Band for "reaches and holds": over the last 40 s before each reference change the mean true
// level is within 0.5 cm of the reference and no sample is off by more than 2 cm.
constexpr double kMeanBand_cm = 0.5, kMaxBand_cm = 2.0, kHoldWindow_s = 40;

void expect_holds(const Trace<double>& tr, const Scenario<double>& sc, const char* who) {
  const auto& steps = sc.reference[0].steps;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const double t_end = i + 1 < steps.size() ? steps[i + 1].t_s : sc.duration_s;
    double sum = 0, worst = 0;
    int n = 0;
    for (std::size_t k = 0; k < tr.size(); ++k)
      if (tr.t_s[k] >= t_end - kHoldWindow_s && tr.t_s[k] < t_end) {
        const double e = tr.output_true[k] - steps[i].value;
        sum += e;
        worst = std::max(worst, std::fabs(e));
        ++n;
      }
    ASSERT_GT(n, 0);
    EXPECT_LT(std::fabs(sum / n), kMeanBand_cm) << who << " at " << steps[i].value << " cm";
    EXPECT_LT(worst, kMaxBand_cm) << who << " at " << steps[i].value << " cm";
  }
}
}  // namespace

TEST(ClosedLoop, EveryControllerReachesAndHoldsEveryLevel) {
  const CoupledTank<double> plant(paper::coupled_tank<double>());
  for (int b = 1; b <= 2; ++b) {
    const auto sc = paper::benchmark<double>(b);
    const auto rig = paper::calibrated_rig<double>(1);
    paper::NanfsmcController<double> n(paper::nanfsmc<double>());
    paper::AnsmcController<double> a(paper::ansmc<double>());
    Pid<double> p(paper::pid<double>(1));
    const auto tn = run_closed_loop(plant, n, sc, rig);
    const auto ta = run_closed_loop(plant, a, sc, rig);
    const auto tp = run_closed_loop(plant, p, sc, rig);
    expect_holds(tn, sc, "NANFSMC");
    expect_holds(ta, sc, "ANSMC");
    expect_holds(tp, sc, "PID");
    for (const auto* tr : {&tn, &ta, &tp})
      for (std::size_t k = 0; k < tr->size(); ++k) {
        ASSERT_TRUE(std::isfinite(tr->command[k]));
        ASSERT_GE(tr->command[k], 0.0);
        ASSERT_LE(tr->command[k], 12.0);
        ASSERT_GE(tr->output_true[k], 0.0);
      }
  }
}

TEST(ClosedLoop, FaultySamplesOnTheRigNeverGiveANaNCommand) {
  // A sensor that drops out (NaN) for 2 s: the controller holds its command and reports it.
  const CoupledTank<double> plant(paper::coupled_tank<double>());
  paper::NanfsmcController<double> c(paper::nanfsmc<double>());
  int faults = 0;
  CoupledTank<double>::State x = CoupledTank<double>::State::Zero();
  for (int k = 0; k < 30000; ++k) {
    const double t = 0.01 * k;
    const double y = (t > 100 && t < 102) ? std::nan("") : x(1);
    const auto r = c.step(10, y, 0.01);
    ASSERT_TRUE(std::isfinite(r.command));
    faults += !r.ok();
    x = integrate_zoh(plant, x, CoupledTank<double>::Input::Constant(r.command), 0.01, 4);
  }
  EXPECT_EQ(faults, 199);
  EXPECT_NEAR(x(1), 10.0, 0.5);
}

