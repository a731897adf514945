// SPDX-License-Identifier: BSD-3-Clause
// State as data: state() / set_state() round trip (warm start), validation, and the functional
// step next() = step() on a copy, for NANFSMC, ANSMC, PID and the MIMO controller.
#include <gtest/gtest.h>

#include <cmath>

#include "nanfsmc/core/mimo_controller.hpp"
#include "nanfsmc/presets/paper.hpp"
#include "nanfsmc/presets/quadruple_tank.hpp"

namespace nanfsmc {
namespace {

template <typename C>
void drive(C& c, int n, int start = 0) {
  double y = 0;
  for (int k = start; k < start + n; ++k) {
    const auto r = c.step(10.0 + 3.0 * (k > 150), y, 0.01);
    y += 0.01 * (0.8 * r.command - 0.05 * y);
  }
}

template <typename C>
void check_warm_start_and_next(const typename C::Params& p) {
  C a(p);
  drive(a, 300);
  const typename C::State s = a.state();
  C b(p);
  ASSERT_TRUE(b.set_state(s).ok());
  for (int k = 0; k < 200; ++k) {
    const auto t = b.next(b.state(), 12.0, 0.1 * k, 0.01);  // pure: b unchanged by it
    const auto ra = a.step(12.0, 0.1 * k, 0.01);
    const auto rb = b.step(12.0, 0.1 * k, 0.01);
    ASSERT_EQ(ra.command, rb.command);
    ASSERT_EQ(t.result.command, rb.command);
    ASSERT_EQ(ra.status, rb.status);
  }
  auto bad = s;
  bad.u_last = std::nan("");
  const ConfigError e = b.set_state(bad);
  EXPECT_FALSE(e.ok());
  EXPECT_STREQ(e.parameter, "u_last");
  bad = s;
  bad.derivative.d = INFINITY;
  EXPECT_STREQ(b.set_state(bad).parameter, "derivative_d");
}

TEST(State, NanfsmcWarmStartAndFunctionalStep) {
  check_warm_start_and_next<paper::NanfsmcController<double>>(paper::nanfsmc<double>());
  paper::NanfsmcController<double> c(paper::nanfsmc<double>());
  auto s = c.state();
  s.w(3) = NAN;
  const auto e = c.set_state(s);
  EXPECT_STREQ(e.parameter, "w");
  EXPECT_EQ(e.index, 3);
  EXPECT_EQ(c.weights()(3), 0.0);  // unchanged on error
}
TEST(State, AnsmcWarmStartAndFunctionalStep) {
  check_warm_start_and_next<paper::AnsmcController<double>>(paper::ansmc<double>());
}
TEST(State, PidWarmStartAndFunctionalStep) { check_warm_start_and_next<Pid<double>>(paper::pid<double>(2)); }

TEST(State, MimoChannelsAllOrNothing) {
  using C = qts::NanfsmcController<double>;
  C a(qts::nanfsmc<double>(QtsSetting::nonminimum_phase));
  for (int k = 0; k < 300; ++k) a.step(C::Vector(10, 11), C::Vector(0.01 * k, 0.02 * k), 0.01);
  const auto s = a.state();
  C b(qts::nanfsmc<double>(QtsSetting::nonminimum_phase));
  ASSERT_TRUE(b.set_state(s).ok());
  EXPECT_EQ(a.last_command(), b.last_command());
  const auto t = b.next(s, C::Vector(10, 11), C::Vector(3, 4), 0.01);
  EXPECT_EQ(a.step(C::Vector(10, 11), C::Vector(3, 4), 0.01).command, t.result.command);
  auto bad = s;
  bad.channel[1].elapsed_s = -1;
  const auto e = b.set_state(bad);
  EXPECT_EQ(e.channel, 1);
  EXPECT_STREQ(e.parameter, "elapsed_s");
  EXPECT_EQ(b.state().channel[0].w, s.channel[0].w);  // unchanged on error
}

}  // namespace
}  // namespace nanfsmc
