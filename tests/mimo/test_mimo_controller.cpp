// SPDX-License-Identifier: BSD-3-Clause
// MimoController: built from the SISO channel classes (equal outputs), pairing, cross inputs,
// fault handling (NaN -> fault status, state untouched, finite held command), validation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "nanfsmc/core/mimo_controller.hpp"
#include "nanfsmc/plants/quadruple_tank.hpp"
#include "nanfsmc/presets/paper.hpp"
#include "nanfsmc/presets/quadruple_tank.hpp"
#include "nanfsmc/sim/closed_loop.hpp"
#include "nanfsmc/sim/gaussian_noise.hpp"

using namespace nanfsmc;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Nan1 = MimoNanfsmc<double, 1>;
using Nan2 = MimoNanfsmc<double, 2>;
using Nan2x = MimoNanfsmc<double, 2, 15, 16, 3>;  // each channel also sees the other's e_bar
using Pid2 = DecentralizedPid<double, 2>;

/// The 3-input channel of the QTS cross preset, with a 15-neuron 5 x 3 x 1 grid (third input at 0).
Nanfsmc<double, 15, 16, 3>::Params nanfsmc3() {
  using Ch = Nanfsmc<double, 15, 16, 3>;
  Ch::Rbf::Params rbf;
  throw_if_error(Ch::Rbf::grid_centres(
      {std::vector<double>{-1, -0.5, 0, 0.5, 1}, std::vector<double>{-0.1, 0, 0.1}, std::vector<double>{0}}, rbf.centres));
  rbf.set_equal_width(std::sqrt(0.35));
  return Ch::with_network<15, 2>(paper::nanfsmc<double>(), rbf);
}
}  // namespace

TEST(MimoController, OneChannelIsTheSisoController) {
  Nan1::Params mp;
  mp.channel[0] = paper::nanfsmc<double>();
  Nan1 mimo(mp);
  paper::NanfsmcController<double> siso(paper::nanfsmc<double>());
  GaussianNoise rng(7);
  for (int k = 0; k < 3000; ++k) {
    const double yd = 10 + 5 * (k > 1500), y = 8 + rng(0.5) + 0.002 * k;
    const auto rm = mimo.step(Nan1::Vector::Constant(yd), Nan1::Vector::Constant(y), 0.01);
    const auto rs = siso.step(yd, y, 0.01);
    ASSERT_EQ(rm.command(0), rs.command) << k;  // bitwise: the channel is the SISO class
    ASSERT_EQ(rm.status, rs.status);
  }
  EXPECT_EQ(mimo.weights(0), siso.weights());
  EXPECT_EQ(mimo.diagnostics(0).S, siso.diagnostics().S);
}

// The channels are stepped unrolled at compile time (not in a loop): four channels with their own
// parameters and a permuted pairing are four SISO controllers, bit for bit; a step rejected for one
// channel's NaN leaves all four as their twins that never saw that sample.
TEST(MimoController, FourChannelsAreFourSisoControllersBitwise) {
  using Nan4 = MimoNanfsmc<double, 4>;
  Nan4::Params p;
  for (int c = 0; c < 4; ++c) {
    p.channel[std::size_t(c)] = paper::nanfsmc<double>();
    p.channel[std::size_t(c)].surface.k_e2 = 1.0 / (20.0 + 5.0 * c);
    p.channel[std::size_t(c)].smc.gamma *= 1.0 + 0.25 * c;
  }
  p.pairing = {2, 0, 3, 1};
  Nan4 mimo(p);
  std::vector<paper::NanfsmcController<double>> siso;
  for (int c = 0; c < 4; ++c) siso.emplace_back(p.channel[std::size_t(c)]);
  GaussianNoise rng(11);
  int rejected = 0;
  for (int k = 0; k < 2500; ++k) {
    Nan4::Vector yd, y;
    for (int c = 0; c < 4; ++c) {
      yd(c) = 10 + 2 * c + 4 * (k > 1300);
      y(c) = 6 + c + rng(0.4) + 0.002 * k;
    }
    const bool bad = k % 397 == 200;  // now and then a NaN on channel 3
    if (bad) y(3) = kNaN;
    const auto r = mimo.step(yd, y, 0.01);
    if (bad) {
      ++rejected;
      ASSERT_FALSE(r.ok()) << k;
      ASSERT_TRUE(has(r.channel_status[3], Status::measurement_invalid)) << k;
      for (int c = 0; c < 3; ++c) ASSERT_FALSE(is_fault(r.channel_status[std::size_t(c)])) << k;
      for (int c = 0; c < 4; ++c) ASSERT_EQ(r.command(p.pairing[std::size_t(c)]), siso[std::size_t(c)].last_command()) << k;
      continue;
    }
    Status st = Status::ok;
    for (int c = 0; c < 4; ++c) {
      const auto rs = siso[std::size_t(c)].step(yd(c), y(c), 0.01);
      ASSERT_EQ(r.command(p.pairing[std::size_t(c)]), rs.command) << k << " channel " << c;  // bitwise
      ASSERT_EQ(r.channel_status[std::size_t(c)], rs.status) << k << " channel " << c;
      st |= rs.status;
    }
    ASSERT_EQ(r.status, st) << k;
  }
  EXPECT_GT(rejected, 0);
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(mimo.weights(c), siso[std::size_t(c)].weights()) << c;
    EXPECT_EQ(mimo.diagnostics(c).S, siso[std::size_t(c)].diagnostics().S) << c;
    EXPECT_EQ(mimo.channel(c).elapsed_s(), siso[std::size_t(c)].elapsed_s()) << c;
  }
}

TEST(MimoController, PairingRoutesChannelsToInputs) {
  Pid2::Params p;
  p.channel[0] = paper::pid<double>(1);
  p.channel[1] = paper::pid<double>(2);
  p.pairing = {1, 0};  // y1 -> pump 2, y2 -> pump 1
  Pid2 mimo(p);
  Pid<double> a(paper::pid<double>(1)), b(paper::pid<double>(2));
  for (int k = 0; k < 500; ++k) {
    const Pid2::Vector yd(10, 12), y(3 + 0.01 * k, 4 + 0.02 * k);
    const auto r = mimo.step(yd, y, 0.01);
    EXPECT_EQ(r.command(1), a.step(yd(0), y(0), 0.01).command);
    EXPECT_EQ(r.command(0), b.step(yd(1), y(1), 0.01).command);
  }
}

TEST(MimoController, CrossInputIsTheOtherChannelsNormalizedError) {
  Nan2x::Params p;
  p.channel[0] = p.channel[1] = nanfsmc3();
  p.channel[1].surface.k_e2 = 1.0 / 20.0;  // channel 0's extra input is scaled by channel 1's k_e2
  Nan2x mimo(p);
  Nanfsmc<double, 15, 16, 3> siso0(p.channel[0]), siso1(p.channel[1]);
  GaussianNoise rng(3);
  for (int k = 0; k < 2000; ++k) {
    const Nan2x::Vector yd(10, 14), y(6 + rng(0.3), 9 + rng(0.3));
    const auto r = mimo.step(yd, y, 0.01);
    const double eb0 = p.channel[0].surface.k_e2 * (yd(0) - y(0)), eb1 = p.channel[1].surface.k_e2 * (yd(1) - y(1));
    const auto r0 = siso0.step(yd(0), y(0), 0.01, Nanfsmc<double, 15, 16, 3>::Extra::Constant(eb1));
    const auto r1 = siso1.step(yd(1), y(1), 0.01, Nanfsmc<double, 15, 16, 3>::Extra::Constant(eb0));
    ASSERT_DOUBLE_EQ(r.command(0), r0.command) << k;
    ASSERT_DOUBLE_EQ(r.command(1), r1.command) << k;
  }
  // and the cross input matters: a different partner error gives a different command
  Nan2x other(p);
  const auto ra = Nan2x(p).step(Nan2x::Vector(10, 14), Nan2x::Vector(6, 9), 0.01);
  const auto rb = other.step(Nan2x::Vector(10, 14), Nan2x::Vector(6, 1), 0.01);
  EXPECT_NE(ra.command(0), rb.command(0));
}

// With cross inputs, a non-finite sample of one channel is flagged on that channel alone: it is
// screened before any channel sees it as its partner's error.
TEST(MimoController, NonFiniteSampleIsFlaggedOnItsOwnChannelWithCrossInputs) {
  Nan2x::Params p;
  p.channel[0] = p.channel[1] = nanfsmc3();
  Nan2x mimo(p);
  const Nan2x::Vector yd(10, 14), y(6, 9);
  ASSERT_TRUE(mimo.step(yd, y, 0.01).ok());
  const double inf = std::numeric_limits<double>::infinity();
  for (const double bad : {kNaN, inf, -inf}) {
    auto r = mimo.step(Nan2x::Vector(bad, 14), y, 0.01);
    EXPECT_TRUE(has(r.channel_status[0], Status::reference_invalid)) << bad;
    EXPECT_EQ(r.channel_status[1] & kFaultMask, Status::ok) << bad;
    r = mimo.step(yd, Nan2x::Vector(6, bad), 0.01);
    EXPECT_TRUE(has(r.channel_status[1], Status::measurement_invalid)) << bad;
    EXPECT_EQ(r.channel_status[0] & kFaultMask, Status::ok) << bad;
    EXPECT_FALSE(r.ok());
  }
  EXPECT_TRUE(mimo.step(yd, y, 0.01).ok());
}

TEST(MimoController, NanSampleFaultsAndLeavesStateUntouched) {
  const auto p = qts::nanfsmc<double>(QtsSetting::minimum_phase);
  Nan2 a(p), b(p);
  for (int k = 0; k < 1500; ++k) {  // past the start-up, with some state
    const Nan2::Vector yd(10, 11), y(5 + 0.003 * k, 6 + 0.002 * k);
    a.step(yd, y, 0.01);
    b.step(yd, y, 0.01);
  }
  const auto u_before = a.last_command();
  const auto w0 = a.weights(0), w1 = a.weights(1);
  const Nan2::Vector yd(10, 11), y(9, 9.5);
  auto r = a.step(yd, Nan2::Vector(9, kNaN), 0.01);
  EXPECT_TRUE(has(r.status, Status::measurement_invalid));
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.command.allFinite());
  EXPECT_EQ(r.command, u_before);
  EXPECT_TRUE(has(r.channel_status[1], Status::measurement_invalid));  // the whole step is rejected ...
  EXPECT_FALSE(has(r.channel_status[0], Status::measurement_invalid));  // ... but only y2's channel is flagged
  EXPECT_EQ(a.last_command(), u_before);
  EXPECT_TRUE(has(a.diagnostics(1).status, Status::measurement_invalid));
  r = a.step(Nan2::Vector(kNaN, 11), y, 0.01);
  EXPECT_TRUE(has(r.status, Status::reference_invalid));
  EXPECT_TRUE(has(r.channel_status[0], Status::reference_invalid));  // only y1's channel, no fault from it on the other
  EXPECT_EQ(r.channel_status[1] & kFaultMask, Status::ok);
  r = a.step(yd, Nan2::Vector(std::numeric_limits<double>::infinity(), 9.5), 0.01);
  EXPECT_TRUE(has(r.channel_status[0], Status::measurement_invalid));
  EXPECT_EQ(r.channel_status[1] & kFaultMask, Status::ok);
  r = a.step(yd, y, kNaN);
  EXPECT_TRUE(has(r.channel_status[0], Status::dt_invalid));
  EXPECT_TRUE(has(r.channel_status[1], Status::dt_invalid));
  r = a.step(yd, y, 0.0);
  EXPECT_TRUE(has(r.status, Status::dt_invalid));
  r = a.step(yd, y, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(has(r.status, Status::dt_invalid));
  EXPECT_EQ(a.weights(0), w0);
  EXPECT_EQ(a.weights(1), w1);
  EXPECT_EQ(a.last_command(), u_before);
  for (int k = 0; k < 200; ++k) {  // identical to the twin that never saw the faults
    const auto ra = a.step(yd, y, 0.01), rb = b.step(yd, y, 0.01);
    ASSERT_EQ(ra.command, rb.command);
    ASSERT_TRUE(ra.ok());
  }
}

TEST(MimoController, PidNanHoldsCommand) {
  Pid2 c(qts::pid<double>(QtsSetting::nonminimum_phase));
  const auto r1 = c.step(Pid2::Vector(10, 10), Pid2::Vector(2, 3), 0.01);
  const auto r2 = c.step(Pid2::Vector(10, 10), Pid2::Vector(kNaN, 3), 0.01);
  EXPECT_TRUE(has(r2.status, Status::measurement_invalid));
  EXPECT_EQ(r2.command, r1.command);
}

TEST(MimoController, ValidationNamesTheParameter) {
  auto p = qts::nanfsmc<double>(QtsSetting::minimum_phase);
  p.pairing = {0, 0};
  auto e = Nan2::validate(p);
  ASSERT_FALSE(e.ok());
  EXPECT_STREQ(e.parameter, "pairing");
  EXPECT_EQ(e.index, 1);
  p.pairing = {0, 2};
  EXPECT_STREQ(Nan2::validate(p).parameter, "pairing");
  p = qts::nanfsmc<double>(QtsSetting::minimum_phase);
  p.channel[1].surface.k1 = -1;
  EXPECT_STREQ(Nan2::validate(p).parameter, "k1");
  EXPECT_EQ(Nan2::validate(p).channel, 1);
  EXPECT_NE(Nan2::validate(p).message().find("channel[1].k1 = -1"), std::string::npos) << Nan2::validate(p).message();
  EXPECT_THROW(Nan2{p}, std::invalid_argument);
  Nan2 c;  // unconfigured placeholder; configure leaves it unchanged on error
  EXPECT_FALSE(c.configure(p).ok());
  Nan2x::Params px;
  px.channel[0] = px.channel[1] = nanfsmc3();
  px.cross[0][0] = 5;
  EXPECT_STREQ(Nan2x::validate(px).parameter, "cross");
  px.cross[0][0] = 1;
  EXPECT_TRUE(Nan2x::validate(px).ok());
}

TEST(MimoController, RunsInClosedLoopAndRecordsChannels) {
  const QuadrupleTank<double> plant(quadruple_tank_minimum_phase<double>());
  Nan2 c(qts::nanfsmc<double>(QtsSetting::minimum_phase));
  auto sc = qts::benchmark<double>(0.05);
  auto rig = qts::rig<double>(1);
  const auto tr = run_closed_loop(plant, c, sc, rig);
  EXPECT_EQ(tr.channels, 2);
  EXPECT_EQ(tr.inputs, 2);
  EXPECT_EQ(tr.weights, 15);
  EXPECT_EQ(tr.w.size(), tr.size() * 2 * 15);
  EXPECT_EQ(tr.delta_bar.size(), tr.size() * 2);
  Pid2 pid(qts::pid<double>(QtsSetting::minimum_phase));
  const auto tp = run_closed_loop(plant, pid, sc, rig);
  EXPECT_EQ(tp.weights, 0);
}
