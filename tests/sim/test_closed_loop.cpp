// Closed loop on the calibrated rig: every controller reaches and holds every reference level;
// NANFSMC's IAE is below ANSMC's on both benchmarks; the calibration still lands on the preset.
#include <gtest/gtest.h>

#include <cmath>
#include <string_view>

#include "nanfsmc/nanfsmc.hpp"
#include "nanfsmc/studies/paper_study.hpp"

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

TEST(ClosedLoop, NanfsmcIaeBelowAnsmcOnBothBenchmarks) {
  const auto runs = study::reproduce(paper::calibrated_rig<double>(), {1, 2, 3});
  for (int b = 0; b < 2; ++b) {
    const auto& n = runs[std::size_t(b) * 3 + 0];
    const auto& a = runs[std::size_t(b) * 3 + 1];
    ASSERT_EQ(n.controller, study::ControllerKind::nanfsmc);
    ASSERT_EQ(a.controller, study::ControllerKind::ansmc);
    EXPECT_LT(n.IAE.mean, a.IAE.mean) << "benchmark " << b + 1;
    for (std::size_t s = 0; s < n.runs.size(); ++s)
      EXPECT_LT(n.runs[s].indices.IAE, a.runs[s].indices.IAE) << "benchmark " << b + 1 << " seed " << s + 1;
    // and on the true level, where sensor noise does not enter the index
    EXPECT_LT(n.runs[0].indices_truth.IAE, a.runs[0].indices_truth.IAE) << "benchmark " << b + 1;
  }
}

TEST(ClosedLoop, SameSeedSameTrace) {
  const auto a = study::run(study::ControllerKind::nanfsmc, 2, paper::calibrated_rig<double>(4));
  const auto b = study::run(study::ControllerKind::nanfsmc, 2, paper::calibrated_rig<double>(4));
  const auto c = study::run(study::ControllerKind::nanfsmc, 2, paper::calibrated_rig<double>(5));
  EXPECT_EQ(a.indices.IAE, b.indices.IAE);
  EXPECT_NE(a.indices.IAE, c.indices.IAE);
}

TEST(ClosedLoop, CalibrationStillLandsOnThePreset) {
  // The neighbourhood of the preset inside the standard grid (same seeds): the preset must be
  // the minimum there, as it is on the whole grid (examples/02_paper_reproduction).
  const auto std_grid = study::CalibrationGrid::standard();
  study::CalibrationGrid g;
  g.delay_s = {paper::kCalibratedDelay_s - 0.25, paper::kCalibratedDelay_s, paper::kCalibratedDelay_s + 0.25};
  g.noise_std = {paper::kCalibratedNoiseStd_cm - 0.05, paper::kCalibratedNoiseStd_cm, paper::kCalibratedNoiseStd_cm + 0.05};
  g.seeds = std_grid.seeds;
  const auto cal = study::calibrate(g);
  EXPECT_NEAR(cal.best.delay_s, paper::kCalibratedDelay_s, 1e-12);
  EXPECT_NEAR(cal.best.noise_std, paper::kCalibratedNoiseStd_cm, 1e-12);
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

TEST(ClosedLoop, TraceCarriesThePlantUnitsAndPidLeavesTheSmcColumnsZero) {
  const auto pid = study::run(study::ControllerKind::pid, 1, paper::calibrated_rig<double>(1), 1, {MetricSignal::measured, 0.5, true});
  EXPECT_EQ(pid.trace.output_unit, "cm");
  EXPECT_EQ(pid.trace.input_unit, "V");
  for (std::size_t k = 0; k < pid.trace.size(); ++k) {
    ASSERT_EQ(pid.trace.u_hat[k], 0.0);
    ASSERT_EQ(pid.trace.u_sd[k], 0.0);
    ASSERT_EQ(pid.trace.S[k], 0.0);
    ASSERT_EQ(pid.trace.delta_bar[k], 0.0);
  }
  const auto nanf = study::run(study::ControllerKind::nanfsmc, 1, paper::calibrated_rig<double>(1), 1, {MetricSignal::measured, 0.5, true});
  double du = 0;
  for (std::size_t k = 0; k < nanf.trace.size(); ++k) du += std::fabs(nanf.trace.u_hat[k]);
  EXPECT_GT(du, 0.0);
  static_assert(std::string_view(DcMotorArm<double>::output_unit) == "deg");
  static_assert(std::string_view(QuadrupleTank<double>::input_unit) == "V");
}
