// SPDX-License-Identifier: BSD-3-Clause
// Compiled (not run) by the strict_warnings_* tests with -Wall -Wextra -Wpedantic -Wconversion
// -Wsign-conversion -Werror (g++ and clang++): both umbrellas -- nanfsmc/nanfsmc.hpp (core, fuzzy
// table, plants, controller presets, MIMO controller) and nanfsmc/simulation.hpp (rig, runner,
// trace, metrics, benchmark presets) -- with every controller, the MIMO controllers and the
// closed-loop runner instantiated in float and double, must not warn; so must every public
// template beside them (the Trace helpers, the CSV writer, the metrics, the state-as-data API, the
// linearization, the rig's parts), instantiated in helpers<T>(). Eigen is included as a system
// header.
#include "nanfsmc/nanfsmc.hpp"
#include "nanfsmc/simulation.hpp"
#include "nanfsmc/presets/robust.hpp"

namespace {
template <typename T>
T siso() {
  using namespace nanfsmc;
  paper::NanfsmcController<T> n(robust::nanfsmc<T>());
  paper::AnsmcController<T> a(paper::ansmc<T>());
  Pid<T> p(robust::pid<T>());
  T acc = n.step(T(15), T(10), T(0.01)).command + a.step(T(15), T(10), T(0.01)).command +
          p.step(T(15), T(10), T(0.01)).command;
  // The compile-time-verified path: the checks are evaluated by this compiler, too.
  using Constant = paper::NanfsmcConstexprController<T>;
  static_assert(Constant::verify(paper::kNanfsmc<T>).ok(), "the paper preset is valid");
  Constant c;
  c.configure(typename Constant::template Verified<paper::kNanfsmc<T>>{});
  acc += c.step(T(15), T(10), T(0.01)).command;
  const auto rig = paper::calibrated_rig<T>();
  long count = 0;
  (void)rig.sample_count(T(800), count);
  acc += T(rig.delay_samples());
  const CoupledTank<T> plant;
  auto s = paper::benchmark<T>(1);
  (void)Scenario<T>::validate_for(s, plant);
  typename CoupledTank<T>::Input u;
  u(0) = acc;
  using State = typename CoupledTank<T>::State;
  const State x0 = State::Zero();
  const State x = integrate_zoh(plant, x0, u, rig.Ts_s, rig.substeps);
  TransportDelay<T> delay(rig.delay_samples(), T(0));
  GaussianNoise noise(rig.seed);
  acc += delay.push(x(1)) + T(noise(0.5));
  // The runner and the trace, with the metrics over the recorded vectors.
  const Trace<T> tr = run_closed_loop(plant, n, s, rig);
  const auto ix = error_indices(tr.t_s, tr.reference, tr.output_true);
  acc += T(ix.IAE) + T(transients(tr.t_s, tr.reference, tr.output_true, std::vector<double>{0.0}).size());
  const Trace<T> tp = run_closed_loop(plant, p, s, rig);
  acc += T(tp.command.size());
  const DcMotorArm<T> arm;
  dc_motor_arm::NanfsmcController<T> na(dc_motor_arm::nanfsmc<T>());
  acc += T(run_closed_loop(arm, na, dc_motor_arm::benchmark<T>(T(0.01)), dc_motor_arm::rig<T>()).t_s.size());
  return acc;
}

template <typename T>
T mimo() {
  using namespace nanfsmc;
  namespace q = nanfsmc::qts;
  const QuadrupleTank<T> plant(quadruple_tank_params<T>(QtsSetting::minimum_phase));
  const auto s = q::benchmark<T>(T(0.01));
  const auto rig = q::rig<T>();
  q::NanfsmcController<T> n(q::nanfsmc<T>(QtsSetting::minimum_phase));
  q::AnsmcController<T> a(q::ansmc<T>(QtsSetting::minimum_phase));
  q::PidController<T> p(q::pid<T>(QtsSetting::minimum_phase));
  q::NanfsmcCrossController<T> x(q::nanfsmc_cross<T>(QtsSetting::minimum_phase));
  typename q::NanfsmcController<T>::Vector r, y;
  r << T(10), T(11);
  y << T(9), T(10);
  T acc = n.step(r, y, T(0.01)).command.sum() + x.step(r, y, T(0.01)).command.sum();
  acc += T(run_closed_loop(plant, a, s, rig).t_s.size()) + T(run_closed_loop(plant, p, s, rig).t_s.size());
  return acc;
}
template <typename T>
T helpers() {
  using namespace nanfsmc;
  namespace q = nanfsmc::qts;
  T acc = T(0);
  // Trace helpers on a 2-channel trace (channel, at, width_of, columns, per_sample, sizes, CSV)
  const QuadrupleTank<T> qt(quadruple_tank_params<T>(QtsSetting::minimum_phase));
  q::PidController<T> qp(q::pid<T>(QtsSetting::minimum_phase));
  Trace<T> tr = run_closed_loop(qt, qp, q::benchmark<T>(T(0.01)), q::rig<T>());
  acc += tr.channel(tr.output_true, 1).back() + tr.at(tr.command, tr.size() - 1, 1) + T(tr.width_of(tr.w));
  for (const auto& col : Trace<T>::columns()) acc += T(tr.per_sample(col.width)) + T((tr.*col.values).size());
  acc += T(Trace<T>::bytes_per_sample(tr.channels, tr.inputs, tr.weights));
  tr.reserve(tr.size());
  acc += T(write_trace_csv(tr, "/nonexistent/dir/trace.csv"));
  std::size_t cells = 0;
  for_each_csv_value(tr, [&](const auto&...) { ++cells; });
  acc += T(cells);
  // the observer form of the runner, the recorder, the rig-limit check
  const CoupledTank<T> plant;
  Pid<T> pid(paper::pid<T>(1));
  const auto rig = paper::rig<T>();
  const auto sc = paper::benchmark<T>(2);
  TraceRecorder<CoupledTank<T>, Pid<T>> rec(plant, rig);
  rec.reserve(sc);
  acc += T(rec.bytes(sc));
  run_closed_loop(plant, pid, sc, rig, [&](const LoopSample<CoupledTank<T>>& smp, const Pid<T>& c) {
    rec(smp, c);
    return smp.k < 100;
  });
  acc += T(rec.trace().size()) + T(rig_limits_mismatch(pid, rig).ok()) + T(rig_limits_mismatch(qp, q::rig<T>()).ok());
  acc += T(validate_run(plant, sc, rig)) + T(check_plant<CoupledTank<T>>());
  // metrics: accumulators and the vector forms, float columns
  ErrorIndexAccumulator ea(double(rig.Ts_s));
  ea.add(0.0, 1.0);
  acc += T(ea.result().MAE) + T(total_variation(tr.command)) + T(error_indices(tr.t_s, tr.t_s, tr.t_s, 1, 5).samples);
  TransientAccumulator ta({0.0}, 0.5, true);
  ta.add(0.0, 1.0, 0.5, 1.0);
  acc += T(ta.result().size());
  // state as data and the functional step
  paper::NanfsmcController<T> n(paper::nanfsmc<T>());
  const auto tn = n.next(n.state(), T(15), T(10), T(0.01));
  acc += tn.result.command + T(n.set_state(tn.state).ok()) + T(n.params().u_max);
  const auto tp = pid.next(pid.state(), T(15), T(10), T(0.01));
  acc += tp.result.command + T(pid.set_state(tp.state).ok());
  q::NanfsmcController<T> mn(q::nanfsmc<T>(QtsSetting::minimum_phase));
  const typename q::NanfsmcController<T>::Vector r(T(10), T(11)), y(T(9), T(10));
  const auto tm = mn.next(mn.state(), r, y, T(0.01));
  acc += tm.result.command.sum() + T(mn.set_state(tm.state).ok()) + T(tm.result.channel_status.size());
  using X = q::NanfsmcCrossController<T>;
  const auto xp = X::Channel::template with_network<paper::kNeurons, 2>(q::nanfsmc<T>(QtsSetting::minimum_phase).channel[0],
                                                                        q::nanfsmc_cross<T>(QtsSetting::minimum_phase).channel[0].rbf);
  acc += T(X::Channel::validate(xp).ok());
  // the linearization and operating points
  const auto qparams = quadruple_tank_params<T>(QtsSetting::nonminimum_phase);
  const auto op = quadruple_tank_operating_point<T>(qparams, T(12), T(12));
  const auto lin = quadruple_tank_linearize<T>(qparams, quadruple_tank_v0<T>(QtsSetting::nonminimum_phase));
  acc += T(op.feasible) + quadruple_tank_equilibrium<T>(qparams, op.v_V).sum() + lin.rga()(0, 0) + lin.lambda() +
         std::abs(lin.transfer_matrix(std::complex<T>(T(0), T(1)))(0, 1)) + std::abs(lin.transmission_zeros()[0]);
  acc += plant.equilibrium(T(3))(1) + plant.steady_voltage_V(T(10)) + plant.volume_cm3(plant.equilibrium(T(3)));
  // the rig's parts
  typename CoupledTank<T>::Output y0 = CoupledTank<T>::Output::Constant(T(1));
  SensorModel<typename CoupledTank<T>::Output> sensor(rig, y0);
  ActuatorModel<typename CoupledTank<T>::Input> act(rig, 1);
  acc += sensor.measure(y0, y0, T(1))(0) + act.apply(CoupledTank<T>::Input::Constant(T(2)))(0);
  // the gain table and the network
  TsGainTable<T, paper::kBreakpoints> table;
  (void)table.configure(paper::fuzzy_table<T>());
  acc += table.evaluate(T(1)) + table.evaluate_max_min(T(1)) + table.evaluate_interpolation(T(1)) + table.firing(2, T(0.1));
  using Net = RbfNetwork<T, 2, paper::kNeurons>;
  using NetInput = typename Net::Input;
  const Net net(paper::rbf<T>());
  acc += net.activations(NetInput::Zero()).sum();
  return acc;
}
}  // namespace

int main() {
  const double acc = double(siso<float>()) + double(siso<double>()) + double(mimo<float>()) + double(mimo<double>()) +
                     double(helpers<float>()) + double(helpers<double>());
  return acc > 1e9 ? 1 : 0;
}
