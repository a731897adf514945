// SPDX-License-Identifier: BSD-3-Clause
// 00 - The README's example: configure NANFSMC, close the loop on the simulated coupled tank.
#include <nanfsmc/simulation.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace nanfsmc;
  paper::NanfsmcController<double> controller(paper::nanfsmc<double>());  // the paper preset
  const CoupledTank<double> plant(paper::coupled_tank<double>());
  CoupledTank<double>::State x = CoupledTank<double>::State::Zero();      // empty tanks
  for (int k = 0; k < 20000; ++k) {                                       // 200 s at 100 Hz
    const StepResult<double> r = controller.step(10.0, x(1), 0.01);       // reference, measurement [cm], dt [s]
    if (!r.ok()) return 1;                                                // rejected: r.status says why
    x = integrate_zoh(plant, x, CoupledTank<double>::Input::Constant(r.command), 0.01, 1);
  }
  std::printf("level %.2f cm, pump %.2f V\n", x(1), controller.last_command());
  return std::fabs(x(1) - 10.0) < 0.5 ? 0 : 1;
}
