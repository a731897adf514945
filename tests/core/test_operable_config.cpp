// SPDX-License-Identifier: BSD-3-Clause
// Validation refuses configurations that pass field by field but cannot work in Scalar, in
// float and double; each error names the parameter and its value.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "nanfsmc/presets/robust.hpp"

using namespace nanfsmc;

template <typename T>
class OperableConfig : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(OperableConfig, Scalars);

namespace {
template <typename T>
struct Row {
  const char* what;
  std::function<void(typename paper::NanfsmcController<T>::Params&)> edit;
  const char* parameter;  ///< expected ConfigError::parameter
  const char* text;       ///< expected in the message (parameter and value)
};
template <typename T>
constexpr bool is_float = std::is_same_v<T, float>;
}  // namespace

TYPED_TEST(OperableConfig, InoperableAdaptiveConfigurationsAreRefused) {
  using T = TypeParam;
  using P = typename paper::NanfsmcController<T>::Params;
  const T tiny_rho = is_float<T> ? T(1e-20) : T(1e-300);     // 1 / (2 rho^2) overflows
  const T tiny_b = is_float<T> ? T(1e-30) : T(1e-200);       // b_lower^2 underflows to 0
  const T big_gamma = is_float<T> ? T(1e30) : T(1e300);
  const T big_q = std::numeric_limits<T>::max() / T(1.5);
  const std::vector<Row<T>> rows = {
      {"rho underflows 1/(2 rho^2)", [&](P& p) { p.rbf.rho(0) = tiny_rho; }, "rho", is_float<T> ? "rho[0] = 9.99999" : "rho[0] = 1e-300"},
      {"rho so small the network is dead almost everywhere", [](P& p) { p.rbf.set_equal_width(T(1e-3)); }, "rho", "rho = 0.001"},
      {"gamma / (2 b_lower^2): 0 / 0", [&](P& p) { p.smc.b_lower = tiny_b; }, "gamma", "gamma = 0"},
      {"gamma / (2 b_lower^2) overflows", [&](P& p) { p.smc.gamma = big_gamma; p.smc.b_lower = T(1e-10); }, "gamma", "gamma = 1"},
      {"Q_inv (1 + k1) overflows", [&](P& p) { p.law.Q_inv = big_q; p.surface.k1 = T(1); }, "Q_inv", "Q_inv = "},
      {"startup Q_inv (1 + k1) overflows", [&](P& p) { p.startup.Q_inv = big_q; p.surface.k1 = T(1); }, "startup.Q_inv", "startup.Q_inv = "},
      {"per-sample leakage factor >= 1", [](P& p) { p.law.nu = T(0); p.law.sigma = T(90); }, "sigma", "sigma = 90"},
      {"guard range empty", [](P& p) { p.guard.measurement_min = T(5); p.guard.measurement_max = T(5); }, "measurement_max", "measurement_max = 5"},
      {"guard rate 0", [](P& p) { p.guard.measurement_rate_max = T(0); }, "measurement_rate_max", "measurement_rate_max = 0"},
      {"hold time-out NaN", [](P& p) { p.guard.hold_timeout_s = std::numeric_limits<T>::quiet_NaN(); }, "hold_timeout_s", "hold_timeout_s = nan"},
      {"safe command inf", [](P& p) { p.guard.safe_command = std::numeric_limits<T>::infinity(); }, "safe_command", "safe_command = inf"},
      {"reference range inverted", [](P& p) { p.guard.reference_min = T(10); p.guard.reference_max = T(0); }, "reference_max", "reference_max = 0"},
  };
  for (const auto& row : rows) {
    auto p = paper::nanfsmc<T>();
    row.edit(p);
    const auto e = paper::NanfsmcController<T>::validate(p);
    ASSERT_FALSE(e.ok()) << row.what;
    EXPECT_STREQ(e.parameter, row.parameter) << row.what << ": " << e.message();
    EXPECT_NE(e.message().find(row.text), std::string::npos) << row.what << ": " << e.message();
    paper::NanfsmcController<T> c;
    EXPECT_FALSE(c.configure(p).ok()) << row.what;
    EXPECT_THROW(paper::NanfsmcController<T>{p}, std::invalid_argument) << row.what;
  }
  // the presets and moderately narrow widths still pass
  EXPECT_TRUE(paper::NanfsmcController<T>::validate(paper::nanfsmc<T>()).ok());
  EXPECT_TRUE(paper::AnsmcController<T>::validate(paper::ansmc<T>()).ok());
  EXPECT_TRUE(paper::NanfsmcController<T>::validate(robust::nanfsmc<T>()).ok());
  auto narrow = paper::nanfsmc<T>();
  narrow.rbf.set_equal_width(T(0.1));
  EXPECT_TRUE(paper::NanfsmcController<T>::validate(narrow).ok());
}

TYPED_TEST(OperableConfig, SmcTermAndPidProductsAreChecked) {
  using T = TypeParam;
  typename SmcTerm<T>::Params s;
  s.b_lower = is_float<T> ? T(1e-30) : T(1e-200);
  EXPECT_STREQ(SmcTerm<T>::validate(s).parameter, "gamma");
  s = {};
  s.boundary_layer = std::numeric_limits<T>::denorm_min();
  EXPECT_STREQ(SmcTerm<T>::validate(s).parameter, "boundary_layer");

  auto p = paper::pid<T>();
  p.anti_windup = AntiWindup::back_calculation;
  p.ki = std::numeric_limits<T>::denorm_min();
  p.kt = T(10);
  auto e = Pid<T>::validate(p);
  ASSERT_FALSE(e.ok());
  EXPECT_STREQ(e.parameter, "ki");
  p = paper::pid<T>();
  p.kp = std::numeric_limits<T>::max();
  p.kd = std::numeric_limits<T>::max();
  e = Pid<T>::validate(p);
  ASSERT_FALSE(e.ok());
  EXPECT_STREQ(e.parameter, "kp");
  EXPECT_TRUE(Pid<T>::validate(robust::pid<T>()).ok());
}
