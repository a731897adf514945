// SPDX-License-Identifier: BSD-3-Clause
// Virtual rig: delay, seeded noise, pump limits, ZOH, disturbance events, reference profiles.
#include <gtest/gtest.h>

#include <cmath>

#include "nanfsmc/simulation.hpp"
#include "rig_fixtures.hpp"

using namespace nanfsmc;

namespace {
using test::ConstantCommand;
using test::flat;
}  // namespace

TEST(Rig, TransportDelayShiftsTheMeasurementByWholeSamples) {
  TransportDelay<double> d(3, -1.0);
  EXPECT_EQ(d.delay_samples(), 3);
  std::vector<double> out;
  for (int k = 0; k < 6; ++k) out.push_back(d.push(k));
  EXPECT_EQ(out, (std::vector<double>{-1, -1, -1, 0, 1, 2}));
  TransportDelay<double> none(0, 0.0);
  EXPECT_EQ(none.push(5.0), 5.0);

  CoupledTank<double> plant;
  ConstantCommand c;
  auto rig = paper::rig<double>(0.5, 0.0);
  const auto tr = run_closed_loop(plant, c, flat(20), rig);
  for (std::size_t k = 50; k < tr.size(); ++k) ASSERT_DOUBLE_EQ(tr.output_measured[k], tr.output_true[k - 50]);
}

TEST(Rig, SeededGaussianNoise) {
  GaussianNoise a(7), b(7), c(8);
  double s = 0, s2 = 0;
  const int n = 200000;
  bool differ = false;
  for (int k = 0; k < n; ++k) {
    const double x = a(0.5);
    ASSERT_EQ(x, b(0.5));
    differ |= x != c(0.5);
    s += x;
    s2 += x * x;
  }
  EXPECT_TRUE(differ);
  EXPECT_NEAR(s / n, 0.0, 0.005);
  EXPECT_NEAR(std::sqrt(s2 / n), 0.5, 0.005);

  CoupledTank<double> plant;
  ConstantCommand cc;
  const auto t1 = run_closed_loop(plant, cc, flat(10), paper::rig<double>(0.0, 0.2, 3));
  const auto t2 = run_closed_loop(plant, cc, flat(10), paper::rig<double>(0.0, 0.2, 3));
  EXPECT_EQ(t1.output_measured, t2.output_measured);
  EXPECT_EQ(t1.output_true, t2.output_true);  // noise never reaches the plant under a fixed u
}

TEST(Rig, PumpLimitsAndZeroOrderHold) {
  CoupledTank<double> plant;
  ConstantCommand c{50.0};
  auto rig = paper::rig<double>();
  rig.u_max = 5.0;
  const auto tr = run_closed_loop(plant, c, flat(5), rig);
  for (double u : tr.command) ASSERT_EQ(u, 5.0);
  c.u = -3;
  const auto tr2 = run_closed_loop(plant, c, flat(5), rig);
  for (double u : tr2.command) ASSERT_EQ(u, 0.0);
  // ZOH: one sample of the rig equals one integrate_zoh call with the held input
  c.u = 4.0;
  const auto tr3 = run_closed_loop(plant, c, flat(0.02), rig);
  const auto x1 = integrate_zoh(plant, CoupledTank<double>::State::Zero().eval(), CoupledTank<double>::Input::Constant(4.0), rig.Ts_s, rig.substeps);
  EXPECT_EQ(tr3.size(), 2u);
  EXPECT_DOUBLE_EQ(tr3.output_true[1], x1(1));
}

TEST(Rig, DisturbanceAddsLevelAtItsTime) {
  CoupledTank<double> plant;
  ConstantCommand c{3.0};
  auto sc = flat(40);
  sc.initial_state = {5.0, 12.0};
  auto with = sc;
  with.disturbances = {{20.0, 1, 7.0}};
  const auto a = run_closed_loop(plant, c, sc, paper::rig<double>());
  const auto b = run_closed_loop(plant, c, with, paper::rig<double>());
  const std::size_t k = 2000;  // t = 20 s
  EXPECT_DOUBLE_EQ(a.output_true[k - 1], b.output_true[k - 1]);
  EXPECT_NEAR(b.output_true[k] - a.output_true[k], 7.0, 0.01);  // 7 cm poured at once
  EXPECT_GT(b.output_true.back(), a.output_true.back());
}

TEST(Rig, ReferenceProfilesOfTheBenchmarks) {
  const auto b1 = paper::benchmark1<double>(), b2 = paper::benchmark2<double>();
  EXPECT_EQ(b1.reference[0].at(0), 10);
  EXPECT_EQ(b1.reference[0].at(199.99), 10);
  EXPECT_EQ(b1.reference[0].at(200), 17);
  EXPECT_EQ(b1.reference[0].at(450), 22);
  EXPECT_EQ(b1.reference[0].at(799), 13);
  EXPECT_EQ(b2.reference[0].at(450), 20);
  ASSERT_EQ(b2.disturbances.size(), 2u);
  EXPECT_EQ(b2.disturbances[1].t_s, 500);
  EXPECT_EQ(b2.disturbances[1].delta, 7);
  EXPECT_TRUE(b1.disturbances.empty());
}

// The runners read the reference through a cursor: the same value as at(t) for times that never
// decrease, before the first step, on a step's time, between steps, repeated and past the last.
TEST(Rig, ReferenceCursorEqualsAtForTimesThatNeverDecrease) {
  ReferenceProfile<double> p;
  p.steps = {{5.0, 1.0}, {10.0, -2.0}, {10.5, 3.0}, {20.0, 4.0}};
  ReferenceProfile<double>::Cursor c(p);
  const double times[] = {0.0, 4.999, 5.0, 5.0, 7.0, 10.0, 10.25, 10.5, 10.5, 19.99, 20.0, 1e9};
  for (double t : times) EXPECT_EQ(c.at(t), p.at(t)) << "t = " << t;
  // Sampled as a run samples it, t = k Ts: every step of the benchmark's profile, value for value.
  const auto b1 = paper::benchmark1<double>();
  ReferenceProfile<double>::Cursor run(b1.reference[0]);
  for (long k = 0; k < 80000; ++k) {
    const double t = double(k) * 0.01;
    ASSERT_EQ(run.at(t), b1.reference[0].at(t)) << "k = " << k;
  }
  ReferenceProfile<double> empty;
  EXPECT_EQ(ReferenceProfile<double>::Cursor(empty).at(3.0), empty.at(3.0));
}
