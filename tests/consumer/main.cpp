// SPDX-License-Identifier: BSD-3-Clause
// Built against the installed package: configure NANFSMC, close the loop on the coupled tank.
#include <nanfsmc/nanfsmc.hpp>
#include <nanfsmc/sim/rk4.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace nanfsmc;
  paper::NanfsmcController<double> c(paper::nanfsmc<double>());
  const CoupledTank<double> plant(paper::coupled_tank<double>());
  CoupledTank<double>::State x = CoupledTank<double>::State::Zero();
  for (int k = 0; k < 20000; ++k) {
    const auto r = c.step(10.0, x(1), 0.01);
    if (!r.ok()) return 1;
    x = integrate_zoh(plant, x, CoupledTank<double>::Input::Constant(r.command), 0.01, 4);
  }
  std::printf("level after 200 s: %.3f cm (reference 10 cm)\n", x(1));
  return std::fabs(x(1) - 10.0) < 0.5 ? 0 : 1;
}
