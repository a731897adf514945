// SPDX-License-Identifier: BSD-3-Clause
// The SIMD lanes (include/nanfsmc/lanes/) compile clean with the strict warnings too (compile-only).
#include "nanfsmc/lanes/closed_loop.hpp"
#include "nanfsmc/presets/paper_benchmarks.hpp"
template class nanfsmc::lanes::LaneSmc<nanfsmc::paper::NanfsmcController<double>, 4>;
template class nanfsmc::lanes::LaneSmc<nanfsmc::paper::AnsmcController<double>, 8>;
template class nanfsmc::lanes::LaneCoupledTank<4>;
auto f() {
  using namespace nanfsmc;
  std::array<paper::NanfsmcController<double>::Params, 4> cp; std::array<CoupledTank<double>::Params, 4> pp; std::array<CoupledTank<double>, 4> pl;
  std::array<Scenario<double>, 4> sc; std::array<RigConfig<double>, 4> rig;
  lanes::LaneSmc<paper::NanfsmcController<double>, 4> c; (void)c.configure(cp);
  lanes::LaneCoupledTank<4> p(pp);
  return lanes::run_closed_loop_lanes(p, pl, c, sc, rig);
}
