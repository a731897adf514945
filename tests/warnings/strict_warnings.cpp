// Compiled (not run) by the strict_warnings_* tests with -Wall -Wextra -Wconversion
// -Wsign-conversion -Werror (g++ and clang++): the single-channel controller core, the fuzzy
// table, the plants, the presets and the rig, with every controller instantiated in float and
// double, must not warn. Eigen is included as a system header.
// Not yet covered: core/mimo_controller.hpp (int template sizes in std::array), sim/trace.hpp
// and sim/closed_loop.hpp (int -> size_t indices); the umbrella header includes them.
#include "nanfsmc/core/adaptive_law.hpp"
#include "nanfsmc/core/adaptive_neural_smc.hpp"
#include "nanfsmc/core/config_error.hpp"
#include "nanfsmc/core/derivative_filter.hpp"
#include "nanfsmc/core/diagnostics.hpp"
#include "nanfsmc/core/gain_policy.hpp"
#include "nanfsmc/core/pid.hpp"
#include "nanfsmc/core/rbf_network.hpp"
#include "nanfsmc/core/sliding_surface.hpp"
#include "nanfsmc/core/smc_term.hpp"
#include "nanfsmc/core/status.hpp"
#include "nanfsmc/core/step_guard.hpp"
#include "nanfsmc/fuzzy/membership.hpp"
#include "nanfsmc/fuzzy/ts_gain_table.hpp"
#include "nanfsmc/plants/coupled_tank.hpp"
#include "nanfsmc/plants/plant.hpp"
#include "nanfsmc/presets/paper.hpp"
#include "nanfsmc/presets/paper_benchmarks.hpp"
#include "nanfsmc/presets/robust.hpp"
#include "nanfsmc/sim/gaussian_noise.hpp"
#include "nanfsmc/sim/rig.hpp"
#include "nanfsmc/sim/rk4.hpp"
#include "nanfsmc/sim/scenario.hpp"
#include "nanfsmc/sim/transport_delay.hpp"

namespace {
template <typename T>
T exercise() {
  using namespace nanfsmc;
  paper::NanfsmcController<T> n(robust::nanfsmc<T>());
  paper::AnsmcController<T> a(paper::ansmc<T>());
  Pid<T> p(robust::pid<T>());
  T acc = n.step(T(15), T(10), T(0.01)).command + a.step(T(15), T(10), T(0.01)).command +
          p.step(T(15), T(10), T(0.01)).command;
  const auto rig = paper::calibrated_rig<T>();
  long count = 0;
  (void)rig.sample_count(T(800), count);
  acc += T(rig.delay_samples());
  const CoupledTank<T> plant;
  auto s = paper::benchmark1<T>();
  (void)Scenario<T>::validate_for(s, plant);
  typename CoupledTank<T>::Input u;
  u(0) = acc;
  using State = typename CoupledTank<T>::State;
  const State x0 = State::Zero();
  const State x = integrate_zoh(plant, x0, u, rig.Ts_s, rig.substeps);
  TransportDelay<T> delay(rig.delay_samples(), T(0));
  GaussianNoise noise(rig.seed);
  acc += delay.push(x(1)) + T(noise(0.5));
  return acc;
}
}  // namespace

int main() { return double(exercise<float>()) + double(exercise<double>()) > 1e9 ? 1 : 0; }
