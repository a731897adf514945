// SPDX-License-Identifier: BSD-3-Clause
// The compile-time-verified configuration (AdaptiveNeuralSmc::Verified, presets kNanfsmc / kAnsmc,
// also with ConstexprSettings) builds the same controller as the run-time configure(): the same
// commands and statuses, bit for bit, in float and double; and verify() refuses what validate()
// refuses, with the same error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "nanfsmc/presets/paper_constexpr.hpp"

using namespace nanfsmc;

namespace {
using VF = paper::NanfsmcInterpolationController<float>;
// Checked at compile time: the paper preset passes, a bad width is refused by name, index and value.
static_assert(VF::verify(paper::kNanfsmc<float>).ok(), "the paper preset is valid");
static_assert(paper::NanfsmcController<double>::verify(paper::kNanfsmc<double>).ok(), "the paper preset is valid");
static_assert(paper::AnsmcController<double>::verify(paper::kAnsmc<double>).ok(), "the paper preset is valid");
constexpr auto kBadRho = [] {
  auto p = paper::kNanfsmc<float>;
  p.rbf.rho(3) = -0.5f;
  return p;
}();
static_assert(VF::verify(kBadRho).names("rho") && VF::verify(kBadRho).index == 3 && VF::verify(kBadRho).value == -0.5,
              "a bad width is refused by name and value at compile time");
constexpr auto kBadTable = [] {
  auto p = paper::kNanfsmc<double>;
  p.gain.e[5] = p.gain.e[4];
  return p;
}();
static_assert(paper::NanfsmcController<double>::verify(kBadTable).names("e") &&
                  paper::NanfsmcController<double>::verify(kBadTable).index == 5,
              "a table that is not increasing is refused at compile time");
// The TS table's sets form the triangular partition: interpolation is what `automatic` resolves to.
static_assert(paper::NanfsmcController<float>::Verified<paper::kNanfsmc<float>>::gain.table().inference() ==
                  FuzzyInference::interpolation,
              "the paper's table is a triangular partition");

template <typename T>
class VerifiedConfig : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(VerifiedConfig, Scalars);

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Runs controllers side by side on a first-order stand-in for the tank (driven by the first one's
// command), with reference steps, saturation, and rejected samples (NaN measurement, dt = 0,
// NaN reference); expects equal commands and statuses at every step.
template <typename T, typename A, typename B>
void expect_same_commands(A& a, B& b, const char* what) {
  T y = 0;
  for (int k = 0; k < 4000; ++k) {
    T reference = k < 1500 ? T(10) : (k < 2500 ? T(15) : T(5));
    T measurement = y, dt = T(0.01);
    if (k % 397 == 0) measurement = std::numeric_limits<T>::quiet_NaN();
    if (k % 541 == 0) dt = T(0);
    if (k % 733 == 0) reference = std::numeric_limits<T>::quiet_NaN();
    const auto ra = a.step(reference, measurement, dt);
    const auto rb = b.step(reference, measurement, dt);
    ASSERT_TRUE(same_bits(ra.command, rb.command)) << what << ", step " << k << ": " << ra.command << " vs " << rb.command;
    ASSERT_EQ(ra.status, rb.status) << what << ", step " << k;
    y += T(0.01) * (T(0.3) * ra.command - T(0.05) * y);
  }
  for (int i = 0; i < A::Neurons; ++i) EXPECT_TRUE(same_bits(a.weights()(i), b.weights()(i))) << what << ", w" << i;
}
}  // namespace

TYPED_TEST(VerifiedConfig, TheConstexprWidthIsTheSquareRootOfRho2) {
  using T = TypeParam;
  EXPECT_TRUE(same_bits(T(paper::kRho), std::sqrt(T(paper::kRho2))));
  EXPECT_TRUE(same_bits(paper::kNanfsmc<T>.rbf.rho(0), paper::nanfsmc<T>().rbf.rho(0)));
}

TYPED_TEST(VerifiedConfig, VerifiedNanfsmcGivesTheRunTimeConfiguredCommands) {
  using T = TypeParam;
  using Runtime = paper::NanfsmcController<T>;            // inference chosen at configure()
  using Fixed = paper::NanfsmcInterpolationController<T>;  // interpolation fixed in the type
  Runtime runtime;
  ASSERT_TRUE(runtime.configure(paper::nanfsmc<T>()).ok());
  ASSERT_EQ(runtime.gain_policy().table().inference(), FuzzyInference::interpolation);

  Fixed verified;
  verified.configure(typename Fixed::template Verified<paper::kNanfsmc<T>>{});
  expect_same_commands<T>(runtime, verified, "verified, interpolation fixed");

  Runtime runtime2, verified_auto;
  ASSERT_TRUE(runtime2.configure(paper::nanfsmc<T>()).ok());
  verified_auto.configure(typename Runtime::template Verified<paper::kNanfsmc<T>>{});
  expect_same_commands<T>(runtime2, verified_auto, "verified, automatic inference");

  Runtime runtime3;
  Fixed fixed_runtime;
  ASSERT_TRUE(runtime3.configure(paper::nanfsmc<T>()).ok());
  ASSERT_TRUE(fixed_runtime.configure(paper::nanfsmc<T>()).ok());
  expect_same_commands<T>(runtime3, fixed_runtime, "interpolation fixed, run-time configure");

  using Constant = paper::NanfsmcConstexprController<T>;  // the settings compile-time constants too
  Runtime runtime4;
  Constant constant;
  ASSERT_TRUE(runtime4.configure(paper::nanfsmc<T>()).ok());
  EXPECT_EQ(constant.step(T(10), T(0), T(0.01)).status, Status::not_configured);
  constant.configure(typename Constant::template Verified<paper::kNanfsmc<T>>{});
  expect_same_commands<T>(runtime4, constant, "ConstexprSettings");
  EXPECT_LT(sizeof(Constant), sizeof(Runtime));  // the settings are not in the object
  const auto a = runtime4.params(), b = constant.params();
  EXPECT_EQ(a.law.Q_inv, b.law.Q_inv);
  EXPECT_EQ(a.startup.duration_s, b.startup.duration_s);
  EXPECT_EQ(a.u_max, b.u_max);
  EXPECT_EQ(a.gain.delta_bar, b.gain.delta_bar);
}

TYPED_TEST(VerifiedConfig, VerifiedAnsmcGivesTheRunTimeConfiguredCommands) {
  using T = TypeParam;
  using C = paper::AnsmcController<T>;
  C runtime, verified;
  ASSERT_TRUE(runtime.configure(paper::ansmc<T>()).ok());
  verified.configure(typename C::template Verified<paper::kAnsmc<T>>{});
  expect_same_commands<T>(runtime, verified, "ANSMC");
}

TYPED_TEST(VerifiedConfig, VerifyRefusesWhatConfigureRefusesWithTheSameError) {
  using T = TypeParam;
  using C = paper::NanfsmcController<T>;
  struct Edit {
    const char* what;
    std::function<void(typename C::Params&)> runtime;
    std::function<void(typename C::ConstexprParams&)> constant;
  };
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T tiny = std::is_same_v<T, float> ? T(1e-20) : T(1e-300);
  const std::vector<Edit> edits = {
      {"rho[3] < 0", [](auto& p) { p.rbf.rho(3) = T(-0.5); }, [](auto& p) { p.rbf.rho(3) = T(-0.5); }},
      {"centre NaN", [&](auto& p) { p.rbf.centres(1, 7) = nan; }, [&](auto& p) { p.rbf.centres(1, 7) = nan; }},
      {"widths too small", [&](auto& p) { p.rbf.set_equal_width(T(1e-3)); }, [&](auto& p) { p.rbf.set_equal_width(T(1e-3)); }},
      {"rho overflows", [&](auto& p) { p.rbf.rho(0) = tiny; }, [&](auto& p) { p.rbf.rho(0) = tiny; }},
      {"k1 = 0", [](auto& p) { p.surface.k1 = 0; }, [](auto& p) { p.surface.k1 = 0; }},
      {"Q_inv < 0", [](auto& p) { p.law.Q_inv = T(-1); }, [](auto& p) { p.law.Q_inv = T(-1); }},
      {"sigma too big", [](auto& p) { p.law.sigma = T(1000); }, [](auto& p) { p.law.sigma = T(1000); }},
      {"startup.Q_inv NaN", [&](auto& p) { p.startup.Q_inv = nan; }, [&](auto& p) { p.startup.Q_inv = nan; }},
      {"delta_bar < 0", [](auto& p) { p.gain.delta_bar[4] = T(-0.1); }, [](auto& p) { p.gain.delta_bar[4] = T(-0.1); }},
      {"e not increasing", [](auto& p) { p.gain.e[9] = T(0.1); }, [](auto& p) { p.gain.e[9] = T(0.1); }},
      {"u_max < u_min", [](auto& p) { p.u_max = T(-1); }, [](auto& p) { p.u_max = T(-1); }},
      {"guard NaN", [&](auto& p) { p.guard.measurement_min = nan; }, [&](auto& p) { p.guard.measurement_min = nan; }},
  };
  for (const auto& e : edits) {
    auto p = paper::nanfsmc<T>();
    auto q = paper::kNanfsmc<T>;
    e.runtime(p);
    e.constant(q);
    C c;
    const ConfigError at_run_time = c.configure(p);
    const ConfigError at_compile_time = C::verify(q);  // the constexpr function, here evaluated at run time
    ASSERT_FALSE(at_run_time.ok()) << e.what;
    EXPECT_EQ(at_compile_time.message(), at_run_time.message()) << e.what;
    EXPECT_TRUE(at_compile_time.names(at_run_time.parameter)) << e.what;
  }
}

TEST(VerifiedConfig, AFixedInferenceRefusesAnotherOneByName) {
  using G = FuzzyGain<double, 16, FuzzyInference::interpolation>;
  auto p = paper::fuzzy_table<double>();
  p.inference = FuzzyInference::max_min;
  G g;
  const auto e = g.configure(p);
  EXPECT_TRUE(e.names("inference")) << e.message();
  p.inference = FuzzyInference::automatic;
  EXPECT_TRUE(g.configure(p).ok());
  EXPECT_EQ(g.table().inference(), FuzzyInference::interpolation);

  FuzzyGain<double, 16, FuzzyInference::max_min> m;
  ASSERT_TRUE(m.configure(p).ok());
  for (double e2 = -5; e2 <= 5; e2 += 0.01) EXPECT_EQ(m.delta_bar(e2), m.table().evaluate_max_min(e2));
}
