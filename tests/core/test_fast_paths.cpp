// SPDX-License-Identifier: BSD-3-Clause
// Every fast path against its reference path, on random inputs, in float and double:
//  - Eq. (8) with the lane exp (core/lane_exp.hpp) over padded lanes vs std::exp (the stated ulp bound);
//  - the TS table by interpolation vs MAX-MIN + weighted average (Eq. 30), and the configure-time
//    detection that picks interpolation;
//  - the whole NANFSMC step vs the straightforward step of benchmarks/reference_step.hpp;
//  - the MIMO step's prepare-all-then-commit vs the all-or-nothing contract.
// Seed and count: NANFSMC_TEST_SEED, NANFSMC_TEST_COUNT (defaults below).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>

#include "../../benchmarks/reference_step.hpp"
#include "nanfsmc/core/mimo_controller.hpp"
#include "nanfsmc/presets/paper.hpp"

using namespace nanfsmc;

namespace {
unsigned long env_or(const char* name, unsigned long fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtoul(v, nullptr, 10) : fallback;
}
unsigned long seed() { return env_or("NANFSMC_TEST_SEED", 20261215ul); }
long count() { return long(env_or("NANFSMC_TEST_COUNT", 20000ul)); }

// Distance in units in the last place between two finite values of the same sign.
template <typename S>
long ulps(S a, S b) {
  using I = std::conditional_t<sizeof(S) == 8, std::int64_t, std::int32_t>;
  I ia, ib;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  return long(ia > ib ? ia - ib : ib - ia);
}
}  // namespace

template <typename T>
class FastPaths : public ::testing::Test {};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(FastPaths, Scalars);

// The bound stated in core/lane_exp.hpp: within 1 ulp of
// std::exp on every argument Eq. (8) gives for normalized inputs up to |x| = 12 (e2 up to 360
// output units), half of them in the |x| <= 1.2 the loop lives in.
TYPED_TEST(FastPaths, LaneExpActivationsWithinOneUlpOfStdExp) {
  using S = TypeParam;
  using Net = RbfNetwork<S, 2, 15>;
  static_assert(Net::Lanes % Net::Packet == 0 && Net::Lanes >= 15, "padded lanes");
  Net net(paper::rbf<S>());
  std::mt19937_64 rng(seed());
  std::uniform_real_distribution<double> wide(-12, 12), near(-1.2, 1.2);
  long worst = 0;
  for (long k = 0; k < count(); ++k) {
    const bool in_range = k % 2 == 0;
    const long bound = 1;
    const typename Net::Input x(S(in_range ? near(rng) : wide(rng)), S(in_range ? near(rng) / 4 : wide(rng)));
    const auto fast = net.template lane_activations<RbfExp::lanes>(x);
    const auto ref = net.template lane_activations<RbfExp::std_exp>(x);
    for (int i = 0; i < Net::Lanes; ++i) {
      if (i >= 15) {
        ASSERT_EQ(fast(i), S(0)) << "padding lane " << i;
        continue;
      }
      const S lo = std::numeric_limits<S>::min();
      if (ref(i) < lo || fast(i) < lo) {  // below the normal range both are ~0
        ASSERT_LE(std::fabs(fast(i) - ref(i)), 2 * lo);
        continue;
      }
      const long d = ulps(fast(i), ref(i));
      worst = std::max(worst, d);
      ASSERT_LE(d, bound) << "x = (" << x(0) << ", " << x(1) << "), neuron " << i;
    }
  }
  std::printf("max |lane exp - std::exp| = %ld ulp over %ld inputs\n", worst, count());
}

TYPED_TEST(FastPaths, InterpolationEqualsMaxMinOnRandomInputs) {
  using S = TypeParam;
  using Table = TsGainTable<S, 16>;
  auto p = paper::fuzzy_table<S>();
  const Table automatic(p);
  EXPECT_EQ(automatic.inference(), FuzzyInference::interpolation);  // detected: the paper's partition
  p.inference = FuzzyInference::max_min;
  const Table max_min(p);
  EXPECT_EQ(max_min.inference(), FuzzyInference::max_min);  // the general path stays available
  std::mt19937_64 rng(seed() + 1);
  std::uniform_real_distribution<double> u(-6, 6);
  const double tol = std::is_same<S, float>::value ? 2e-7 : 1e-15;  // relative to the largest gain, 0.6
  for (long k = 0; k < count(); ++k) {
    const S e = S(u(rng));
    ASSERT_NEAR(double(automatic.evaluate(e)), double(max_min.evaluate(e)), tol) << "e = " << e;
    ASSERT_EQ(automatic.evaluate(e), automatic.evaluate_interpolation(e));
    ASSERT_EQ(max_min.evaluate(e), max_min.evaluate_max_min(e));
  }
  for (int i = 0; i < 16; ++i) {  // the breakpoints themselves, both sides
    ASSERT_NEAR(double(automatic.evaluate(p.e[i])), double(p.delta_bar[i]), tol);
    ASSERT_NEAR(double(automatic.evaluate(-p.e[i])), double(p.delta_bar[i]), tol);
  }
  EXPECT_EQ(automatic.evaluate(S(NAN)), p.delta_bar[15]);
  EXPECT_EQ(automatic.evaluate(std::numeric_limits<S>::infinity()), p.delta_bar[15]);
}

TYPED_TEST(FastPaths, RandomTablesAreDetectedAndAgree) {
  using S = TypeParam;
  using Table = TsGainTable<S, 8>;
  std::mt19937_64 rng(seed() + 2);
  std::uniform_real_distribution<double> gap(0.05, 2), gain(0, 3), u(-15, 15);
  for (int t = 0; t < 50; ++t) {
    typename Table::Params p;
    p.e[0] = 0;
    for (int i = 0; i < 8; ++i) {
      if (i) p.e[i] = S(double(p.e[i - 1]) + gap(rng));
      p.delta_bar[i] = S(gain(rng));
    }
    const Table fast(p);
    ASSERT_EQ(fast.inference(), FuzzyInference::interpolation);
    const double tol = (std::is_same<S, float>::value ? 1e-6 : 1e-14) * 3;
    for (long k = 0; k < count() / 50; ++k) {
      const S e = S(u(rng));
      ASSERT_NEAR(double(fast.evaluate_interpolation(e)), double(fast.evaluate_max_min(e)), tol) << "table " << t << " e = " << e;
    }
  }
}

// Equally spaced breakpoints take the O(1) path (segment floor(|e| / h), no search, no division):
// detected at configure(), equal to MAX-MIN on random inputs, at and around every breakpoint.
// Unequal ones (the paper's table, the random tables above) keep the binary search.
TYPED_TEST(FastPaths, EquallySpacedTablesTakeTheUniformPathAndAgree) {
  using S = TypeParam;
  using Table = TsGainTable<S, 16>;
  EXPECT_EQ(Table(paper::fuzzy_table<S>()).uniform_inv_h(), S(0));  // the paper's breakpoints are not equally spaced
  std::mt19937_64 rng(seed() + 3);
  std::uniform_real_distribution<double> spacing(0.01, 3), gain(0, 3), u(-1, 1);
  for (int t = 0; t < 20; ++t) {
    typename Table::Params p;
    const double h = spacing(rng);
    for (int i = 0; i < 16; ++i) {
      p.e[std::size_t(i)] = S(h * i);
      p.delta_bar[std::size_t(i)] = S(gain(rng));
    }
    const Table fast(p);
    ASSERT_EQ(fast.inference(), FuzzyInference::interpolation);
    ASSERT_GT(fast.uniform_inv_h(), S(0)) << "table " << t << " h = " << h;
    auto q = p;
    q.e[7] = S(double(q.e[7]) + 0.3 * h);  // one breakpoint moved: no longer equally spaced
    ASSERT_EQ(Table(q).uniform_inv_h(), S(0));
    double slope = 0;  // rounding of e itself moves either result by up to ulp(e) times the steepest slope
    for (int i = 0; i + 1 < 16; ++i)
      slope = std::max(slope, std::fabs(double(p.delta_bar[std::size_t(i + 1)]) - double(p.delta_bar[std::size_t(i)])) / h);
    const double eps = std::numeric_limits<S>::epsilon();
    auto tol_at = [&](S e) { return 8 * eps * (std::fabs(double(e)) * slope + 3); };
    const double span = 17 * h;
    for (long k = 0; k < count() / 20; ++k) {
      const S e = S(u(rng) * span);
      ASSERT_NEAR(double(fast.evaluate(e)), double(fast.evaluate_max_min(e)), tol_at(e)) << "table " << t << " e = " << e;
    }
    for (int i = 0; i < 16; ++i)
      for (S e : {p.e[std::size_t(i)], std::nextafter(p.e[std::size_t(i)], S(0)), std::nextafter(p.e[std::size_t(i)], S(100))}) {
        ASSERT_NEAR(double(fast.evaluate(e)), double(fast.evaluate_max_min(e)), tol_at(e)) << "table " << t << " e = " << e;
        ASSERT_NEAR(double(fast.evaluate(-e)), double(fast.evaluate_max_min(-e)), tol_at(e)) << "table " << t << " e = " << -e;
      }
  }
}

// The library's step (packet exp, interpolation, no Params copy) against the straightforward step,
// on inputs like a closed loop: piecewise-constant references and a noisy level that moves.
TYPED_TEST(FastPaths, NanfsmcStepMatchesTheStraightforwardStep) {
  using S = TypeParam;
  const auto params = paper::nanfsmc<S>();
  paper::NanfsmcController<S> fast(params);
  bench::ReferenceStep<S, 15, 16> ref(params);
  std::mt19937_64 rng(seed() + 3);
  std::normal_distribution<double> noise(0, 0.5);
  std::uniform_real_distribution<double> target(5, 25);
  double level = 0, reference = 10;
  const double rel = std::is_same<S, float>::value ? 2e-4 : 1e-9;
  for (long k = 0; k < count(); ++k) {
    if (k % 4000 == 0) reference = target(rng);
    const S y = S(level + noise(rng));
    const auto rf = fast.step(S(reference), y, S(0.01));
    const S ur = ref.step(S(reference), y, S(0.01));
    level += 0.01 * (0.05 * (double(rf.command) - 3.0) + 0.01 * (reference - level));
    // sgn(S) sees the same surface value in both (identical derivative filter and surface
    // arithmetic), so the commands differ by rounding of h and delta_bar only.
    ASSERT_NEAR(double(rf.command), double(ur), rel * (1 + std::fabs(double(ur)))) << "step " << k;
    for (int i = 0; i < 15; ++i)
      ASSERT_NEAR(double(fast.weights()(i)), double(ref.weights()[i]), rel * (1 + std::fabs(double(ref.weights()[i])))) << "step " << k;
  }
}

// The MIMO all-or-nothing step: an internal fault on channel 1 leaves channel 0 untouched too.
TYPED_TEST(FastPaths, MimoInternalFaultOnOneChannelUndoesTheOthers) {
  using S = TypeParam;
  using M = MimoNanfsmc<S, 3>;
  typename M::Params p;
  for (auto& c : p.channel) c = paper::nanfsmc<S>();
  M m(p);
  typename M::Vector r, y;
  r << S(10), S(12), S(14);
  for (int k = 0; k < 50; ++k) {
    y << S(k) * S(0.1), S(k) * S(0.2), S(k) * S(0.3);
    ASSERT_TRUE(m.step(r, y, S(0.01)).ok());
  }
  std::array<typename M::Channel::Weights, 3> w;
  std::array<S, 3> e2;
  for (int c = 0; c < 3; ++c) {
    w[std::size_t(c)] = m.weights(c);
    e2[std::size_t(c)] = m.diagnostics(c).e2;
  }
  const auto u_before = m.last_command();
  const S big = std::numeric_limits<S>::max();
  r << S(10), big, S(14);
  y << S(1), -big, S(2);  // finite samples, but e2 = inf on channel 1: an internal fault
  const auto res = m.step(r, y, S(0.01));
  EXPECT_FALSE(res.ok());
  EXPECT_TRUE(has(res.channel_status[1], Status::internal_fault));
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(m.weights(c), w[std::size_t(c)]) << "channel " << c;
    EXPECT_EQ(m.channel(c).diagnostics().e2, e2[std::size_t(c)]) << "channel " << c;
  }
  EXPECT_EQ(m.last_command(), u_before);
  // and the next good step continues exactly as if the bad one had not happened
  M twin(p);
  r << S(10), S(12), S(14);
  for (int k = 0; k < 50; ++k) {
    y << S(k) * S(0.1), S(k) * S(0.2), S(k) * S(0.3);
    twin.step(r, y, S(0.01));
  }
  y << S(5), S(6), S(7);
  const auto a = m.step(r, y, S(0.01)), b = twin.step(r, y, S(0.01));
  EXPECT_EQ(a.command, b.command);
}
