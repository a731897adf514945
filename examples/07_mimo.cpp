// SPDX-License-Identifier: BSD-3-Clause
// 07 - MIMO through the header-only API: a two-channel NANFSMC (MimoNanfsmc) on Johansson's
// quadruple tank, minimum-phase setting P-. Each channel is the SISO controller itself, with its
// own parameters (here the paper preset rescaled to the 20 cm tanks and the 10 V pumps); the
// pairing says which pump each channel drives. First by hand, step by step; then the same
// controller through run_closed_loop with a two-channel Scenario.
#include <nanfsmc/simulation.hpp>

#include <cstdio>

int main() {
  using namespace nanfsmc;
  // [mimo-configure]
  using Controller = MimoNanfsmc<double, 2>;  // 2 channels, 15 neurons and 16 breakpoints each
  Controller::Params p;
  for (auto& channel : p.channel) {
    channel = paper::nanfsmc<double>();     // the SISO preset of one channel ...
    channel.surface.k1 = 0.8;               // ... rescaled to this plant (as qts::nanfsmc does)
    channel.surface.k_e2 = 1.0 / 20.0;      // [1/cm]: 20 cm tanks
    channel.surface.k_e2dot = 0.2;          // [s/cm]
    channel.derivative.tau_s = 2.0;         // [s]
    channel.law.Q_inv = 0.024;
    channel.freeze_adaptation_when_saturated = true;
    channel.u_max = 10.0;                   // [V]: the pumps' range
  }
  p.pairing = {0, 1};                       // y1 -> pump 1, y2 -> pump 2 (P-: the RGA's pairing)
  Controller controller;
  if (const auto err = controller.configure(p); !err.ok()) {  // names the channel: "channel[1].Q_inv = ..."
    std::printf("%s\n", err.message().c_str());
    return 1;
  }
  // [mimo-configure]

  // [mimo-step]
  const QuadrupleTank<double> plant(quadruple_tank_minimum_phase<double>());
  QuadrupleTank<double>::State x = QuadrupleTank<double>::State::Zero();  // empty tanks
  const Controller::Vector reference(12.0, 13.0);                         // y_d1, y_d2 [cm]
  const double Ts_s = 0.1;
  for (int k = 0; k < 12000; ++k) {  // 1200 s
    const Controller::Vector measurement = plant.output(x);
    const auto r = controller.step(reference, measurement, Ts_s);  // r.command: per pump [V]
    if (!r.ok()) std::printf("k = %d: rejected, status 0x%04x\n", k, unsigned(r.status));
    x = integrate_zoh(plant, x, r.command, Ts_s, 2);
  }
  const auto y = plant.output(x);
  std::printf("by hand: y1 = %.2f cm, y2 = %.2f cm; pumps %.2f V, %.2f V; delta_bar %.3f, %.3f\n", y(0), y(1),
              controller.last_command()(0), controller.last_command()(1), controller.diagnostics(0).delta_bar,
              controller.diagnostics(1).delta_bar);
  // [mimo-step]

  // [mimo-closed-loop]
  Scenario<double> scenario;
  scenario.duration_s = 1200;
  scenario.reference = {ReferenceProfile<double>{{{0, 12}, {600, 14}}},  // channel 1: a step at 600 s
                        ReferenceProfile<double>{{{0, 13}}}};            // channel 2: constant
  RigConfig<double> rig;
  rig.Ts_s = 0.1;
  rig.substeps = 2;
  rig.delay_s = 1.0;
  rig.noise_std = 0.1;
  rig.u_max = 10.0;
  controller.reset();
  const Trace<double> trace = run_closed_loop(plant, controller, scenario, rig);
  const auto y1 = trace.channel(trace.output_true, 0);
  const auto y2 = trace.channel(trace.output_true, 1);
  // [mimo-closed-loop]
  std::printf("closed loop: y1 = %.2f cm (y_d 14), y2 = %.2f cm (y_d 13) at %.0f s\n", y1.back(), y2.back(),
              double(trace.t_s.back()));
  const bool ok = std::abs(y(0) - 12.0) < 0.5 && std::abs(y(1) - 13.0) < 0.5 && std::abs(y1.back() - 14.0) < 0.5 &&
                  std::abs(y2.back() - 13.0) < 0.5;
  return ok ? 0 : 1;
}
