// SPDX-License-Identifier: BSD-3-Clause
// Public entry points refuse what they cannot compute honestly: non-finite or inconsistent inputs
// give an error naming the parameter (or a NaN / a status), never a silently wrong number.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "nanfsmc/metrics/error_indices.hpp"
#include "nanfsmc/metrics/transients.hpp"
#include "nanfsmc/plants/quadruple_tank_linearization.hpp"
#include "nanfsmc/presets/quadruple_tank.hpp"
#include "nanfsmc/simulation.hpp"

using namespace nanfsmc;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

void expect_names(const ConfigError& e, const char* parameter) {
  ASSERT_FALSE(e.ok()) << "expected an error naming " << parameter;
  EXPECT_STREQ(e.parameter, parameter) << e.message();
  EXPECT_EQ(e.message().rfind(std::string("nanfsmc: invalid parameter ") + parameter, 0), 0u) << e.message();
}
/// Runs f, which must throw std::invalid_argument whose text names `parameter`.
template <typename F>
void expect_throw_naming(F&& f, const std::string& parameter) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one naming " << parameter;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("invalid parameter " + parameter), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(EntryChecks, ScenarioRejectsNonFiniteReferenceTimes) {
  for (const double t : {kNaN, kInf, -kInf}) {
    auto s = paper::benchmark1<double>();
    s.reference[0].steps[0].t_s = t;
    expect_names(Scenario<double>::validate(s, 1, 2), "reference.t_s");
    s = paper::benchmark1<double>();
    s.reference[0].steps.back().t_s = t;  // the last step: no later step to compare it with
    expect_names(Scenario<double>::validate(s, 1, 2), "reference.t_s");
  }
  auto s = paper::benchmark1<double>();
  s.reference[0].steps[1].value = kNaN;
  expect_names(Scenario<double>::validate(s, 1, 2), "reference.value");
}

TEST(EntryChecks, RigRejectsADeadZoneWiderThanTheInputRange) {
  auto r = paper::rig<double>();
  r.pump_dead_zone = 100;  // a 0..12 V pump
  expect_names(RigConfig<double>::validate(r), "pump_dead_zone");
  r.pump_dead_zone = 12;
  expect_names(RigConfig<double>::validate(r), "pump_dead_zone");
  r.pump_dead_zone = 0.5;
  EXPECT_TRUE(RigConfig<double>::validate(r).ok());
  r.u_min = -12;  // bidirectional: the reach is 12 on both sides
  r.u_max = 2;
  r.pump_dead_zone = 5;
  EXPECT_TRUE(RigConfig<double>::validate(r).ok());
  r = paper::rig<double>();
  r.quantization = 1e-320;  // 1 / q overflows: every measurement would be inf
  expect_names(RigConfig<double>::validate(r), "quantization");
  // a delay as long as the run: the controller would see only the initial level (and the delay
  // line would be allocated for 10^8 samples)
  r = paper::rig<double>();
  r.delay_s = 1e6;
  expect_throw_naming([&] { (void)validate_run(CoupledTank<double>{}, paper::benchmark1<double>(), r); }, "delay_s");
  r.delay_s = 800;  // 80,000 samples: as long as the run
  expect_throw_naming([&] { (void)validate_run(CoupledTank<double>{}, paper::benchmark1<double>(), r); }, "delay_s");
  r.delay_s = 3;
  EXPECT_EQ(validate_run(CoupledTank<double>{}, paper::benchmark1<double>(), r), 80000);
}

TEST(EntryChecks, PlantsRejectNonFiniteParameters) {
  auto tank = paper::coupled_tank<double>();
  tank.height_cm = kInf;
  expect_names(CoupledTank<double>::validate(tank), "height_cm");
  tank.height_cm = kNaN;
  expect_names(CoupledTank<double>::validate(tank), "height_cm");
  EXPECT_THROW(CoupledTank<double>{tank}, std::invalid_argument);
  auto qt = quadruple_tank_params<double>(QtsSetting::minimum_phase);
  qt.height_cm = kInf;
  expect_names(QuadrupleTank<double>::validate(qt), "height_cm");
  qt = quadruple_tank_params<double>(QtsSetting::minimum_phase);
  qt.gamma1 = kNaN;
  expect_names(QuadrupleTank<double>::validate(qt), "gamma1");
  auto arm = dc_motor_arm::plant<double>();
  arm.J_kgm2 = kInf;
  expect_names(DcMotorArm<double>::validate(arm), "J_kgm2");
}

TEST(EntryChecks, OperatingPointsOfANonFiniteInputAreErrors) {
  const CoupledTank<double> tank;
  expect_throw_naming([&] { (void)tank.equilibrium(kNaN); }, "voltage_V");
  expect_throw_naming([&] { (void)tank.equilibrium(kInf); }, "voltage_V");
  expect_throw_naming([&] { (void)tank.steady_voltage_V(kNaN); }, "level2_cm");
  EXPECT_GT(tank.equilibrium(3.0)(1), 0.0);
  EXPECT_EQ(tank.equilibrium(-1.0)(1), 0.0);  // documented: a negative voltage is taken as 0
  const auto qp = quadruple_tank_params<double>(QtsSetting::minimum_phase);
  expect_throw_naming([&] { (void)quadruple_tank_equilibrium<double>(qp, QuadrupleTank<double>::Input(kNaN, 3.0)); }, "v_V[0]");
  expect_throw_naming([&] { (void)quadruple_tank_operating_point<double>(qp, 10.0, kNaN); }, "h2_cm");
  EXPECT_TRUE(quadruple_tank_operating_point<double>(qp, 10.0, 10.0).feasible);
}

TEST(EntryChecks, PlantDerivativeOfANaNStateIsNaN) {
  const CoupledTank<double> tank;
  const auto d = tank.derivative(CoupledTank<double>::State(kNaN, 5.0), CoupledTank<double>::Input::Constant(3.0));
  EXPECT_TRUE(std::isnan(d(0)) && std::isnan(d(1))) << d.transpose();
  const auto d2 = tank.derivative(CoupledTank<double>::State(0.0, -1.0), CoupledTank<double>::Input::Constant(3.0));
  EXPECT_TRUE(d2.allFinite());  // a negative level is still an empty tank
  const QuadrupleTank<double> qt(quadruple_tank_params<double>(QtsSetting::minimum_phase));
  QuadrupleTank<double>::State x(10, 10, kNaN, 5);
  const auto dq = qt.derivative(x, QuadrupleTank<double>::Input(3, 3));
  EXPECT_TRUE(std::isnan(dq(0)) && std::isnan(dq(2))) << dq.transpose();
}

TEST(EntryChecks, TransientsRejectABadBandAndMismatchedColumns) {
  const std::vector<double> t{0, 1, 2, 3}, r{1, 1, 1, 1}, y{0, 0.5, 1, 1};
  for (const double band : {kNaN, kInf, -1.0, 0.0})
    expect_throw_naming([&] { (void)transients(t, r, y, {0.0}, band); }, "band");
  expect_throw_naming([&] { (void)transients(t, r, y, {kNaN}, 0.5); }, "event_times_s[0]");
  expect_throw_naming([&] { (void)transients(t, r, std::vector<double>{0, 1}, {0.0}, 0.5); }, "output.size");
  expect_throw_naming([&] { (void)transients(t, r, y, {0.0}, 0.5, std::vector<double>{1, 2, 3}); }, "command.size");
  expect_throw_naming([&] { (void)transients(std::vector<double>{0, 2, 1, 3}, r, y, {0.0}, 0.5); }, "t_s[2]");
  EXPECT_EQ(transients(t, r, y, {0.0}, 0.5).size(), 1u);
}

TEST(EntryChecks, ErrorIndicesCheckSizesAndTime) {
  // a 2-channel trace's reference column against a 1-channel time column
  const std::vector<double> t{0, 1, 2}, r2{1, 1, 1, 1, 1, 1}, y{0, 0, 0};
  expect_throw_naming([&] { (void)error_indices(t, r2, y); }, "reference.size");
  expect_throw_naming([&] { (void)error_indices(t, y, r2); }, "output.size");
  const std::vector<double> r{1, 1, 1};
  expect_throw_naming([&] { (void)error_indices(std::vector<double>{2, 1, 0}, r, y); }, "t_s[1]");
  expect_throw_naming([&] { (void)error_indices(std::vector<double>{0, 1, 1}, r, y); }, "t_s[2]");
  expect_throw_naming([&] { (void)error_indices(std::vector<double>{0, kNaN, 2}, r, y); }, "t_s[1]");
  // |e| = 1 held over each of the intervals 0.5 0.5 1 2 3 and the last for 3 s: 10 s in all
  const std::vector<double> tn{0, 0.5, 1, 2, 4, 7}, rn(6, 1.0), yn(6, 0.0);
  const auto m = error_indices(tn, rn, yn);
  EXPECT_DOUBLE_EQ(m.IAE, 10.0);
  EXPECT_DOUBLE_EQ(m.ISE, 10.0);
  EXPECT_DOUBLE_EQ(m.MAE, 1.0);
  EXPECT_DOUBLE_EQ(m.ITAE, 0 * 0.5 + 0.5 * 0.5 + 1 * 1 + 2 * 2 + 4 * 3 + 7 * 3);
  EXPECT_EQ(m.samples, 6u);
  // uniform times (float time columns of a long run included) keep the accumulator's rectangle rule
  std::vector<float> tf, rf, yf;
  for (int k = 0; k < 80000; ++k) {
    tf.push_back(float(k) * 0.01f);
    rf.push_back(10.0f);
    yf.push_back(9.0f + 0.5f * std::sin(float(k) * 0.001f));
  }
  ErrorIndexAccumulator acc(double(tf[1] - tf[0]));
  for (std::size_t k = 0; k < tf.size(); ++k) acc.add(double(tf[k]), double(rf[k]) - double(yf[k]));
  EXPECT_EQ(error_indices(tf, rf, yf).IAE, acc.result().IAE);
}

TEST(EntryChecks, AbsurdDtIsRejectedByEveryController) {
  auto n = paper::NanfsmcController<double>(paper::nanfsmc<double>());
  Pid<double> pid(paper::pid<double>(1));
  for (int k = 0; k < 50; ++k) {
    (void)n.step(10, 5, 0.01);
    (void)pid.step(10, 5, 0.01);
  }
  const auto sn = n.state();
  const auto sp = pid.state();
  for (const double dt : {1e308, 1e6, 3600.5}) {
    const auto r = n.step(10, 5, dt);
    EXPECT_TRUE(has(r.status, Status::dt_invalid)) << dt;
    EXPECT_TRUE(std::isfinite(r.command));
    EXPECT_EQ(n.state().elapsed_s, sn.elapsed_s) << "the start-up clock must not jump";
    EXPECT_EQ(n.state().w, sn.w);
    const auto rp = pid.step(10, 5, dt);
    EXPECT_TRUE(has(rp.status, Status::dt_invalid)) << dt;
    EXPECT_EQ(pid.state().integral, sp.integral);
  }
  EXPECT_FALSE(has(n.step(10, 5, 3600.0).status, Status::dt_invalid));  // the bound itself is allowed
  // a loop slower than an hour raises the bound (up to +inf)
  auto p = paper::pid<double>(1);
  p.guard.dt_max_s = kInf;
  Pid<double> slow(p);
  EXPECT_FALSE(has(slow.step(10, 5, 1e6).status, Status::dt_invalid));
  p.guard.dt_max_s = kNaN;
  expect_names(Pid<double>::validate(p), "dt_max_s");
  p.guard.dt_max_s = 0;
  expect_names(Pid<double>::validate(p), "dt_max_s");
  auto m = qts::nanfsmc<double>(QtsSetting::minimum_phase);
  qts::NanfsmcController<double> mimo(m);
  const auto rm = mimo.step(qts::NanfsmcController<double>::Vector(10, 10), qts::NanfsmcController<double>::Vector(5, 5), 1e308);
  EXPECT_TRUE(has(rm.status, Status::dt_invalid));
  EXPECT_TRUE(has(rm.channel_status[0], Status::dt_invalid) && has(rm.channel_status[1], Status::dt_invalid));
}

TEST(EntryChecks, TheRigsClippingIsVisibleInTheTrace) {
  const CoupledTank<double> plant;
  auto rig = paper::rig<double>();
  Pid<double> pid(paper::pid<double>(1));
  EXPECT_TRUE(rig_limits_mismatch(pid, rig).ok());
  auto tr = run_closed_loop(plant, pid, paper::benchmark1<double>(), rig);
  for (const auto s : tr.status) ASSERT_FALSE(has(Status(s), Status::actuator_clipped));

  rig.u_max = 5;  // below the controller's 12 V
  const auto e = rig_limits_mismatch(pid, rig);
  expect_names(e, "rig.u_max");
  EXPECT_EQ(e.value, 5.0);
  pid = Pid<double>(paper::pid<double>(1));
  tr = run_closed_loop(plant, pid, paper::benchmark1<double>(), rig);
  std::size_t clipped = 0, at_limit = 0;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const bool c = has(Status(tr.status[k]), Status::actuator_clipped);
    clipped += c;
    at_limit += tr.command[k] == 5.0;
    if (c) { EXPECT_EQ(tr.command[k], 5.0) << k; }
    if (tr.command[k] == 5.0) { EXPECT_TRUE(c || has(Status(tr.status[k]), Status::saturated_high)) << k; }
  }
  EXPECT_GT(clipped, 100u);
  EXPECT_GE(at_limit, clipped);

  auto lo = paper::rig<double>();
  lo.u_min = 1;
  expect_names(rig_limits_mismatch(pid, lo), "rig.u_min");
  // MIMO: the channel whose limits the rig cuts is named
  qts::PidController<double> m(qts::pid<double>(QtsSetting::minimum_phase));
  auto qr = qts::rig<double>();
  EXPECT_TRUE(rig_limits_mismatch(m, qr).ok());
  qr.u_max = 8;
  const auto em = rig_limits_mismatch(m, qr);
  EXPECT_STREQ(em.parameter, "rig.u_max");
  EXPECT_EQ(em.channel, 0);
  EXPECT_EQ(em.message().rfind("nanfsmc: invalid parameter channel[0].rig.u_max = 8: ", 0), 0u) << em.message();
}

TEST(EntryChecks, TraceChannelTakesTheWidthFromTheTrace) {
  const QuadrupleTank<double> plant(quadruple_tank_params<double>(QtsSetting::minimum_phase));
  qts::PidController<double> c(qts::pid<double>(QtsSetting::minimum_phase));
  auto sc = qts::benchmark<double>(0.01);
  const auto tr = run_closed_loop(plant, c, sc, qts::rig<double>());
  ASSERT_EQ(tr.channels, 2);
  const auto y0 = tr.channel(tr.output_true, 0), y1 = tr.channel(tr.output_true, 1);
  ASSERT_EQ(y0.size(), tr.size());
  for (std::size_t k = 0; k < tr.size(); ++k) {
    EXPECT_EQ(y0[k], tr.output_true[2 * k]);
    EXPECT_EQ(y1[k], tr.output_true[2 * k + 1]);
    EXPECT_EQ(tr.at(tr.output_true, k, 1), y1[k]);
  }
  EXPECT_NE(y0, y1);
  const auto u1 = tr.channel(tr.command, 1);
  EXPECT_EQ(u1.back(), tr.command.back());
  EXPECT_EQ(tr.channel(tr.t_s, 0), tr.t_s);
  expect_throw_naming([&] { (void)tr.channel(tr.output_true, 2); }, "c");
  expect_throw_naming([&] { (void)tr.channel(tr.t_s, 1); }, "c");
  const std::vector<double> copy = tr.output_true;  // not a column of the trace: its width is unknown
  expect_throw_naming([&] { (void)tr.channel(copy, 0); }, "col");
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#endif
  expect_throw_naming([&] { (void)tr.channel(tr.output_true, 0, 1); }, "width");  // the silent channel-0-twice case
  EXPECT_EQ(tr.channel(tr.output_true, 1, 2), y1);
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
}

namespace {
// A plant with every member but validate.
struct NoValidatePlant : PlantTypes<double, 1, 1, 1> {
  static constexpr const char* output_unit = "m";
  static constexpr const char* input_unit = "N";
  struct Params {};
  State derivative(const State& x, const Input& u) const { return u - x; }
  Output output(const State& x) const { return x; }
  void project(State&) const {}
};
struct WithValidatePlant : NoValidatePlant {
  static ConfigError validate(const Params&) { return {}; }
};
}  // namespace

TEST(EntryChecks, PlantInterfaceRequiresValidate) {
  static_assert(!is_plant_v<NoValidatePlant>, "validate is part of the plant interface");
  static_assert(is_plant_v<WithValidatePlant>);
  static_assert(is_plant_v<CoupledTank<float>> && is_plant_v<QuadrupleTank<double>> && is_plant_v<DcMotorArm<double>>);
  SUCCEED();
}
