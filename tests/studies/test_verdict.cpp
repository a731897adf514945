// SPDX-License-Identifier: BSD-3-Clause
// The verdict study on tiny grids: the readings' objectives, the regions, the rig-effect keys in
// specs, determinism across threads.
#include <gtest/gtest.h>

#include <cmath>

#include "nanfsmc/presets/paper_tables.hpp"
#include "nanfsmc/studies/engine.hpp"
#include "nanfsmc/studies/paper.hpp"
#include "nanfsmc/studies/verdict.hpp"

using namespace nanfsmc;
using namespace nanfsmc::studies;

TEST(Verdict, ObjectivesAreZeroOnThePapersOwnNumbersAndScaleFreeIgnoresTheScale) {
  std::array<double, 7> mae{}, iae{};
  std::array<double, 10> lv{};
  for (std::size_t k = 0; k < 7; ++k) {
    mae[k] = paper::kTable3[k].MAE;
    iae[k] = paper::kTable3[k].IAE;
  }
  const auto q = quoted_pid_levels();
  for (std::size_t j = 0; j < q.size(); ++j) lv[j] = q[j].value;
  EXPECT_NEAR(reading_objective(0, mae, iae, lv), 0.0, 1e-12);
  EXPECT_NEAR(reading_objective(1, mae, iae, lv), 0.0, 1e-12);
  EXPECT_NEAR(reading_objective(2, mae, iae, lv), 0.0, 1e-12);
  // IAE 1.4 x the paper's on every case: the cm s reading sees it, the ratios do not
  auto iae2 = iae;
  for (auto& x : iae2) x *= 1.4;
  EXPECT_NEAR(reading_objective(1, mae, iae2, lv), std::log(1.4) * std::log(1.4), 1e-12);
  EXPECT_NEAR(reading_objective(2, mae, iae2, lv), 0.0, 1e-12);
  // a level 0.5 cm off (one tolerance) on one of the 10: levels term 1/10, objective 1/20
  lv[0] += 0.5;
  double lt = 0, rt = 0;
  EXPECT_NEAR(reading_objective(2, mae, iae, lv, &lt, &rt), 0.05, 1e-12);
  EXPECT_NEAR(lt, 0.1, 1e-12);
  EXPECT_NEAR(rt, 0.0, 1e-12);
  // the quoted PID levels are the text's: 10 -> 17 cm peaks at 21.4 and dips to 15.5
  EXPECT_EQ(q[0].value, 21.4);
  EXPECT_EQ(q[1].value, 15.5);
  EXPECT_EQ(q.back().benchmark, 2);
}

TEST(Verdict, RegionsHoldTheBestAndOnlyPointsWithinTheSeedNoise) {
  VerdictGrid g = VerdictGrid::tiny();
  const auto r = calibrate_readings(g, false);
  ASSERT_EQ(r.points.size(), 4u);
  for (int m = 0; m < kReadings; ++m) {
    const auto mi = std::size_t(m);
    EXPECT_TRUE(r.in_region(m, r.best[mi]));
    EXPECT_GT(r.seed_noise[mi], 0.0);
    const double limit = r.points[r.best[mi]].objective[mi] + 2 * std::sqrt(2.0) * r.seed_noise[mi];
    for (std::size_t i = 0; i < r.points.size(); ++i)
      EXPECT_EQ(r.in_region(m, i), r.points[i].objective[mi] <= limit) << reading_name(m) << " point " << i;
  }
  // the MAE reading's objective is the paper study's calibration objective on the same runs
  const auto& p = r.points[0];
  EXPECT_NEAR(calibration_objective(p.mae), p.objective[0], 0.05 * p.objective[0] + 1e-3);
  // more noise, more MAE on the measured level
  EXPECT_GT(r.points[1].mae[0], r.points[0].mae[0]);
}

TEST(Verdict, SameRegionsOnOneAndTwoThreads) {
  VerdictGrid g{{1.5}, {0.3}, {1, 2}, {{"rig.pump_tau_s", Value(0.5)}}};
  BatchOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = calibrate_readings(g, true, one), b = calibrate_readings(g, true, two);
  for (int m = 0; m < kReadings; ++m) EXPECT_EQ(a.points[0].objective[std::size_t(m)], b.points[0].objective[std::size_t(m)]);
  EXPECT_EQ(a.points[0].nanfsmc[1].iae_true, b.points[0].nanfsmc[1].iae_true);
  EXPECT_TRUE(a.points[0].has_controllers);
  EXPECT_GT(a.points[0].nanfsmc[0].settling_s, 0.0);
}

TEST(Verdict, RigEffectKeysReachTheRunAndBadValuesNameTheKey) {
  RunSpec s = paper_spec("pid", 1, 1.0, 0.0, 1);
  s.set("scenario.time_scale", 0.25);
  const auto base = run(s);
  for (const char* key : {"rig.sensor_tau_s", "rig.noise_tau_s", "rig.noise_per_output", "rig.noise_per_command",
                          "rig.quantization", "rig.pump_tau_s", "rig.pump_dead_zone"}) {
    RunSpec e = s;
    e.set("rig.noise_std", 0.1).set(key, 0.5);
    RunSpec w = s;
    w.set("rig.noise_std", 0.1);
    const auto with = run(e), white = run(w);
    ASSERT_TRUE(with.ok()) << with.error;
    EXPECT_NE(with.channels[0].measured.IAE, white.channels[0].measured.IAE) << key;
    RunSpec bad = s;
    bad.set(key, -1.0);
    const auto rb = run(bad);
    EXPECT_FALSE(rb.ok());
    EXPECT_NE(rb.error.find(std::string(key).substr(4)), std::string::npos) << rb.error;
  }
  EXPECT_TRUE(base.ok());
}
