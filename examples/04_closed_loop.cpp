// SPDX-License-Identifier: BSD-3-Clause
// 04 - A whole closed-loop run on the virtual rig: a Scenario (reference steps, a disturbance),
// a RigConfig (sample time, delay, noise, pump limits), run_closed_loop -> Trace, then the error
// indices and the transients of each event. Desktop code: <nanfsmc/simulation.hpp>.
#include <nanfsmc/simulation.hpp>

#include <cstdio>

int main() {
  using namespace nanfsmc;
  // [closed-loop]
  const CoupledTank<double> plant(paper::coupled_tank<double>());
  paper::NanfsmcController<double> controller(paper::nanfsmc<double>());

  Scenario<double> scenario;
  scenario.name = "two steps and a disturbance";
  scenario.duration_s = 400;
  scenario.reference = {ReferenceProfile<double>{{{0, 10}, {200, 18}}}};  // y_d: 10 cm, 18 cm from 200 s
  scenario.disturbances = {{300, 1, 5.0}};  // at 300 s, 5 cm of water poured into tank 2 (state 1)

  RigConfig<double> rig;
  rig.Ts_s = 0.01;       // 100 Hz
  rig.substeps = 1;      // RK4 steps per sample
  rig.delay_s = 1.75;    // measurement transport delay
  rig.noise_std = 0.55;  // sensor noise [cm]
  rig.seed = 1;
  rig.u_min = 0;         // pump limits [V]
  rig.u_max = 12;

  const Trace<double> trace = run_closed_loop(plant, controller, scenario, rig);
  const ErrorIndices m = error_indices(trace.t_s, trace.reference, trace.output_true);
  const auto events = transients(trace.t_s, trace.reference, trace.output_true, {0.0, 200.0, 300.0}, 0.5);
  // [closed-loop]
  std::printf("%s: %zu samples, IAE %.1f %s s, MAE %.3f %s\n", scenario.name.c_str(), trace.size(), m.IAE,
              trace.output_unit.c_str(), m.MAE, trace.output_unit.c_str());
  for (const auto& e : events)
    std::printf("  event at %5.0f s: target %4.1f, peak %5.2f, trough %5.2f, settling %5.1f s\n", e.t_event_s, e.target,
                e.peak, e.trough, e.settling_s);
  // the level ends within 0.5 cm of 18 cm and every event settles
  const double y_end = trace.output_true.back();
  bool settled = true;
  for (const auto& e : events) settled = settled && e.settling_s == e.settling_s;  // not NaN
  return y_end > 17.5 && y_end < 18.5 && settled ? 0 : 1;
}
