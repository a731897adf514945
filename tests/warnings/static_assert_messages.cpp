// SPDX-License-Identifier: BSD-3-Clause
// Compiled (not run) by the static_assert_* tests, once per NANFSMC_CASE: each case must fail to
// compile with the static_assert message its test expects (a readable message naming what is wrong).
#include "nanfsmc/nanfsmc.hpp"
#include "nanfsmc/simulation.hpp"

namespace {
using namespace nanfsmc;
// A complete first-order plant; each case leaves one member out.
struct Lag : PlantTypes<double, 1, 1, 1> {
  struct Params {};
  State derivative(const State& x, const Input& u) const { return u - x; }
  Output output(const State& x) const { return x; }
};
struct NoProject : Lag {
  static constexpr const char* output_unit = "m";
  static constexpr const char* input_unit = "N";
  static ConfigError validate(const Params&) { return {}; }
};
struct NoValidate : Lag {
  static constexpr const char* output_unit = "m";
  static constexpr const char* input_unit = "N";
  void project(State&) const {}
};
struct NoUnit : Lag {
  static constexpr const char* input_unit = "N";
  static ConfigError validate(const Params&) { return {}; }
  void project(State&) const {}
};
}  // namespace

int main() {
  const auto scenario = paper::benchmark1<double>();
  const auto rig = paper::rig<double>();
#if NANFSMC_CASE == 1
  Pid<double> c(paper::pid<double>(1));
  (void)run_closed_loop(NoProject{}, c, scenario, rig);
#elif NANFSMC_CASE == 2
  Pid<double> c(paper::pid<double>(1));
  (void)run_closed_loop(NoValidate{}, c, scenario, rig);
#elif NANFSMC_CASE == 3
  Pid<double> c(paper::pid<double>(1));
  (void)run_closed_loop(NoUnit{}, c, scenario, rig);
#elif NANFSMC_CASE == 4
  Pid<double> c(paper::pid<double>(1));  // double controller, float plant
  (void)run_closed_loop(CoupledTank<float>{}, c, paper::benchmark1<float>(), paper::rig<float>());
#endif
  (void)scenario;
  (void)rig;
  return 0;
}
