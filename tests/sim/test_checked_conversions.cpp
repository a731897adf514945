// SPDX-License-Identifier: BSD-3-Clause
// Checked float -> integer conversions of the rig, and the scenario's initial state, in float and double.
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <limits>
#include <string>

#include "nanfsmc/simulation.hpp"

using namespace nanfsmc;

template <typename T>
class CheckedConversions : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(CheckedConversions, Scalars);

TYPED_TEST(CheckedConversions, DelaySamplesMustFitAnInt) {
  using T = TypeParam;
  auto r = paper::rig<T>(T(2.2e7), T(0));
  const auto e = RigConfig<T>::validate(r);
  ASSERT_FALSE(e.ok());  // 2.2e9 samples: used to wrap to -2094967296 (no delay at all)
  EXPECT_STREQ(e.parameter, "delay_s");
  EXPECT_NE(e.message().find("delay_s = 22000000"), std::string::npos) << e.message();
  EXPECT_GE(r.delay_samples(), 0);
  r.delay_s = T(1.75);
  EXPECT_TRUE(RigConfig<T>::validate(r).ok());
  EXPECT_EQ(r.delay_samples(), 175);
  r.delay_s = T(2e7);  // 2e9 samples: still fits an int
  EXPECT_TRUE(RigConfig<T>::validate(r).ok());
  EXPECT_GT(r.delay_samples(), 1999000000);
}

TYPED_TEST(CheckedConversions, SampleCountIsCheckedForOverflowAndForLessThanOneSample) {
  using T = TypeParam;
  const auto r = paper::rig<T>();
  long n = -1;
  EXPECT_TRUE(r.sample_count(T(800), n).ok());
  EXPECT_EQ(n, 80000);
  auto e = r.sample_count(std::numeric_limits<T>::max(), n);  // / 0.01 overflows long
  ASSERT_FALSE(e.ok());
  EXPECT_STREQ(e.parameter, "duration_s");
  EXPECT_EQ(n, 0);
  e = r.sample_count(T(0.005), n);  // shorter than one sample
  ASSERT_FALSE(e.ok());
  EXPECT_STREQ(e.parameter, "duration_s");
  EXPECT_NE(e.message().find("Ts_s"), std::string::npos);
  e = r.sample_count(std::numeric_limits<T>::quiet_NaN(), n);
  ASSERT_FALSE(e.ok());
}

TYPED_TEST(CheckedConversions, InitialStateMustBeFiniteAndInThePlantsRange) {
  using T = TypeParam;
  auto s = paper::benchmark1<T>();
  const CoupledTank<T> plant;
  s.initial_state = {T(5), std::numeric_limits<T>::quiet_NaN()};
  auto e = Scenario<T>::validate(s, 1, 2);
  ASSERT_FALSE(e.ok());  // a NaN level used to make every sample a rejected NaN measurement
  EXPECT_STREQ(e.parameter, "initial_state");
  EXPECT_EQ(e.index, 1);
  EXPECT_FALSE(Scenario<T>::validate_for(s, plant).ok());
  for (T bad : {T(-1), T(31)}) {
    s.initial_state = {T(5), bad};
    EXPECT_TRUE(Scenario<T>::validate(s, 1, 2).ok());  // finite: the generic check passes
    e = Scenario<T>::validate_for(s, plant);            // the tank is 30 cm high
    ASSERT_FALSE(e.ok()) << bad;
    EXPECT_STREQ(e.parameter, "initial_state");
    EXPECT_EQ(e.index, 1);
  }
  s.initial_state = {T(5), T(30)};
  EXPECT_TRUE(Scenario<T>::validate_for(s, plant).ok());
  s.disturbances = {{T(10), 2, T(1)}};
  e = Scenario<T>::validate_for(s, plant);
  ASSERT_FALSE(e.ok());
  EXPECT_STREQ(e.parameter, "disturbances.state_index");
}
