// SPDX-License-Identifier: BSD-3-Clause
// Bad configuration gives a clear error naming the parameter and its value.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "nanfsmc/simulation.hpp"

using namespace nanfsmc;

namespace {
void expect_error(const ConfigError& e, const char* parameter, double value) {
  ASSERT_FALSE(e.ok()) << "expected an error for " << parameter;
  EXPECT_STREQ(e.parameter, parameter);
  if (std::isfinite(value)) {
    EXPECT_DOUBLE_EQ(e.value, value);
  }
  const std::string m = e.message();
  EXPECT_NE(m.find(parameter), std::string::npos) << m;
}
}  // namespace

TEST(ConfigErrors, ControllerParameters) {
  using C = paper::NanfsmcController<double>;
  {
    auto p = paper::nanfsmc<double>();
    p.rbf.rho(3) = 0.0;
    const auto e = C::validate(p);
    expect_error(e, "rho", 0.0);
    EXPECT_EQ(e.index, 3);
    EXPECT_NE(e.message().find("rho[3] = 0"), std::string::npos) << e.message();
    try {
      C c(p);
      FAIL() << "no exception";
    } catch (const std::invalid_argument& ex) {
      EXPECT_NE(std::string(ex.what()).find("rho[3] = 0"), std::string::npos) << ex.what();
    }
  }
  auto check = [](const char* name, double value, const std::function<void(C::Params&)>& mutate) {
    auto p = paper::nanfsmc<double>();
    mutate(p);
    expect_error(C::validate(p), name, value);
    C c;
    EXPECT_FALSE(c.configure(p).ok());  // non-throwing path
  };
  check("rho", -0.5, [](C::Params& p) { p.rbf.rho(0) = -0.5; });
  check("k1", 0.0, [](C::Params& p) { p.surface.k1 = 0; });
  check("k_e2", -1.0, [](C::Params& p) { p.surface.k_e2 = -1; });
  check("Q_inv", 0.0, [](C::Params& p) { p.law.Q_inv = 0; });
  check("startup.Q_inv", -0.046, [](C::Params& p) { p.startup.Q_inv = -0.046; });
  check("derivative_tau_s", -1.0, [](C::Params& p) { p.derivative.tau_s = -1; });
  check("b_lower", 0.0, [](C::Params& p) { p.smc.b_lower = 0; });
  check("gamma", -1.0, [](C::Params& p) { p.smc.gamma = -1; });
  check("u_max", 0.0, [](C::Params& p) { p.u_max = 0; });
  check("u_max", -3.0, [](C::Params& p) { p.u_max = -3; });
  check("e", 0.2, [](C::Params& p) { p.gain.e[5] = 0.2; });  // unordered breakpoints
  check("e", 0.05, [](C::Params& p) { p.gain.e[0] = 0.05; });
  check("delta_bar", -0.1, [](C::Params& p) { p.gain.delta_bar[2] = -0.1; });
  check("centres", NAN, [](C::Params& p) { p.rbf.centres(0, 0) = NAN; });
}

TEST(ConfigErrors, AnsmcPidPlantRigScenario) {
  auto a = paper::ansmc<double>();
  a.gain.delta_bar = -0.1;
  expect_error(paper::AnsmcController<double>::validate(a), "delta_bar", -0.1);

  auto p = paper::pid<double>(1);
  p.kp = -1;
  expect_error(Pid<double>::validate(p), "kp", -1);
  p = paper::pid<double>(1);
  p.u_max = 0;
  expect_error(Pid<double>::validate(p), "u_max", 0);
  EXPECT_THROW(paper::pid<double>(8), std::invalid_argument);

  auto t = paper::coupled_tank<double>();
  t.A1_cm2 = -16.619;  // negative area
  expect_error(CoupledTank<double>::validate(t), "A1_cm2", -16.619);
  EXPECT_THROW(CoupledTank<double>{t}, std::invalid_argument);
  t = paper::coupled_tank<double>();
  t.b2_cm2 = 0;
  expect_error(CoupledTank<double>::validate(t), "b2_cm2", 0);

  auto r = paper::rig<double>();
  r.Ts_s = 0;  // dt <= 0
  expect_error(RigConfig<double>::validate(r), "Ts_s", 0);
  r = paper::rig<double>();
  r.u_max = 0;
  expect_error(RigConfig<double>::validate(r), "u_max", 0);
  r = paper::rig<double>();
  r.delay_s = -1;
  expect_error(RigConfig<double>::validate(r), "delay_s", -1);
  r = paper::rig<double>();
  r.noise_std = -0.1;
  expect_error(RigConfig<double>::validate(r), "noise_std", -0.1);

  auto s = paper::benchmark2<double>();
  s.disturbances[0].state_index = 5;
  expect_error(Scenario<double>::validate(s, 1, 2), "disturbances.state_index", 5);
  s = paper::benchmark1<double>();
  s.reference[0].steps[2].t_s = 100;  // before the previous step at 200 s
  expect_error(Scenario<double>::validate(s, 1, 2), "reference.t_s", 100);
  EXPECT_THROW(paper::benchmark<double>(3), std::invalid_argument);

  CoupledTank<double> plant;
  Pid<double> pid(paper::pid<double>(1));
  r = paper::rig<double>();
  r.Ts_s = -0.01;
  EXPECT_THROW(run_closed_loop(plant, pid, paper::benchmark1<double>(), r), std::invalid_argument);
}

TEST(ConfigErrors, ValidConfigurationsPass) {
  EXPECT_TRUE(paper::NanfsmcController<double>::validate(paper::nanfsmc<double>()).ok());
  EXPECT_TRUE(paper::AnsmcController<float>::validate(paper::ansmc<float>()).ok());
  for (int k = 1; k <= 7; ++k) EXPECT_TRUE(Pid<double>::validate(paper::pid<double>(k)).ok());
  EXPECT_TRUE(RigConfig<double>::validate(paper::rig<double>(2.0, 0.3)).ok());
  EXPECT_TRUE(Scenario<double>::validate(paper::benchmark2<double>(), 1, 2).ok());
  EXPECT_EQ(ConfigError{}.message(), "ok");
}
