// SPDX-License-Identifier: BSD-3-Clause
// Plausibility guards, hold time-out and the not_configured status (core/step_guard.hpp), for
// NANFSMC and PID in float and double, and their effect in closed loop on the calibrated rig.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "nanfsmc/presets/robust.hpp"
#include "../sim/soak_loop.hpp"

using namespace nanfsmc;

template <typename C>
class Guards : public ::testing::Test {
 public:
  using Controller = C;
  using T = typename C::Scalar;
  static typename C::Params params() {
    if constexpr (std::is_same_v<C, Pid<T>>) return robust::pid<T>();
    else return robust::nanfsmc<T>();
  }
  static typename C::Params faithful() {
    if constexpr (std::is_same_v<C, Pid<T>>) return paper::pid<T>();
    else return paper::nanfsmc<T>();
  }
};
using Controllers = ::testing::Types<paper::NanfsmcController<float>, paper::NanfsmcController<double>, Pid<float>, Pid<double>>;
TYPED_TEST_SUITE(Guards, Controllers);

TYPED_TEST(Guards, UnconfiguredControllerReturnsNotConfiguredAndTheSafeCommand) {
  using T = typename TestFixture::T;
  typename TestFixture::Controller c;  // default-constructed, never configured
  const auto r = c.step(T(15), T(10), T(0.01));
  EXPECT_TRUE(has(r.status, Status::not_configured));
  EXPECT_TRUE(is_fault(r.status));
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.command, T(0));
  ASSERT_TRUE(c.configure(TestFixture::params()).ok());
  EXPECT_TRUE(c.step(T(15), T(10), T(0.01)).ok());
}

TYPED_TEST(Guards, OutOfRangeOrTooFastMeasurementIsRejectedLikeNaN) {
  using T = typename TestFixture::T;
  typename TestFixture::Controller c(TestFixture::params());
  for (int k = 0; k < 200; ++k) c.step(T(15), T(10), T(0.01));
  const T held = c.last_command();
  for (T spike : {T(16), T(1e6), T(-40), T(35.5)}) {  // 16: within the range, but 6 cm in 10 ms
    const auto r = c.step(T(15), spike, T(0.01));
    EXPECT_TRUE(has(r.status, Status::measurement_implausible)) << spike;
    EXPECT_TRUE(is_fault(r.status));
    EXPECT_EQ(r.command, held);
  }
  // state untouched: the next plausible sample gives the same step as without the spikes
  typename TestFixture::Controller d(TestFixture::params());
  for (int k = 0; k < 200; ++k) d.step(T(15), T(10), T(0.01));
  const auto rc = c.step(T(15), T(10.01), T(0.01));
  const auto rd = d.step(T(15), T(10.01), T(0.01));
  EXPECT_EQ(rc.command, rd.command);
  EXPECT_EQ(rc.status, rd.status);
  // the rate window grows with the time since the last accepted sample: a real jump passes later
  for (int k = 0; k < 3; ++k) c.step(T(15), T(17), T(0.01));
  EXPECT_FALSE(is_fault(c.step(T(15), T(17), T(0.01)).status));
}

TYPED_TEST(Guards, ReferenceOutsideItsRangeIsClampedAndFlagged) {
  using T = typename TestFixture::T;
  typename TestFixture::Controller c(TestFixture::params()), d(TestFixture::params());
  const auto r = c.step(T(80), T(10), T(0.01));
  EXPECT_TRUE(has(r.status, Status::reference_clamped));
  EXPECT_FALSE(is_fault(r.status));
  const auto r28 = d.step(T(28), T(10), T(0.01));
  EXPECT_EQ(r.command, r28.command);
  EXPECT_FALSE(has(r28.status, Status::reference_clamped));
}

TYPED_TEST(Guards, HeldCommandGivesWayToTheSafeCommandAfterTheTimeout) {
  using T = typename TestFixture::T;
  typename TestFixture::Controller c(TestFixture::params());
  for (int k = 0; k < 500; ++k) c.step(T(25), T(5), T(0.01));
  const T held = c.last_command();
  ASSERT_GT(held, T(1));
  const T nan = std::numeric_limits<T>::quiet_NaN();
  int k = 0;
  for (; k < 498; ++k) {  // 4.98 s: still holding
    const auto r = c.step(T(25), nan, T(0.01));
    ASSERT_EQ(r.command, held);
    ASSERT_FALSE(has(r.status, Status::hold_timeout));
  }
  // dt invalid on top: the hold still counts time, with the last valid dt
  StepResult<T> r{};
  for (; k < 510; ++k) {
    r = c.step(T(25), nan, T(-1));
    if (has(r.status, Status::hold_timeout)) break;
  }
  EXPECT_LE(std::abs(k - 499), 1) << "time-out after " << k + 1 << " samples of 10 ms";
  EXPECT_TRUE(has(r.status, Status::hold_timeout));
  EXPECT_TRUE(has(r.status, Status::measurement_invalid));
  EXPECT_EQ(r.command, T(0));
  EXPECT_EQ(c.step(T(25), nan, T(0.01)).command, T(0));
  // a valid sample again: the controller resumes
  const auto back = c.step(T(25), T(5), T(0.01));
  EXPECT_FALSE(is_fault(back.status));
  EXPECT_FALSE(has(back.status, Status::hold_timeout));
  EXPECT_GT(back.command, T(0));
}

TYPED_TEST(Guards, DefaultsKeepThePapersBehaviour) {
  using T = typename TestFixture::T;
  typename TestFixture::Controller c(TestFixture::faithful());
  c.step(T(15), T(10), T(0.01));
  EXPECT_FALSE(is_fault(c.step(T(80), T(1e6), T(0.01)).status));  // no range: accepted as in the paper
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T held = c.last_command();
  for (int k = 0; k < 100000; ++k) c.step(T(15), nan, T(0.01));  // 1000 s: held, never timed out
  EXPECT_EQ(c.step(T(15), nan, T(0.01)).command, held);
}

// screen() accepts the usual sample by one combined test and hands the others to classify(): the
// two must agree on every sample, at the edges of each range, for NaN, infinities and dt at 0 and
// at dt_max_s, primed or not, with the guards off and on.
template <typename T>
void expect_screen_equals_classify() {
  using G = StepGuard<T>;
  constexpr T inf = std::numeric_limits<T>::infinity(), big = std::numeric_limits<T>::max();
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T values[] = {nan, -inf, inf, -big, big, T(-1), T(0), T(-0.0), T(1e-30), T(2), std::nextafter(T(2), T(3)),
                      std::nextafter(T(2), T(1)), T(10), std::nextafter(T(10), T(11)), T(30), T(3600),
                      std::nextafter(T(3600), T(4000))};
  std::vector<typename G::Params> params(4);
  params[1].measurement_min = T(2);
  params[1].measurement_max = T(10);
  params[1].reference_min = T(2);
  params[1].reference_max = T(10);
  params[2] = params[1];
  params[2].measurement_rate_max = T(100);
  params[2].dt_max_s = inf;
  params[3].measurement_max = T(10);
  params[3].reference_min = T(-1);
  params[3].dt_max_s = T(2);
  long checked = 0;
  for (const auto& p : params) {
    ASSERT_TRUE(G::validate(p).ok());
    for (int primed = 0; primed < 2; ++primed) {
      G g;
      if (primed) g.accept(T(2), T(0.01));
      for (T r : values)
        for (T y : values)
          for (T dt : values) {
            const auto a = g.screen(p, r, y, dt), b = g.classify(p, r, y, dt);
            ASSERT_EQ(a.status, b.status) << "r " << r << " y " << y << " dt " << dt;
            ASSERT_TRUE(std::memcmp(&a.reference, &b.reference, sizeof(T)) == 0) << "r " << r << " y " << y << " dt " << dt;
            ++checked;
          }
    }
  }
  EXPECT_EQ(checked, 4L * 2 * 17 * 17 * 17);
}
TEST(GuardsScreen, CombinedTestEqualsTheChecksOneByOneFloat) { expect_screen_equals_classify<float>(); }
TEST(GuardsScreen, CombinedTestEqualsTheChecksOneByOneDouble) { expect_screen_equals_classify<double>(); }

// ---- closed loop on the calibrated rig (double) ------------------------------------------------
namespace {
soak::Schedule hold15(double duration_s) {
  soak::Schedule s;
  s.duration_s = duration_s;
  s.period_s = duration_s;
  s.reference = {{0.0, 15.0}};
  return s;
}
double max_dev_after(const std::vector<double>& a, const std::vector<double>& b, std::size_t from) {
  double m = 0;
  for (std::size_t k = from; k < a.size() && k < b.size(); ++k) m = std::max(m, std::fabs(a[k] - b[k]));
  return m;
}
}  // namespace

TEST(GuardsClosedLoop, OneSensorSpikeCannotUpsetTheLoop) {
  const CoupledTank<double> plant;
  const auto rig = paper::calibrated_rig<double>(3);
  for (double spike : {1e6, 1e300}) {
    std::vector<double> y0, y1, f0, f1;
    auto s = hold15(1200);
    {
      paper::NanfsmcController<double> c(robust::nanfsmc<double>());
      soak::run(c, plant, rig, s, &y0);
      paper::NanfsmcController<double> f(paper::nanfsmc<double>());
      soak::run(f, plant, rig, s, &f0);
    }
    s.spikes = {{400.0, spike}};
    paper::NanfsmcController<double> c(robust::nanfsmc<double>());
    soak::run(c, plant, rig, s, &y1);
    paper::NanfsmcController<double> f(paper::nanfsmc<double>());
    soak::run(f, plant, rig, s, &f1);
    // robust: the spike is rejected, one held sample: the true level stays within 0.05 cm
    EXPECT_LT(max_dev_after(y0, y1, 40000), 0.05) << spike;
    // the faithful preset (no guards) is upset by it: the test can tell the difference
    EXPECT_GT(max_dev_after(f0, f1, 40000), 1.0) << spike;
  }
}

TEST(GuardsClosedLoop, ReferenceBeyondThePlantIsClampedAndTheTankDoesNotDrain) {
  const CoupledTank<double> plant;
  const auto rig = paper::calibrated_rig<double>(1);
  soak::Schedule s;
  s.duration_s = 1200;
  s.period_s = 1200;
  s.reference = {{0.0, 15.0}, {300.0, 80.0}};
  std::vector<double> y;
  paper::NanfsmcController<double> c(robust::nanfsmc<double>());
  soak::run(c, plant, rig, s, &y);
  double lo = 1e9;
  for (std::size_t k = 90000; k < y.size(); ++k) lo = std::min(lo, y[k]);
  EXPECT_GT(lo, 26.0);  // held near the clamped 28 cm reference, not drained
}

TEST(GuardsClosedLoop, StuckSensorDoesNotOverflowTheTank) {
  const CoupledTank<double> plant;
  const auto rig = paper::calibrated_rig<double>(1);
  soak::Schedule s;
  s.duration_s = 900;
  s.period_s = 900;
  s.reference = {{0.0, 10.0}, {300.0, 22.0}};
  s.stuck_sensor = {{302.0, 900.0}};  // stuck right after the step up, pump near its limit
  std::vector<double> y, u;
  paper::NanfsmcController<double> c(robust::nanfsmc<double>());
  soak::run(c, plant, rig, s, &y, &u);
  ASSERT_GT(u[30200], 4.5);  // well above the ~3.6 V that holds 22 cm
  double hi = 0;
  for (double v : y) hi = std::max(hi, v);
  EXPECT_LT(hi, 29.0);
  EXPECT_EQ(u.back(), 0.0);  // safe command after the 5 s time-out
}
