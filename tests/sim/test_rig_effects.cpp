// SPDX-License-Identifier: BSD-3-Clause
// Rig effects beyond delay and white noise: sensor low-pass, coloured and scaled noise, ADC
// quantization, pump dead zone and lag (sim/sensor.hpp, sim/actuator.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "nanfsmc/simulation.hpp"
#include "rig_fixtures.hpp"

using namespace nanfsmc;

namespace {
using test::ConstantCommand;
using test::flat;
using V1 = Eigen::Matrix<double, 1, 1>;
V1 v1(double x) { return V1::Constant(x); }
double lag1_autocorrelation(const std::vector<double>& x) {
  double m = 0;
  for (double v : x) m += v;
  m /= double(x.size());
  double c0 = 0, c1 = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    c0 += (x[k] - m) * (x[k] - m);
    if (k > 0) c1 += (x[k] - m) * (x[k - 1] - m);
  }
  return c1 / c0;
}
double stdev(const std::vector<double>& x) {
  double m = 0, q = 0;
  for (double v : x) m += v;
  m /= double(x.size());
  for (double v : x) q += (v - m) * (v - m);
  return std::sqrt(q / double(x.size() - 1));
}
}  // namespace

TEST(RigEffects, AllOffIsThePlainRigBitForBit) {
  // The default sensor draws the same deviates in the same order as delay + white noise did.
  auto rig = paper::rig<double>(0.0, 0.3, 5);
  SensorModel<V1> s(rig, v1(0));
  GaussianNoise g(5);
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(s.measure(v1(2.0), v1(2.0), 1.0)(0), 2.0 + g(0.3));
  ActuatorModel<V1> a(rig, 1);
  for (double u : {0.0, 0.3, 4.2, 12.0}) ASSERT_EQ(a.apply(v1(u))(0), u);
}

TEST(RigEffects, SensorLowPassIsAFirstOrderLag) {
  auto rig = paper::rig<double>();
  rig.sensor_tau_s = 0.5;
  SensorModel<V1> s(rig, v1(0));
  double y = 0;
  for (int k = 0; k < 50; ++k) y = s.measure(v1(1.0), v1(1.0), 0)(0);  // 0.5 s = one time constant
  EXPECT_NEAR(y, 1 - std::exp(-1.0), 1e-12);
}

TEST(RigEffects, ColouredNoiseKeepsItsStdAndIsCorrelatedAtItsTimeConstant) {
  auto rig = paper::rig<double>(0.0, 0.4, 11);
  rig.noise_tau_s = 0.2;
  SensorModel<V1> s(rig, v1(0));
  std::vector<double> n;
  for (int k = 0; k < 400000; ++k) n.push_back(s.measure(v1(0), v1(0), 0)(0));
  EXPECT_NEAR(stdev(n), 0.4, 0.02);
  EXPECT_NEAR(lag1_autocorrelation(n), std::exp(-0.01 / 0.2), 0.005);
  rig.noise_tau_s = 0;  // white: no correlation
  SensorModel<V1> w(rig, v1(0));
  n.clear();
  for (int k = 0; k < 100000; ++k) n.push_back(w.measure(v1(0), v1(0), 0)(0));
  EXPECT_NEAR(lag1_autocorrelation(n), 0.0, 0.01);
}

TEST(RigEffects, NoiseFollowsTheLevelAndTheFlowWhenAsked) {
  auto rig = paper::rig<double>(0.0, 0.1, 2);
  rig.noise_per_output = 0.01;
  rig.noise_per_command = 0.05;
  SensorModel<V1> s(rig, v1(0));
  std::vector<double> n;
  for (int k = 0; k < 100000; ++k) n.push_back(s.measure(v1(20), v1(20), 4.0)(0) - 20);
  EXPECT_NEAR(stdev(n), 0.1 + 0.01 * 20 + 0.05 * 4.0, 0.01);
}

TEST(RigEffects, QuantizationRoundsToTheAdcStep) {
  auto rig = paper::rig<double>();
  rig.quantization = 0.25;
  SensorModel<V1> s(rig, v1(0));
  EXPECT_DOUBLE_EQ(s.measure(v1(10.13), v1(10.13), 0)(0), 10.25);
  EXPECT_DOUBLE_EQ(s.measure(v1(10.12), v1(10.12), 0)(0), 10.0);
}

TEST(RigEffects, PumpDeadZoneAndLag) {
  auto rig = paper::rig<double>();
  rig.pump_dead_zone = 0.8;
  ActuatorModel<V1> dz(rig, 1);
  EXPECT_EQ(dz.apply(v1(0.5))(0), 0.0);
  EXPECT_DOUBLE_EQ(dz.apply(v1(3.0))(0), 2.2);
  rig.pump_dead_zone = 0;
  rig.pump_tau_s = 1.0;
  ActuatorModel<V1> lag(rig, 1);
  double p = 0;
  for (int k = 0; k < 100; ++k) p = lag.apply(v1(3.0))(0);
  EXPECT_NEAR(p, 3.0 * (1 - std::exp(-1.0)), 1e-12);

  // In the loop: a lagged pump fills the tank more slowly; a dead zone lowers the steady level.
  CoupledTank<double> plant;
  ConstantCommand c{3.0};
  auto base = paper::rig<double>();
  const auto t0 = run_closed_loop(plant, c, flat(300), base);
  auto lagged = base;
  lagged.pump_tau_s = 5.0;
  const auto t1 = run_closed_loop(plant, c, flat(300), lagged);
  EXPECT_LT(t1.output_true[2000], t0.output_true[2000]);
  EXPECT_NEAR(t1.output_true.back(), t0.output_true.back(), 0.05 * t0.output_true.back());
  EXPECT_EQ(t1.command, t0.command);  // the trace keeps the command, not the pump's output
  auto dead = base;
  dead.pump_dead_zone = 0.5;
  const auto t2 = run_closed_loop(plant, c, flat(300), dead);
  EXPECT_LT(t2.output_true.back(), t0.output_true.back());
}

TEST(RigEffects, NegativeOrNonFiniteEffectsAreConfigurationErrorsNamingTheField) {
  for (const char* name : {"sensor_tau_s", "noise_tau_s", "noise_per_output", "noise_per_command", "quantization",
                           "pump_tau_s", "pump_dead_zone"}) {
    auto rig = paper::rig<double>();
    const std::string n = name;
    double& f = n == "sensor_tau_s" ? rig.sensor_tau_s
                : n == "noise_tau_s" ? rig.noise_tau_s
                : n == "noise_per_output" ? rig.noise_per_output
                : n == "noise_per_command" ? rig.noise_per_command
                : n == "quantization" ? rig.quantization
                : n == "pump_tau_s" ? rig.pump_tau_s
                                    : rig.pump_dead_zone;
    f = -0.1;
    const auto e = RigConfig<double>::validate(rig);
    ASSERT_FALSE(e.ok()) << name;
    EXPECT_NE(e.message().find(name), std::string::npos) << e.message();
    f = std::nan("");
    EXPECT_FALSE(RigConfig<double>::validate(rig).ok()) << name;
  }
}

TEST(RigEffects, FloatRigCompiles) {
  auto rig = paper::rig<float>(0.2f, 0.1f, 3);
  rig.noise_tau_s = 0.1f;
  rig.sensor_tau_s = 0.1f;
  rig.quantization = 0.01f;
  rig.pump_tau_s = 0.5f;
  rig.pump_dead_zone = 0.2f;
  CoupledTank<float> plant;
  struct C {
    StepResult<float> step(float, float, float) { return {3.0f, Status::ok}; }
  } c;
  const auto tr = run_closed_loop(plant, c, Scenario<float>{"f", 1.0f, {{{{0.0f, 10.0f}}}}, {}, {}}, rig);
  EXPECT_EQ(tr.size(), 100u);
}
