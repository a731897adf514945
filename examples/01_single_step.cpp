// SPDX-License-Identifier: BSD-3-Clause
// 01 - Driving the controller yourself, one sample at a time, as firmware would.
// Configure once (validated, may fail with a message), then call step() every Ts: it returns the
// pump command [V] and a status; a bad sample is rejected and the last command held.
#include <nanfsmc/nanfsmc.hpp>
#include <nanfsmc/sim/rk4.hpp>  // the simulated tank stands in for the real one

#include <cmath>
#include <cstdio>

int main() {
  using namespace nanfsmc;
  paper::NanfsmcController<float> controller;  // float, as on a microcontroller
  if (const auto err = controller.configure(paper::nanfsmc<float>()); !err.ok()) {
    std::printf("%s\n", err.message().c_str());
    return 1;
  }
  const CoupledTank<float> plant(paper::coupled_tank<float>());  // stands in for the real tank
  CoupledTank<float>::State x = CoupledTank<float>::State::Zero();
  const float Ts_s = 0.01f;
  for (int k = 0; k <= 30000; ++k) {
    const float t_s = Ts_s * float(k);
    const float reference = t_s < 150 ? 10.f : 15.f;
    float measurement = x(1);
    if (k == 12000) measurement = NAN;  // a sensor glitch
    const StepResult<float> r = controller.step(reference, measurement, Ts_s);
    if (!r.ok()) std::printf("t = %6.2f s: sample rejected (status 0x%02x), holding u = %.3f V\n", t_s, unsigned(r.status), r.command);
    if (k % 2500 == 0) {
      const auto& d = controller.diagnostics();
      std::printf("t = %6.1f s  y_d = %5.1f cm  y = %6.2f cm  u = %5.2f V  (u_hat %5.2f, u_sd %+5.2f, delta_bar %.2f)\n", t_s,
                  reference, x(1), r.command, d.u_hat, d.u_sd, d.delta_bar);
    }
    x = integrate_zoh(plant, x, CoupledTank<float>::Input::Constant(r.command), Ts_s, 4);
  }
  return std::fabs(x(1) - 15.f) < 0.5f ? 0 : 1;
}
