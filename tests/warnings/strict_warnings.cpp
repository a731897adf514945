// Compiled (not run) by the strict_warnings_* tests with -Wall -Wextra -Wpedantic -Wconversion
// -Wsign-conversion -Werror (g++ and clang++): both umbrellas -- nanfsmc/nanfsmc.hpp (core, fuzzy
// table, plants, controller presets, MIMO controller) and nanfsmc/simulation.hpp (rig, runner,
// trace, metrics, benchmark presets) -- with every controller, the MIMO controllers and the
// closed-loop runner instantiated in float and double, must not warn. Eigen is included as a
// system header.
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
}  // namespace

int main() {
  const double acc = double(siso<float>()) + double(siso<double>()) + double(mimo<float>()) + double(mimo<double>());
  return acc > 1e9 ? 1 : 0;
}
