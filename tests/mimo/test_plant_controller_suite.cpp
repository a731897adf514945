// SPDX-License-Identifier: BSD-3-Clause
// One generic suite (gtest TYPED_TEST) over every plant and controller pairing:
//   CoupledTank x {NANFSMC, ANSMC, PID}, QuadrupleTank P-/P+ x {MIMO NANFSMC, MIMO ANSMC,
//   decentralized PID}, DcMotorArm x {NANFSMC, ANSMC, PID}, in double and (at least once per
//   controller type) float. Checks: finite state, commands finite and within the limits, no
//   allocation in `step`, and each reference reached: mean |e| over the last quarter of every
//   segment between events (reference steps, disturbances) below the case's band.
// The scenarios are shortened versions of the presets' benchmarks (a few seconds in total).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "alloc_counter.hpp"
#include "nanfsmc/core/mimo_controller.hpp"
#include "nanfsmc/plants/coupled_tank.hpp"
#include "nanfsmc/plants/dc_motor_arm.hpp"
#include "nanfsmc/plants/quadruple_tank.hpp"
#include "nanfsmc/presets/dc_motor_arm.hpp"
#include "nanfsmc/presets/paper_benchmarks.hpp"
#include "nanfsmc/presets/quadruple_tank.hpp"
#include "nanfsmc/sim/closed_loop.hpp"
#include "nanfsmc/sim/gaussian_noise.hpp"
#include "nanfsmc/sim/rk4.hpp"

using namespace nanfsmc;

namespace {
struct NanfTag { static constexpr const char* name = "NANFSMC"; };
struct AnsTag { static constexpr const char* name = "ANSMC"; };
struct PidTag { static constexpr const char* name = "PID"; };
template <typename S> const char* scalar_name() { return std::is_same_v<S, float> ? "float" : "double"; }
template <typename Tag, typename N, typename A, typename P>
using pick_t = std::conditional_t<std::is_same_v<Tag, NanfTag>, N, std::conditional_t<std::is_same_v<Tag, AnsTag>, A, P>>;

// ---- coupled tank (paper preset), 10 -> 15 cm
template <typename S, typename Tag>
struct CtsCase {
  using Scalar = S;
  using Plant = CoupledTank<S>;
  using Controller = pick_t<Tag, paper::NanfsmcController<S>, paper::AnsmcController<S>, Pid<S>>;
  static Plant plant() { return Plant(paper::coupled_tank<S>()); }
  static typename Controller::Params params() {
    if constexpr (std::is_same_v<Tag, NanfTag>) return paper::nanfsmc<S>();
    else if constexpr (std::is_same_v<Tag, AnsTag>) return paper::ansmc<S>();
    else return paper::pid<S>(1);
  }
  static Scenario<S> scenario() {
    Scenario<S> s;
    s.duration_s = S(500);
    s.reference = {ReferenceProfile<S>{{{S(0), S(10)}, {S(250), S(15)}}}};
    return s;
  }
  static RigConfig<S> rig() { return paper::rig<S>(S(0.5), S(0.05), 11); }
  static constexpr double band = 0.3;  // [cm]
  static std::string name() { return std::string("CoupledTank_") + Tag::name + "_" + scalar_name<S>(); }
};

// ---- quadruple tank, P- (RGA/diagonal pairing): the QTS benchmark at 1/4 time scale;
//      P+ (swapped pairing): its slower loops get a two-level test 10/11 cm, y1 -> 12 cm at 750 s
template <typename S, QtsSetting Setting, typename Tag>
struct QtsCase {
  using Scalar = S;
  using Plant = QuadrupleTank<S>;
  using Controller = pick_t<Tag, qts::NanfsmcController<S>, qts::AnsmcController<S>, qts::PidController<S>>;
  static Plant plant() { return Plant(quadruple_tank_params<S>(Setting)); }
  static typename Controller::Params params() {
    if constexpr (std::is_same_v<Tag, NanfTag>) return qts::nanfsmc<S>(Setting);
    else if constexpr (std::is_same_v<Tag, AnsTag>) return qts::ansmc<S>(Setting);
    else return qts::pid<S>(Setting);
  }
  static Scenario<S> scenario() {
    if (Setting == QtsSetting::minimum_phase) return qts::benchmark<S>(S(0.25));
    Scenario<S> s;
    s.duration_s = S(1500);
    s.reference = {ReferenceProfile<S>{{{S(0), S(10)}, {S(750), S(12)}}}, ReferenceProfile<S>{{{S(0), S(11)}}}};
    return s;
  }
  static RigConfig<S> rig() { return qts::rig<S>(11); }
  static constexpr double band = 0.3;  // [cm]
  static std::string name() {
    return std::string("QuadrupleTank_") + (Setting == QtsSetting::minimum_phase ? "Pminus_" : "Pplus_") + Tag::name + "_" +
           scalar_name<S>();
  }
};

// ---- DC-motor arm (outside the tank family), the arm benchmark
template <typename S, typename Tag>
struct MotorCase {
  using Scalar = S;
  using Plant = DcMotorArm<S>;
  using Controller = pick_t<Tag, dc_motor_arm::NanfsmcController<S>, dc_motor_arm::AnsmcController<S>, Pid<S>>;
  static Plant plant() { return Plant(dc_motor_arm::plant<S>()); }
  static typename Controller::Params params() {
    if constexpr (std::is_same_v<Tag, NanfTag>) return dc_motor_arm::nanfsmc<S>();
    else if constexpr (std::is_same_v<Tag, AnsTag>) return dc_motor_arm::ansmc<S>();
    else return dc_motor_arm::pid<S>();
  }
  static Scenario<S> scenario() { return dc_motor_arm::benchmark<S>(); }
  static RigConfig<S> rig() { return dc_motor_arm::rig<S>(11); }
  static constexpr double band = 1.0;  // [deg]
  static std::string name() { return std::string("DcMotorArm_") + Tag::name + "_" + scalar_name<S>(); }
};

template <typename C>
constexpr bool is_mimo_v = detail::is_mimo<C>::value;

/// One controller step on plant-sized vectors, SISO or MIMO; returns the command.
template <typename Controller, typename Output, typename Scalar>
Output step_any(Controller& c, const Output& yd, const Output& y, Scalar dt_s, Status& st) {
  if constexpr (is_mimo_v<Controller>) {
    const auto r = c.step(yd, y, dt_s);
    st = r.status;
    return r.command;
  } else {
    const auto r = c.step(yd(0), y(0), dt_s);
    st = r.status;
    return Output::Constant(r.command);
  }
}
}  // namespace

template <typename Case>
class PlantControllerSuite : public ::testing::Test {};

using Cases = ::testing::Types<
    CtsCase<double, NanfTag>, CtsCase<double, AnsTag>, CtsCase<double, PidTag>,
    CtsCase<float, NanfTag>, CtsCase<float, AnsTag>, CtsCase<float, PidTag>,
    QtsCase<double, QtsSetting::minimum_phase, NanfTag>, QtsCase<double, QtsSetting::minimum_phase, AnsTag>,
    QtsCase<double, QtsSetting::minimum_phase, PidTag>,
    QtsCase<float, QtsSetting::minimum_phase, NanfTag>, QtsCase<float, QtsSetting::minimum_phase, AnsTag>,
    QtsCase<float, QtsSetting::minimum_phase, PidTag>,
    QtsCase<double, QtsSetting::nonminimum_phase, NanfTag>, QtsCase<double, QtsSetting::nonminimum_phase, AnsTag>,
    QtsCase<double, QtsSetting::nonminimum_phase, PidTag>,
    MotorCase<double, NanfTag>, MotorCase<double, AnsTag>, MotorCase<double, PidTag>,
    MotorCase<float, NanfTag>, MotorCase<float, PidTag>>;

struct CaseNames {
  template <typename T>
  static std::string GetName(int) { return T::name(); }
};
TYPED_TEST_SUITE(PlantControllerSuite, Cases, CaseNames);

// Manual loop (plant, noise, ZOH integration; no delay line): every `step` is inside a no-allocation
// scope; the state stays finite and physical, the command finite and within the pump limits.
TYPED_TEST(PlantControllerSuite, StepIsAllocationFreeFiniteAndWithinLimits) {
  using C = TypeParam;
  using S = typename C::Scalar;
  using Output = typename C::Plant::Output;
  const auto plant = C::plant();
  typename C::Controller controller(C::params());
  const auto sc = C::scenario();
  const auto rig = C::rig();
  GaussianNoise noise(rig.seed);
  typename C::Plant::State x = C::Plant::State::Zero();
  const long n = long(std::floor(sc.duration_s / rig.Ts_s * S(0.3)));  // the first 30 %: start-up, saturation
  long allocations = 0, out_of_limits = 0, non_finite_u = 0, faults = 0, non_finite_x = 0;
  for (long k = 0; k < n; ++k) {
    const S t = S(k) * rig.Ts_s;
    Output yd, y = plant.output(x);
    for (int c = 0; c < C::Plant::output_dim; ++c) {
      yd(c) = sc.reference[std::size_t(c)].at(t);
      y(c) += S(noise(double(rig.noise_std)));
    }
    Status st;
    Output u;
    {
      alloc_counter::NoAllocScope guard;
      u = step_any(controller, yd, y, rig.Ts_s, st);
      allocations += guard.release();
    }
    if (!u.allFinite()) ++non_finite_u;
    if ((u.array() < rig.u_min).any() || (u.array() > rig.u_max).any()) ++out_of_limits;
    if (is_fault(st)) ++faults;
    x = integrate_zoh(plant, x, typename C::Plant::Input(u), rig.Ts_s, rig.substeps);
    if (!x.allFinite()) ++non_finite_x;
  }
  EXPECT_GT(n, 1000);
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(non_finite_u, 0);
  EXPECT_EQ(out_of_limits, 0);
  EXPECT_EQ(faults, 0);
  EXPECT_EQ(non_finite_x, 0);
}

// Full shortened scenario through run_closed_loop (delay, noise, disturbances): finite trace,
// commands within limits, every reference segment reached within the band.
TYPED_TEST(PlantControllerSuite, RunClosedLoopReachesReferences) {
  using C = TypeParam;
  const auto plant = C::plant();
  typename C::Controller controller(C::params());
  const auto sc = C::scenario();
  const auto rig = C::rig();
  const auto tr = run_closed_loop(plant, controller, sc, rig);
  ASSERT_GT(tr.size(), 100u);
  const int ny = tr.channels;
  for (auto v : tr.output_true) ASSERT_TRUE(std::isfinite(double(v)));
  for (auto v : tr.command) {
    ASSERT_TRUE(std::isfinite(double(v)));
    ASSERT_GE(v, rig.u_min);
    ASSERT_LE(v, rig.u_max);
  }
  // events: reference steps of every channel, disturbances, the end
  std::vector<double> ev{0.0, double(sc.duration_s)};
  for (const auto& r : sc.reference)
    for (const auto& s : r.steps) ev.push_back(double(s.t_s));
  for (const auto& d : sc.disturbances) ev.push_back(double(d.t_s));
  std::sort(ev.begin(), ev.end());
  ev.erase(std::unique(ev.begin(), ev.end()), ev.end());
  for (std::size_t i = 0; i + 1 < ev.size(); ++i) {
    const double a = ev[i] + 0.75 * (ev[i + 1] - ev[i]), b = ev[i + 1];
    for (int c = 0; c < ny; ++c) {
      double sum = 0;
      int m = 0;
      for (std::size_t k = 0; k < tr.size(); ++k)
        if (double(tr.t_s[k]) >= a && double(tr.t_s[k]) < b) {
          sum += std::fabs(double(tr.at(tr.reference, k, c)) - double(tr.at(tr.output_true, k, c)));
          ++m;
        }
      ASSERT_GT(m, 0);
      EXPECT_LT(sum / m, C::band) << "channel " << c << ", segment [" << ev[i] << ", " << b << ") s";
    }
  }
}
