// SPDX-License-Identifier: BSD-3-Clause
// The lane controller against N scalar controllers: every lane's command, status, diagnostics and
// weights bit for bit, on random parameters and inputs, with rejected samples in single lanes.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "nanfsmc/lanes/controller.hpp"
#include "nanfsmc/presets/paper.hpp"

namespace {

using namespace nanfsmc;

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

#define EXPECT_SAME_BITS(a, b, what) EXPECT_EQ(bits(a), bits(b)) << what << ": " << (a) << " vs " << (b)

template <typename C>
typename C::Params base();
template <>
paper::NanfsmcController<double>::Params base<paper::NanfsmcController<double>>() { return paper::nanfsmc<double>(); }
template <>
paper::AnsmcController<double>::Params base<paper::AnsmcController<double>>() { return paper::ansmc<double>(); }

// Random parameters around the paper preset; `options` also turns on the non-paper options (the
// guards always when `guards`, else in half the draws).
template <typename C>
typename C::Params draw(std::mt19937_64& rng, bool options, bool guards) {
  std::uniform_real_distribution<double> U(0, 1);
  auto p = base<C>();
  p.surface.k1 *= 0.5 + U(rng);
  p.law.Q_inv *= 0.5 + U(rng);
  p.startup.duration_s = U(rng) < 0.3 ? 0.0 : 2.0 * U(rng);
  p.derivative.tau_s = 0.2 + U(rng);
  for (int i = 0; i < C::Neurons; ++i) p.rbf.rho(i) *= 0.8 + 0.4 * U(rng);
  if (options) {
    p.smc.gamma = U(rng) < 0.5 ? 0.0 : U(rng);
    p.smc.boundary_layer = U(rng) < 0.5 ? 0.0 : 0.05 * U(rng);
    p.surface.clip_normalized = U(rng) < 0.5;
    p.law.sigma = U(rng) < 0.5 ? 0.0 : 0.5 * U(rng);
    p.law.nu = U(rng) < 0.5 ? 0.0 : U(rng);
    p.law.dead_zone = U(rng) < 0.5 ? 0.0 : 0.002 * U(rng);
    p.law.w_max = U(rng) < 0.5 ? std::numeric_limits<double>::infinity() : 1 + 3 * U(rng);
    p.law.projection = U(rng) < 0.5 ? WeightProjection::box : WeightProjection::ball;
    p.law.form = U(rng) < 0.3 ? AdaptationForm::continuous : AdaptationForm::per_sample;
    p.order = U(rng) < 0.5 ? UpdateOrder::update_then_output : UpdateOrder::output_then_update;
    p.freeze_adaptation_when_saturated = U(rng) < 0.5;
    p.u_max = 4 + 8 * U(rng);
    if (guards || U(rng) < 0.5) {
      p.guard.measurement_min = -1;
      p.guard.measurement_max = 32;
      p.guard.measurement_rate_max = 200;
      p.guard.reference_max = 25;
      p.guard.hold_timeout_s = 0.05;
      p.guard.safe_command = 1.5;
    }
  }
  return p;
}

template <typename C, int N>
void compare(std::uint64_t seed, bool options, int steps) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  std::array<typename C::Params, N> p;
  std::array<C, N> scalar;
  for (int l = 0; l < N; ++l) {
    p[std::size_t(l)] = draw<C>(rng, options, l == 1);  // lane 1: guards on (its burst times out)
    scalar[std::size_t(l)] = C(p[std::size_t(l)]);
  }
  lanes::LaneSmc<C, N> lane;
  ASSERT_TRUE(lane.configure(p).ok());
  std::array<double, N> y{}, r{};
  for (int l = 0; l < N; ++l) r[std::size_t(l)] = 10 + 10 * U(rng);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Status seen = Status::ok;
  for (int k = 0; k < steps; ++k) {
    std::array<double, N> yd{}, ym{}, dt{};
    for (int l = 0; l < N; ++l) {
      const auto i = std::size_t(l);
      if (U(rng) < 0.002) r[i] = 5 + 20 * U(rng);  // reference steps
      y[i] += 0.02 * (r[i] - y[i]) + 0.2 * (U(rng) - 0.5);
      yd[i] = r[i];
      ym[i] = y[i];
      dt[i] = 0.01;
      // rejected samples in single lanes: NaN, a bad dt, a spike, a NaN reference; and a burst
      // long enough for the hold to time out
      const double f = U(rng);
      if (f < 0.01) ym[i] = nan;
      else if (f < 0.015) dt[i] = U(rng) < 0.5 ? 0.0 : -1.0;
      else if (f < 0.02) ym[i] += 40;
      else if (f < 0.022) yd[i] = std::numeric_limits<double>::infinity();
      else if (f < 0.025) yd[i] = 40;
      if (l == 1 && k >= 1000 && k < 1020) ym[i] = nan;
    }
    const auto out = lane.step(lanes::load<double, N>(yd), lanes::load<double, N>(ym), lanes::load<double, N>(dt));
    for (int l = 0; l < N; ++l) {
      const auto i = std::size_t(l);
      const auto s = scalar[i].step(yd[i], ym[i], dt[i]);
      ASSERT_EQ(bits(s.command), bits(out.command[i])) << "lane " << l << " step " << k << ": " << s.command << " vs " << out.command[i];
      ASSERT_EQ(StatusBits(s.status), StatusBits(out.status[i])) << "lane " << l << " step " << k;
      seen |= s.status;
      if (k % 97 == 0 || k == steps - 1) {
        const auto a = scalar[i].diagnostics(), b = lane.diagnostics(l);
        EXPECT_SAME_BITS(a.e2, b.e2, "e2");
        EXPECT_SAME_BITS(a.e2_dot, b.e2_dot, "e2_dot");
        EXPECT_SAME_BITS(a.S, b.S, "S");
        EXPECT_SAME_BITS(a.u_hat, b.u_hat, "u_hat");
        EXPECT_SAME_BITS(a.u_sd, b.u_sd, "u_sd");
        EXPECT_SAME_BITS(a.delta_bar, b.delta_bar, "delta_bar");
        EXPECT_SAME_BITS(a.Q_inv, b.Q_inv, "Q_inv");
        EXPECT_SAME_BITS(a.command, b.command, "command");
        EXPECT_EQ(StatusBits(a.status), StatusBits(b.status));
        const auto wa = scalar[i].weights(), wb = lane.weights(l);
        for (int j = 0; j < C::Neurons; ++j) EXPECT_SAME_BITS(wa(j), wb(j), "w");
        EXPECT_SAME_BITS(wa.cwiseAbs().maxCoeff(), lane.max_abs_weight()[i], "max |w|");
      }
    }
  }
  // the run went through the rejections it is meant to test
  for (Status bit : {Status::measurement_invalid, Status::dt_invalid, Status::reference_invalid})
    EXPECT_TRUE(has(seen, bit)) << StatusBits(bit);
  if (options && N >= 4) {
    EXPECT_TRUE(has(seen, Status::measurement_implausible) && has(seen, Status::hold_timeout));
    EXPECT_TRUE(has(seen, Status::reference_clamped) || has(seen, Status::saturated_high));
  }
}

TEST(LaneController, NanfsmcPaperParamsBitIdentical) { compare<paper::NanfsmcController<double>, 4>(1, false, 4000); }
TEST(LaneController, NanfsmcAllOptionsBitIdentical) {
  for (std::uint64_t seed = 2; seed < 8; ++seed) compare<paper::NanfsmcController<double>, 4>(seed, true, 3000);
}
TEST(LaneController, AnsmcAllOptionsBitIdentical) {
  for (std::uint64_t seed = 11; seed < 15; ++seed) compare<paper::AnsmcController<double>, 4>(seed, true, 3000);
}
TEST(LaneController, EightLanesAndOneLane) {
  compare<paper::NanfsmcController<double>, 8>(21, true, 2000);
  compare<paper::NanfsmcController<double>, 1>(22, true, 2000);
}

// A NaN in one lane only: that lane holds its command and flags it, the others are untouched
// (equal to the same lanes stepped without the NaN).
TEST(LaneController, NanInOneLaneLeavesTheOthers) {
  using C = paper::NanfsmcController<double>;
  std::array<C::Params, 4> p;
  p.fill(paper::nanfsmc<double>());
  lanes::LaneSmc<C, 4> a, b;
  ASSERT_TRUE(a.configure(p).ok());
  ASSERT_TRUE(b.configure(p).ok());
  using V = lanes::Batch<double, 4>;
  for (int k = 0; k < 500; ++k) {
    const V yd(15.0), y(10.0 + 0.01 * k);
    V y_bad = y;
    if (k == 300) y_bad[2] = std::numeric_limits<double>::quiet_NaN();
    const double held = a.last_command()[2];
    const auto ra = a.step(yd, y_bad, V(0.01));
    const auto rb = b.step(yd, y, V(0.01));
    for (std::size_t l = 0; l < 4; ++l) {
      ASSERT_TRUE(std::isfinite(ra.command[l]));
      if (k == 300 && l == 2) {
        EXPECT_TRUE(has(ra.status[l], Status::measurement_invalid));
        EXPECT_EQ(bits(ra.command[l]), bits(held));
      } else if (k < 300 || l != 2) {
        EXPECT_EQ(bits(ra.command[l]), bits(rb.command[l])) << k << " " << l;
      }
    }
  }
}

TEST(LaneController, ConfigureNamesTheBadLane) {
  using C = paper::NanfsmcController<double>;
  std::array<C::Params, 4> p;
  p.fill(paper::nanfsmc<double>());
  p[3].law.Q_inv = -1;
  lanes::LaneSmc<C, 4> c;
  int bad = -1;
  const ConfigError e = c.configure(p, &bad);
  EXPECT_TRUE(e.names("Q_inv"));
  EXPECT_EQ(bad, 3);
  const auto r = c.step(lanes::Batch<double, 4>(15.0), lanes::Batch<double, 4>(10.0), lanes::Batch<double, 4>(0.01));
  for (auto s : r.status) EXPECT_EQ(s, Status::not_configured);
}

}  // namespace
