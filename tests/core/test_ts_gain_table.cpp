// SPDX-License-Identifier: BSD-3-Clause
// TS fuzzy gain table, Sec. III.B / Eq. (30): the MAX-MIN + weighted-average inference equals
// piecewise-linear interpolation of the table in |e| (flat beyond the last breakpoint) everywhere,
// and hits the table at the breakpoints.
#include <gtest/gtest.h>

#include <random>

#include "nanfsmc/fuzzy/ts_gain_table.hpp"
#include "nanfsmc/presets/paper.hpp"

using namespace nanfsmc;

namespace {
// Independent reference: linear interpolation of (e_i, delta_i) at |e|, clamped at the ends.
template <typename P>
double interpolate(const P& p, double e) {
  const double x = std::fabs(e);
  const int n = int(p.e.size());
  if (x >= double(p.e[n - 1])) return double(p.delta_bar[n - 1]);
  for (int i = 1; i < n; ++i)
    if (x <= double(p.e[i])) {
      const double a = double(p.e[i - 1]), b = double(p.e[i]);
      return double(p.delta_bar[i - 1]) + (x - a) / (b - a) * (double(p.delta_bar[i]) - double(p.delta_bar[i - 1]));
    }
  return double(p.delta_bar[n - 1]);
}
}  // namespace

template <typename T>
class TsTyped : public ::testing::Test {};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(TsTyped, Scalars);

TYPED_TEST(TsTyped, HitsTheTableAtEveryBreakpointOnBothSides) {
  using S = TypeParam;
  const auto p = paper::fuzzy_table<S>();
  TsGainTable<S, 16> t(p);
  for (int i = 0; i < 16; ++i) {
    EXPECT_NEAR(t.evaluate(p.e[i]), p.delta_bar[i], S(1e-6)) << "breakpoint " << i;
    EXPECT_NEAR(t.evaluate(-p.e[i]), p.delta_bar[i], S(1e-6)) << "breakpoint -" << i;
  }
}

TYPED_TEST(TsTyped, EqualsPiecewiseLinearInterpolationEverywhere) {
  using S = TypeParam;
  const auto p = paper::fuzzy_table<S>();
  TsGainTable<S, 16> t(p);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-6.0, 6.0);
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double e = u(rng);
    const double tol = std::is_same<S, float>::value ? 1e-5 : 1e-12;
    ASSERT_NEAR(double(t.evaluate(S(e))), interpolate(p, e), tol) << "e = " << e;
  }
  // flat beyond +-4 cm (trapezoid shoulders)
  EXPECT_NEAR(t.evaluate(S(100)), S(0.6), S(1e-6));
  EXPECT_NEAR(t.evaluate(S(-100)), S(0.6), S(1e-6));
}

TEST(Ts, FiringStrengthsOfAPartitionSumToOne) {
  TsGainTable<double, 16> t(paper::fuzzy_table<double>());
  for (double e = -5; e <= 5; e += 0.01) {
    double sum = 0;
    for (int i = 0; i < 16; ++i) sum += t.firing(i, e);
    ASSERT_NEAR(sum, 1.0, 1e-12) << e;
  }
}

TEST(Ts, NonFiniteInputGivesTheLargestGainNotNaN) {
  TsGainTable<double, 16> t(paper::fuzzy_table<double>());
  EXPECT_EQ(t.evaluate(std::nan("")), 0.6);
}

TEST(Ts, ValidationNamesTheBreakpoint) {
  auto p = paper::fuzzy_table<double>();
  p.e[5] = 0.2;  // not > e_4 = 0.25
  const auto e = TsGainTable<double, 16>::validate(p);
  ASSERT_FALSE(e.ok());
  EXPECT_STREQ(e.parameter, "e");
  EXPECT_EQ(e.index, 5);
  EXPECT_EQ(e.value, 0.2);
  EXPECT_NE(e.message().find("e[5] = 0.2"), std::string::npos) << e.message();
  using Table = TsGainTable<double, 16>;
  EXPECT_THROW(Table{p}, std::invalid_argument);
}
