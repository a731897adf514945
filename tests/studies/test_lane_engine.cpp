// SPDX-License-Identifier: BSD-3-Clause
// The study engine's lane batches against its scalar path: the same rows (every metric bit for bit,
// the errors, the traces) on the paper study, the verdict's grid and random plant draws.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include "nanfsmc/presets/paper_benchmarks.hpp"
#include "nanfsmc/studies/engine.hpp"
#include "nanfsmc/studies/paper.hpp"
#include "nanfsmc/studies/verdict.hpp"

namespace {

using namespace nanfsmc;
using namespace nanfsmc::studies;

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

std::vector<RunRow> run_both(const std::vector<RunSpec>& specs, std::vector<RunRow>& scalar, unsigned threads = 2) {
  BatchOptions o;
  o.threads = threads;
  o.lanes = false;
  scalar = run_batch(specs, o);
  o.lanes = true;
  return run_batch(specs, o);
}

void expect_same_rows(const std::vector<RunRow>& a, const std::vector<RunRow>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].error, b[i].error) << "row " << i;
    const auto ma = a[i].metrics(), mb = b[i].metrics();
    ASSERT_EQ(ma.size(), mb.size()) << "row " << i;
    for (std::size_t k = 0; k < ma.size(); ++k) {
      if (ma[k].first == "wall_s") continue;  // a measurement
      EXPECT_EQ(ma[k].first, mb[k].first);
      EXPECT_EQ(bits(ma[k].second), bits(mb[k].second)) << "row " << i << " " << ma[k].first << ": " << ma[k].second << " vs " << mb[k].second;
    }
    EXPECT_EQ(a[i].trace.t_s.size(), b[i].trace.t_s.size()) << "row " << i;
    EXPECT_TRUE(a[i].trace.command == b[i].trace.command && a[i].trace.output_measured == b[i].trace.output_measured &&
                a[i].trace.w == b[i].trace.w && a[i].trace.status == b[i].trace.status)
        << "row " << i;
  }
}

TEST(LaneEngine, PaperStudyRowsIdentical) {
  std::vector<RunSpec> specs;
  for (const char* c : {"nanfsmc", "ansmc", "pid"})
    for (int b = 1; b <= 2; ++b)
      for (std::uint64_t seed = 1; seed <= 5; ++seed) specs.push_back(paper_spec(c, b, nanfsmc::paper::kCalibratedDelay_s, nanfsmc::paper::kCalibratedNoiseStd_cm, seed));
  specs[3].keep_trace = true;  // a trace from a lane batch
  std::vector<RunRow> scalar;
  const auto laned = run_both(specs, scalar);
  expect_same_rows(scalar, laned);
  EXPECT_FALSE(laned[3].trace.t_s.empty());
  for (const auto& r : laned) EXPECT_TRUE(r.ok()) << r.error;
  // The five NANFSMC runs of benchmark 1 went through a lane batch: the rows of one batch carry its
  // time per run (the same wall_s); alone, each run has its own.
  int shared = 0;
  for (std::size_t i = 0; i < 5; ++i)
    for (std::size_t j = i + 1; j < 5; ++j) shared += laned[i].wall_s == laned[j].wall_s;
  EXPECT_GE(shared, 6);  // at least 4 rows of one batch: 6 equal pairs
}

// The verdict's grid (the tiny one; the same point_specs as the standard grid): its regions and
// outcomes with the lanes equal those of the scalar path.
TEST(LaneEngine, VerdictGridIdentical) {
  BatchOptions o;
  o.threads = 2;
  o.lanes = false;
  const Regions a = calibrate_readings(VerdictGrid::tiny(), true, o);
  o.lanes = true;
  const Regions b = calibrate_readings(VerdictGrid::tiny(), true, o);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t p = 0; p < a.points.size(); ++p) {
    for (std::size_t r = 0; r < a.points[p].objective.size(); ++r)
      EXPECT_EQ(bits(a.points[p].objective[r]), bits(b.points[p].objective[r]));
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(bits(a.points[p].nanfsmc[std::size_t(k)].iae_measured), bits(b.points[p].nanfsmc[std::size_t(k)].iae_measured));
      EXPECT_EQ(bits(a.points[p].ansmc[std::size_t(k)].settling_s), bits(b.points[p].ansmc[std::size_t(k)].settling_s));
      EXPECT_EQ(bits(a.points[p].nanfsmc[std::size_t(k)].overshoot_after_disturbance),
                bits(b.points[p].nanfsmc[std::size_t(k)].overshoot_after_disturbance));
    }
  }
  EXPECT_EQ(a.best, b.best);
}

// Random draws of the plant, the controller and the rig, with specs that cannot join a batch mixed
// in (another plant, an invalid parameter, another duration): every row as the scalar path's.
TEST(LaneEngine, RandomPlantDrawsIdentical) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<RunSpec> specs;
  for (int i = 0; i < 27; ++i) {
    RunSpec s;
    s.plant = "coupled_tank";
    s.controller = U(rng) < 0.7 ? "nanfsmc" : "ansmc";
    s.scenario = U(rng) < 0.5 ? "benchmark1" : "benchmark2";
    s.set("scenario.time_scale", Value(U(rng) < 0.8 ? 0.25 : 0.125));
    s.set("plant.C1", Value(0.45 + 0.2 * U(rng)));
    s.set("plant.C2", Value(0.45 + 0.2 * U(rng)));
    s.set("plant.Kp_cm3_s_V", Value(9.0 + 3 * U(rng)));
    s.set("rig.delay_s", Value(2.5 * U(rng)));
    s.set("rig.noise_std", Value(U(rng)));
    s.set("rig.seed", Value(1 + i));
    if (U(rng) < 0.3) s.set("rig.pump_tau_s", Value(0.3 * U(rng)));
    s.set("controller.Q_inv", Value(0.006 + 0.02 * U(rng)));
    specs.push_back(s);
  }
  specs[5].set("controller.Q_inv", Value(-1.0));  // invalid: the scalar path's error
  specs[9].plant = "dc_motor_arm";
  specs[9].scenario = "benchmark";
  specs[9].params.clear();
  specs[12].set("rig.Ts_s", Value(0.02));  // another sample time: its own group
  std::vector<RunRow> scalar;
  const auto laned = run_both(specs, scalar);
  expect_same_rows(scalar, laned);
  EXPECT_FALSE(laned[5].ok());
  EXPECT_TRUE(laned[9].ok()) << laned[9].error;
}

TEST(LaneEngine, OneThreadAndCancel) {
  std::vector<RunSpec> specs;
  for (std::uint64_t seed = 1; seed <= 9; ++seed) {
    auto s = paper_spec("nanfsmc", 2, 1.0, 0.3, seed);
    s.set("scenario.time_scale", Value(0.1));
    specs.push_back(s);
  }
  std::vector<RunRow> scalar;
  const auto laned = run_both(specs, scalar, 1);
  expect_same_rows(scalar, laned);
  std::atomic<bool> cancel{true};
  BatchOptions o;
  o.cancel = &cancel;
  for (const auto& r : run_batch(specs, o)) EXPECT_EQ(r.error, "cancelled");
}

}  // namespace
