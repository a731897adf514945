// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// N closed loops at once: run_closed_loop (sim/closed_loop.hpp) with the controller and the plant
// on lanes (lanes/controller.hpp, lanes/plants.hpp), each lane with its own parameters, scenario
// and rig. Per sample k, in each lane, the same steps in the same order as the scalar runner:
// y_d(t); y = h(x); measurement = sensor model of the delayed y; controller step; the rig's input
// limits; actuator; RK4 sub-steps with the input held; disturbances due in (t, t + Ts].
// The controller and the RK4 integration (the bulk of a run) are batch operations; the parts that
// are one scalar stream per lane stay scalar per lane, with the scalar classes themselves: the
// seeded sensor noise (one GaussianNoise stream per lane, as the scalar rig), the sensor and
// actuator models, the transport delay lines, the reference profiles and the disturbance lists.
// Lanes must share the sample time, the sub-steps and the number of samples (the structure of a
// run); every other number may differ.
//
// After each control step the observer is called once per lane with the lane index, the scalar
// LoopSample of that lane and a LaneView (diagnostics() and weights() of that lane): the scalar
// observers (TraceRecorder, the study engine's metrics) run unchanged, and a lane's trace equals
// the scalar run's bit for bit (tests/lanes/test_lane_closed_loop.cpp).
#include <algorithm>
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "nanfsmc/lanes/controller.hpp"
#include "nanfsmc/lanes/plants.hpp"
#include "nanfsmc/sim/closed_loop.hpp"

namespace nanfsmc::lanes {

/// Lane l of a lane controller, seen as one scalar controller by the observers (diagnostics(),
/// weights(), Neurons; what TraceRecorder reads).
template <typename LaneController>
class LaneView {
 public:
  /// The scalar type.
  using Scalar = double;
  /// Number of RBF neurons (the trace's weight columns).
  static constexpr int Neurons = LaneController::Neurons;
  /// The view of lane l of c.
  LaneView(const LaneController& c, int l) : c_(&c), l_(l) {}
  /// The lane's diagnostics of the last step.
  ChannelDiagnostics<double> diagnostics() const { return c_->diagnostics(l_); }
  /// The lane's weights.
  auto weights() const { return c_->weights(l_); }
  /// max_i |w_i| of the lane (the same number as weights().cwiseAbs().maxCoeff(), without the copy).
  double max_abs_weight() const { return c_->max_abs_weight()[std::size_t(l_)]; }
  /// The lane index.
  int lane() const { return l_; }
  /// The lane controller.
  const LaneController& controller() const { return *c_; }

 private:
  const LaneController* c_;
  int l_;
};

/// Runs N closed loops, one per lane: lane l is plant lane l with controller lane l on scenario[l]
/// and rig[l]. observe(l, const LoopSample<Plant>&, const LaneView&) after each control step, for
/// each lane; stop() before each sample and RK4 sub-step (true: the run ends, false is returned).
/// Throws std::invalid_argument naming the parameter (and the lane) when a lane's run is invalid
/// (validate_run) or the lanes differ in Ts_s, substeps or the number of samples.
template <typename LanePlant, typename LaneController, typename Observer, typename Stop>
NANFSMC_LANES_FLATTEN bool run_closed_loop_lanes(const LanePlant& plant, const std::array<typename LanePlant::Plant, std::size_t(LanePlant::lanes)>& scalar_plants,
                           LaneController& controller, const std::array<Scenario<double>, std::size_t(LanePlant::lanes)>& scenario,
                           const std::array<RigConfig<double>, std::size_t(LanePlant::lanes)>& rig, Observer&& observe, Stop&& stop) {
  constexpr int N = LanePlant::lanes;
  static_assert(LaneController::lanes == N, "run_closed_loop_lanes: the plant and the controller need the same lanes");
  using Plant = typename LanePlant::Plant;
  static_assert(Plant::output_dim == 1 && Plant::input_dim == 1, "run_closed_loop_lanes: SISO plants");
  using V = typename LanePlant::V;
  using Output = typename Plant::Output;
  using Input = typename Plant::Input;
  auto lane_error = [](int l, const std::string& what) { return std::invalid_argument("nanfsmc: lane " + std::to_string(l) + ": " + what); };

  long n = 0;
  for (int l = 0; l < N; ++l) {
    const auto i = std::size_t(l);
    long nl = 0;
    try {
      nl = validate_run(scalar_plants[i], scenario[i], rig[i]);
    } catch (const std::invalid_argument& e) {
      throw lane_error(l, e.what());
    }
    if (l == 0) n = nl;
    if (nl != n) throw lane_error(l, "the lanes need the same number of samples (duration_s / Ts_s)");
    if (!(rig[i].Ts_s == rig[0].Ts_s)) throw lane_error(l, "the lanes need the same rig.Ts_s");
    if (rig[i].substeps != rig[0].substeps) throw lane_error(l, "the lanes need the same rig.substeps");
  }
  const double Ts = rig[0].Ts_s;
  const int substeps = rig[0].substeps;

  // The plant states, started as the scalar runner does (initial state, projected).
  typename LanePlant::State x{};
  for (int l = 0; l < N; ++l) {
    const auto i = std::size_t(l);
    typename Plant::State xs = Plant::State::Zero();
    for (int s = 0; s < int(scenario[i].initial_state.size()); ++s) xs(s) = scenario[i].initial_state[std::size_t(s)];
    scalar_plants[i].project(xs);
    for (std::size_t s = 0; s < x.size(); ++s) x[s][i] = xs(int(s));
  }
  // One scalar stream per lane: delay line, sensor (its seeded noise), actuator, disturbances.
  std::vector<TransportDelay<Output>> delay;
  std::vector<SensorModel<Output>> sensor;
  std::vector<ActuatorModel<Input>> actuator;
  std::array<std::vector<Disturbance<double>>, std::size_t(N)> dist;
  std::array<std::size_t, std::size_t(N)> next_dist{};
  delay.reserve(std::size_t(N));
  sensor.reserve(std::size_t(N));
  actuator.reserve(std::size_t(N));
  const V y0 = plant.output(x);
  for (int l = 0; l < N; ++l) {
    const auto i = std::size_t(l);
    const Output y_init = Output::Constant(y0[i]);
    delay.emplace_back(rig[i].delay_samples(), y_init);
    sensor.emplace_back(rig[i], y_init);
    actuator.emplace_back(rig[i], 1);
    dist[i] = scenario[i].disturbances;
    std::stable_sort(dist[i].begin(), dist[i].end(), [](const auto& a, const auto& b) { return a.t_s < b.t_s; });
  }
  std::vector<ReferenceProfile<double>::Cursor> reference;
  reference.reserve(std::size_t(N));
  for (int l = 0; l < N; ++l) reference.emplace_back(scenario[std::size_t(l)].reference[0]);
  std::array<double, std::size_t(N)> u_applied_prev{};
  const V dt(Ts);

  for (long k = 0; k < n; ++k) {
    if (stop()) return false;
    const double t = double(k) * Ts;
    const V y_true = plant.output(x);
    V yd, y_meas;
    std::array<Output, std::size_t(N)> yd_l, yt_l, ym_l;
    for (int l = 0; l < N; ++l) {
      const auto i = std::size_t(l);
      yd_l[i](0) = reference[i].at(t);
      yt_l[i](0) = y_true[i];
      ym_l[i] = sensor[i].measure(delay[i].push(yt_l[i]), yt_l[i], u_applied_prev[i]);
      yd[i] = yd_l[i](0);
      y_meas[i] = ym_l[i](0);
    }
    const auto r = controller.step(yd, y_meas, dt);
    V u_applied;
    for (int l = 0; l < N; ++l) {
      const auto i = std::size_t(l);
      Input u;
      u(0) = r.command[i];
      Status st = r.status[i];
      const Input u_rig = u.cwiseMax(rig[i].u_min).cwiseMin(rig[i].u_max);  // the rig's input limits
      if ((u_rig.array() != u.array()).any()) st |= Status::actuator_clipped;
      const LoopSample<Plant> sample{k, t, yd_l[i], yt_l[i], ym_l[i], u_rig, st};
      observe(l, sample, LaneView<LaneController>(controller, l));
      const Input ua = actuator[i].apply(u_rig);
      u_applied_prev[i] = ua(0);
      u_applied[i] = ua(0);
    }
    for (int s = 0; s < substeps; ++s) {
      if (stop()) return false;
      x = rk4_step(plant, x, u_applied, Ts / double(substeps));
    }
    const double t_next = double(k + 1) * Ts;
    for (int l = 0; l < N; ++l) {
      const auto i = std::size_t(l);
      while (next_dist[i] < dist[i].size() && dist[i][next_dist[i]].t_s <= t_next + 1e-9) {
        const auto& d = dist[i][next_dist[i]];
        x[std::size_t(d.state_index)][i] += d.delta;
        plant.project_lane(x, l);
        ++next_dist[i];
      }
    }
  }
  return true;
}

/// The same, never stopped from outside.
template <typename LanePlant, typename LaneController, typename Observer>
bool run_closed_loop_lanes(const LanePlant& plant, const std::array<typename LanePlant::Plant, std::size_t(LanePlant::lanes)>& scalar_plants,
                           LaneController& controller, const std::array<Scenario<double>, std::size_t(LanePlant::lanes)>& scenario,
                           const std::array<RigConfig<double>, std::size_t(LanePlant::lanes)>& rig, Observer&& observe) {
  return run_closed_loop_lanes(plant, scalar_plants, controller, scenario, rig, std::forward<Observer>(observe), detail::NeverStop{});
}

/// Runs N closed loops and records every lane's whole trace (as run_closed_loop(plant, controller,
/// scenario, rig) per lane).
template <typename LanePlant, typename LaneController>
std::array<Trace<double>, std::size_t(LanePlant::lanes)> run_closed_loop_lanes(
    const LanePlant& plant, const std::array<typename LanePlant::Plant, std::size_t(LanePlant::lanes)>& scalar_plants,
    LaneController& controller, const std::array<Scenario<double>, std::size_t(LanePlant::lanes)>& scenario,
    const std::array<RigConfig<double>, std::size_t(LanePlant::lanes)>& rig) {
  constexpr int N = LanePlant::lanes;
  using Plant = typename LanePlant::Plant;
  using Recorder = TraceRecorder<Plant, LaneView<LaneController>>;
  std::vector<Recorder> rec;
  rec.reserve(std::size_t(N));
  for (int l = 0; l < N; ++l) {
    rec.emplace_back(scalar_plants[std::size_t(l)], rig[std::size_t(l)]);
    rec.back().reserve(scenario[std::size_t(l)]);
  }
  run_closed_loop_lanes(plant, scalar_plants, controller, scenario, rig,
                        [&](int l, const LoopSample<Plant>& s, const LaneView<LaneController>& c) { rec[std::size_t(l)](s, c); });
  std::array<Trace<double>, std::size_t(N)> out;
  for (int l = 0; l < N; ++l) out[std::size_t(l)] = rec[std::size_t(l)].take();
  return out;
}

}  // namespace nanfsmc::lanes
