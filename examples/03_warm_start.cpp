// SPDX-License-Identifier: BSD-3-Clause
// 03 - State as data: learn on one controller, save its State, restore it into a new one (a warm
// start, e.g. after a firmware reset), and take a step with the pure functional step next().
#include <nanfsmc/nanfsmc.hpp>
#include <nanfsmc/sim/rk4.hpp>

#include <cstdio>

int main() {
  using namespace nanfsmc;
  using Controller = paper::NanfsmcController<double>;
  const CoupledTank<double> plant(paper::coupled_tank<double>());
  Controller learner(paper::nanfsmc<double>());
  CoupledTank<double>::State x = CoupledTank<double>::State::Zero();
  for (int k = 0; k < 20000; ++k) {  // 200 s at 10 cm: the weights learn the pump voltage
    const auto r = learner.step(10.0, x(1), 0.01);
    x = integrate_zoh(plant, x, CoupledTank<double>::Input::Constant(r.command), 0.01, 4);
  }
  const Controller::State saved = learner.state();  // a plain struct: copy it, store it, send it

  Controller restored(paper::nanfsmc<double>());
  if (const auto err = restored.set_state(saved); !err.ok()) {  // validated: finite, within limits
    std::printf("%s\n", err.message().c_str());
    return 1;
  }
  const auto a = learner.step(10.0, x(1), 0.01);
  const auto b = restored.step(10.0, x(1), 0.01);
  // the functional step: (command, next state) from a state, the controller unchanged
  const auto t = restored.next(saved, 10.0, x(1), 0.01);
  std::printf("u_hat learned: %.4f V; commands after the restore: %.6f V and %.6f V; next(): %.6f V\n",
              restored.diagnostics().u_hat, a.command, b.command, t.result.command);
  return a.command == b.command && t.result.command == a.command ? 0 : 1;
}
