// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Long-run (soak) loop of one SISO controller on the coupled tank, written against the plant and
// rig headers (CoupledTank, integrate_zoh, TransportDelay, GaussianNoise) rather than the trace
// runner, so that hours of samples can be summarized per period without storing them.
// Per sample k (t = k Ts), as the closed-loop runner: y_d(t); y = x2; measurement = delayed
// y + noise (NaN while the sensor is stuck); controller step; rig limits; RK4 over Ts with u held;
// disturbances due in (t, t + Ts]. Desktop code (vectors): used by the soak program, the
// robust-preset selection program and the soak test, never by firmware.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "nanfsmc/simulation.hpp"

namespace nanfsmc::soak {

struct Interval {
  double t0_s, t1_s;  ///< [t0, t1)
  bool contains(double t) const { return t >= t0_s && t < t1_s; }
};

struct Schedule {
  double duration_s = 3600;
  double period_s = 3600;                              ///< statistics period
  std::vector<ReferenceStep<double>> reference;        ///< piecewise constant y_d [cm]
  std::vector<Interval> stuck_sensor;                  ///< the sensor reads NaN in these intervals
  std::vector<ReferenceStep<double>> spikes;           ///< one sample at the first instant >= t_s reads value
  std::vector<Disturbance<double>> disturbances;       ///< sorted by time
  std::vector<double> recovery_events_s;               ///< times after which recovery is measured
  double recovery_band = 1.0;                          ///< recovered: |y_true - y_d| < band [cm] for the first time
  double recovery_window_s = 600;                      ///< recovery looked for within this window
};

struct PeriodStats {
  double t0_s = 0;
  double max_w_norm = 0;      ///< max ||w||_2 over the period
  double std_u = 0;           ///< std of the command [V]
  double share_at_limit = 0;  ///< share of samples with the command at u_min or u_max
  double iae = 0;             ///< sum |y_d - y_true| Ts [cm s]
  double iae_measured = 0;    ///< sum |y_d - y_measured| Ts over samples with a reading [cm s]
  long faults = 0;            ///< samples with a fault status
};

struct Result {
  std::vector<PeriodStats> periods;
  std::vector<double> recovery_s;  ///< per event: first time in band - event time (the window if never)
  double iae = 0, iae_measured = 0, max_w_norm = 0;
  bool finite = true;              ///< every command finite
};

/// Reference at time t for sorted steps.
inline double reference_at(const std::vector<ReferenceStep<double>>& steps, double t) {
  double v = steps.empty() ? 0.0 : steps.front().value;
  for (const auto& s : steps)
    if (s.t_s <= t) v = s.value; else break;
  return v;
}

template <typename Controller>
double weight_norm(const Controller& c) {
  if constexpr (Controller::Neurons > 0) return double(c.weights().norm());
  return 0.0;
}

template <typename Controller>
Result run(Controller& controller, const CoupledTank<double>& plant, const RigConfig<double>& rig, const Schedule& s,
           std::vector<double>* y_true_out = nullptr, std::vector<double>* u_out = nullptr) {
  throw_if_error(RigConfig<double>::validate(rig));
  long n = 0;
  throw_if_error(rig.sample_count(s.duration_s, n));
  const long per = std::max(1L, static_cast<long>(std::llround(s.period_s / rig.Ts_s)));
  using State = CoupledTank<double>::State;
  using Output = CoupledTank<double>::Output;
  State x = State::Zero();
  TransportDelay<Output> delay(rig.delay_samples(), plant.output(x));
  GaussianNoise noise(rig.seed);
  Result r;
  std::size_t next_dist = 0, next_ref = 0, next_spike = 0;
  double yd = reference_at(s.reference, 0);
  std::vector<double> first_in(s.recovery_events_s.size(), -1.0);
  PeriodStats ps;
  double su = 0, su2 = 0;
  long cnt = 0, at_limit = 0;
  auto flush = [&](double t_end) {
    (void)t_end;
    if (cnt == 0) return;
    const double mean = su / double(cnt);
    ps.std_u = std::sqrt(std::max(0.0, su2 / double(cnt) - mean * mean));
    ps.share_at_limit = double(at_limit) / double(cnt);
    r.periods.push_back(ps);
    ps = PeriodStats{};
    su = su2 = 0;
    cnt = at_limit = 0;
  };
  for (long k = 0; k < n; ++k) {
    const double t = double(k) * rig.Ts_s;
    if (k % per == 0) { flush(t); ps.t0_s = t; }
    while (next_ref < s.reference.size() && s.reference[next_ref].t_s <= t) yd = s.reference[next_ref++].value;
    const double y_true = x(1);
    double y_meas = delay.push(plant.output(x))(0);
    if (rig.noise_std > 0) y_meas += noise(rig.noise_std);
    bool stuck = false;
    for (const auto& iv : s.stuck_sensor) stuck = stuck || iv.contains(t);
    if (stuck) y_meas = std::numeric_limits<double>::quiet_NaN();
    if (next_spike < s.spikes.size() && s.spikes[next_spike].t_s <= t) y_meas = s.spikes[next_spike++].value;

    const auto res = controller.step(yd, y_meas, rig.Ts_s);
    const double u = std::clamp(double(res.command), rig.u_min, rig.u_max);
    r.finite = r.finite && std::isfinite(double(res.command));
    if (y_true_out) y_true_out->push_back(y_true);
    if (u_out) u_out->push_back(u);
    const double wn = weight_norm(controller);
    ps.max_w_norm = std::max(ps.max_w_norm, wn);
    r.max_w_norm = std::max(r.max_w_norm, wn);
    su += u;
    su2 += u * u;
    ++cnt;
    if (u <= rig.u_min || u >= rig.u_max) ++at_limit;
    const double e = std::fabs(yd - y_true) * rig.Ts_s;
    ps.iae += e;
    r.iae += e;
    if (std::isfinite(y_meas)) {
      ps.iae_measured += std::fabs(yd - y_meas) * rig.Ts_s;
      r.iae_measured += std::fabs(yd - y_meas) * rig.Ts_s;
    }
    if (is_fault(res.status)) ++ps.faults;
    for (std::size_t i = 0; i < s.recovery_events_s.size(); ++i) {
      const double te = s.recovery_events_s[i];
      if (first_in[i] < 0 && t >= te && t < te + s.recovery_window_s && std::fabs(yd - y_true) < s.recovery_band) first_in[i] = t;
    }

    Eigen::Matrix<double, 1, 1> uu;
    uu(0) = u;
    x = integrate_zoh(plant, x, uu, rig.Ts_s, rig.substeps);
    const double t_next = double(k + 1) * rig.Ts_s;
    while (next_dist < s.disturbances.size() && s.disturbances[next_dist].t_s <= t_next + 1e-9) {
      x(s.disturbances[next_dist].state_index) += s.disturbances[next_dist].delta;
      plant.project(x);
      ++next_dist;
    }
  }
  flush(s.duration_s);
  for (std::size_t i = 0; i < s.recovery_events_s.size(); ++i)
    r.recovery_s.push_back(first_in[i] < 0 ? s.recovery_window_s : first_in[i] - s.recovery_events_s[i]);
  return r;
}

/// One of the paper's benchmarks (1 or 2) as a schedule: 800 s, one period.
inline Schedule benchmark(int which) {
  const auto sc = paper::benchmark<double>(which);
  Schedule s;
  s.duration_s = sc.duration_s;
  s.period_s = sc.duration_s;
  s.reference = sc.reference[0].steps;
  s.disturbances = sc.disturbances;
  std::stable_sort(s.disturbances.begin(), s.disturbances.end(), [](const auto& a, const auto& b) { return a.t_s < b.t_s; });
  return s;
}

/// The soak schedule: the reference cycles through 15, 10, 17, 22, 13 cm; an unreachable
/// reference (40 cm in the 30 cm tank) and a stuck sensor (NaN for 60 s) at fixed times:
///  - hours = 1 (CI): changes every 5 min, unreachable 20-30 min, stuck sensor at 45 min,
///    statistics per 10 min;
///  - hours = 24: changes every 20 min, unreachable during hour 12, stuck sensor at 18 h,
///    statistics per hour.
/// Recovery is measured after the reference becomes reachable (back to 15 cm) and after the
/// sensor returns.
inline Schedule soak_schedule(int hours) {
  Schedule s;
  s.duration_s = 3600.0 * hours;
  s.period_s = hours == 1 ? 600.0 : 3600.0;
  const double change_s = hours == 1 ? 300.0 : 1200.0;
  const double unreach0 = hours == 1 ? 1200.0 : 12 * 3600.0;
  const double unreach1 = hours == 1 ? 1800.0 : 13 * 3600.0;
  const double stuck0 = hours == 1 ? 2700.0 : 18 * 3600.0;
  const double levels[] = {15, 10, 17, 22, 13};
  int i = 0;
  for (double t = 0; t < s.duration_s; t += change_s, ++i) {
    double v = levels[i % 5];
    if (t >= unreach0 && t < unreach1) v = 40;
    if (t == unreach1) v = 15;
    s.reference.push_back({t, v});
  }
  s.stuck_sensor.push_back({stuck0, stuck0 + 60});
  s.recovery_events_s = {unreach1, stuck0 + 60};
  return s;
}

}  // namespace nanfsmc::soak
