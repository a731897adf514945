#pragma once
// The paper reproduction as library functions (used by examples/02_paper_reproduction and by
// the Python module, so both print the same numbers):
//  1. run one controller on one benchmark of the virtual rig -> indices, transients, trace;
//  2. calibrate the rig's transport delay and sensor noise on the PID results of Table III alone
//     (all seven Table II cases) by a grid search;
//  3. run NANFSMC, ANSMC and PID case 1 on both benchmarks of the calibrated rig over seeds.
// Desktop code (threads, vectors); the control step itself stays in core/.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "nanfsmc/metrics/error_indices.hpp"
#include "nanfsmc/metrics/transients.hpp"
#include "nanfsmc/presets/paper.hpp"
#include "nanfsmc/presets/paper_tables.hpp"
#include "nanfsmc/sim/closed_loop.hpp"

namespace nanfsmc::study {

enum class ControllerKind { nanfsmc = 0, ansmc = 1, pid = 2 };

inline const char* name(ControllerKind k) {
  switch (k) {
    case ControllerKind::nanfsmc: return "NANFSMC";
    case ControllerKind::ansmc: return "ANSMC";
    default: return "PID";
  }
}

struct RunOptions {
  MetricSignal metric_signal = MetricSignal::measured;  ///< indices on the sensor signal, as on a rig
  double settling_band = 0.5;                        ///< +-band for settling / recovery times
  bool keep_trace = false;
};

struct RunResult {
  ErrorIndices indices;        ///< on opts.metric_signal
  ErrorIndices indices_truth;  ///< on the true level
  std::vector<Transient> transients;  ///< per event, on the true level
  double total_variation_command = 0;
  Trace<double> trace;         ///< empty unless keep_trace
};

/// Reference-step and disturbance times of a scenario (the segments of `transients`).
inline std::vector<double> event_times(const Scenario<double>& s) {
  std::vector<double> t;
  for (const auto& st : s.reference.at(0).steps) t.push_back(st.t_s);
  for (const auto& d : s.disturbances) t.push_back(d.t_s);
  std::sort(t.begin(), t.end());
  return t;
}

inline RunResult summarize(const Trace<double>& tr, const Scenario<double>& sc, const RunOptions& opts) {
  RunResult r;
  const auto& y = opts.metric_signal == MetricSignal::measured ? tr.output_measured : tr.output_true;
  r.indices = error_indices(tr.t_s, tr.reference, y);
  r.indices_truth = error_indices(tr.t_s, tr.reference, tr.output_true);
  r.transients = transients(tr.t_s, tr.reference, tr.output_true, event_times(sc), opts.settling_band, tr.command);
  r.total_variation_command = total_variation(tr.command);
  return r;
}

/// One run of any SISO controller (configured by the caller) on paper benchmark 1 or 2.
template <typename Controller>
RunResult run_controller(Controller& controller, int benchmark, const RigConfig<double>& rig, const RunOptions& opts = {}) {
  const CoupledTank<double> plant(paper::coupled_tank<double>());
  const auto sc = paper::benchmark<double>(benchmark);
  Trace<double> tr = run_closed_loop(plant, controller, sc, rig);
  RunResult r = summarize(tr, sc, opts);
  if (opts.keep_trace) r.trace = std::move(tr);
  return r;
}

/// One run with the paper preset of `kind` (PID: Table II case `pid_case`).
inline RunResult run(ControllerKind kind, int benchmark, const RigConfig<double>& rig, int pid_case = 1,
                     const RunOptions& opts = {}) {
  switch (kind) {
    case ControllerKind::nanfsmc: { paper::NanfsmcController<double> c(paper::nanfsmc<double>()); return run_controller(c, benchmark, rig, opts); }
    case ControllerKind::ansmc: { paper::AnsmcController<double> c(paper::ansmc<double>()); return run_controller(c, benchmark, rig, opts); }
    default: { Pid<double> c(paper::pid<double>(pid_case)); return run_controller(c, benchmark, rig, opts); }
  }
}

/// Runs f(i) for i in [0, n) on up to `threads` threads (0 = hardware concurrency).
inline void parallel_for(std::size_t n, const std::function<void(std::size_t)>& f, unsigned threads = 0) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(n, 1)));
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&, t] { for (std::size_t i = t; i < n; i += threads) f(i); });
  for (auto& th : pool) th.join();
}

// ---- calibration -----------------------------------------------------------------------------

struct CalibrationGrid {
  std::vector<double> delay_s;
  std::vector<double> noise_std;
  std::vector<std::uint64_t> seeds;
  /// The default grid: delay 0..3 s step 0.25 s, noise 0..0.6 cm step 0.05 cm, seeds 1, 2.
  static CalibrationGrid standard() {
    CalibrationGrid g;
    for (int i = 0; i <= 12; ++i) g.delay_s.push_back(0.25 * i);
    for (int i = 0; i <= 12; ++i) g.noise_std.push_back(0.05 * i);
    g.seeds = {1, 2};
    return g;
  }
  /// The quick grid (`--quick`): delay 0, 1, 2, 3 s, noise 0, 0.1, 0.2 cm, seed 1.
  static CalibrationGrid quick() { return {{0.0, 1.0, 2.0, 3.0}, {0.0, 0.1, 0.2}, {1}}; }
};

struct CalibrationPoint {
  double delay_s = 0, noise_std = 0;
  std::array<double, 7> mae{};  ///< PID cases 1..7, mean over seeds, benchmark 1
  std::array<double, 7> iae{};
  double objective = 0;
};

/// Objective (documented in README): mean over the seven Table II cases of
///   ln(MAE_ours / MAE_paper)^2
/// on benchmark 1. MAE [cm] is the one index whose scale the paper states unambiguously; matching
/// all seven cases fits both the level (noise mostly) and the pattern across gains (delay mostly).
inline double calibration_objective(const std::array<double, 7>& mae) {
  double s = 0;
  for (int k = 0; k < 7; ++k) {
    const double r = std::log(mae[k] / paper::kTable3[k].MAE);
    s += r * r;
  }
  return s / 7.0;
}

struct CalibrationResult {
  CalibrationPoint best;
  std::vector<CalibrationPoint> points;  ///< every grid point, in grid order (delay major)
};

inline CalibrationResult calibrate(const CalibrationGrid& grid, unsigned threads = 0,
                                   const std::function<void(std::size_t, std::size_t)>& progress = {}) {
  CalibrationResult res;
  const std::size_t nd = grid.delay_s.size(), nn = grid.noise_std.size(), ns = grid.seeds.size();
  res.points.resize(nd * nn);
  const std::size_t jobs = nd * nn * 7 * ns;
  std::vector<double> mae(jobs), iae(jobs);
  std::atomic<std::size_t> done{0};
  parallel_for(jobs, [&](std::size_t j) {
    const std::size_t s = j % ns, k = (j / ns) % 7, p = j / (ns * 7);
    const auto rig = paper::rig<double>(grid.delay_s[p / nn], grid.noise_std[p % nn], grid.seeds[s]);
    const auto r = run(ControllerKind::pid, 1, rig, int(k) + 1);
    mae[j] = r.indices.MAE;
    iae[j] = r.indices.IAE;
    if (progress) progress(++done, jobs);  // approximate under threads; display only
  }, threads);
  for (std::size_t p = 0; p < nd * nn; ++p) {
    auto& pt = res.points[p];
    pt.delay_s = grid.delay_s[p / nn];
    pt.noise_std = grid.noise_std[p % nn];
    for (int k = 0; k < 7; ++k) {
      double m = 0, a = 0;
      for (std::size_t s = 0; s < ns; ++s) {
        m += mae[(p * 7 + k) * ns + s];
        a += iae[(p * 7 + k) * ns + s];
      }
      pt.mae[k] = m / double(ns);
      pt.iae[k] = a / double(ns);
    }
    pt.objective = calibration_objective(pt.mae);
  }
  res.best = *std::min_element(res.points.begin(), res.points.end(),
                               [](const auto& a, const auto& b) { return a.objective < b.objective; });
  return res;
}

/// The n best grid points, best first (the calibration valley, for sensitivity checks).
inline std::vector<CalibrationPoint> best_points(const CalibrationResult& cal, std::size_t n) {
  auto pts = cal.points;
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.objective < b.objective; });
  pts.resize(std::min(n, pts.size()));
  return pts;
}

// ---- reproduction ----------------------------------------------------------------------------

struct Spread {
  double mean = 0, std = 0, min = 0, max = 0;
};
inline Spread spread(const std::vector<double>& v) {
  Spread s;
  if (v.empty()) return s;
  double m = 0;
  for (double x : v) m += x;
  m /= double(v.size());
  double q = 0;
  for (double x : v) q += (x - m) * (x - m);
  s.mean = m;
  s.std = v.size() > 1 ? std::sqrt(q / double(v.size() - 1)) : 0.0;
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  return s;
}

struct BenchmarkRuns {
  int benchmark = 1;
  ControllerKind controller = ControllerKind::nanfsmc;
  std::vector<RunResult> runs;  ///< one per seed (trace kept for the first seed only)
  Spread IAE, MAE, ITAE, ISE, TV;
};

/// Runs NANFSMC, ANSMC and PID case 1 on benchmarks 1 and 2 of `rig` for every seed.
/// Result order: benchmark 1 {NANFSMC, ANSMC, PID}, then benchmark 2 {...}.
inline std::vector<BenchmarkRuns> reproduce(const RigConfig<double>& rig, const std::vector<std::uint64_t>& seeds,
                                            const RunOptions& opts = {}, unsigned threads = 0) {
  std::vector<BenchmarkRuns> out(6);
  const std::size_t ns = seeds.size();
  std::vector<RunResult> all(6 * ns);
  parallel_for(6 * ns, [&](std::size_t j) {
    const std::size_t cfg = j / ns, s = j % ns;
    auto r = rig;
    r.seed = seeds[s];
    RunOptions o = opts;
    o.keep_trace = opts.keep_trace && s == 0;
    all[j] = run(static_cast<ControllerKind>(cfg % 3), int(cfg / 3) + 1, r, 1, o);
  }, threads);
  for (std::size_t cfg = 0; cfg < 6; ++cfg) {
    auto& b = out[cfg];
    b.benchmark = int(cfg / 3) + 1;
    b.controller = static_cast<ControllerKind>(cfg % 3);
    std::vector<double> iae, mae, itae, ise, tv;
    for (std::size_t s = 0; s < ns; ++s) {
      b.runs.push_back(std::move(all[cfg * ns + s]));
      const auto& m = b.runs.back().indices;
      iae.push_back(m.IAE); mae.push_back(m.MAE); itae.push_back(m.ITAE); ise.push_back(m.ISE);
      tv.push_back(b.runs.back().total_variation_command);
    }
    b.IAE = spread(iae); b.MAE = spread(mae); b.ITAE = spread(itae); b.ISE = spread(ise); b.TV = spread(tv);
  }
  return out;
}

/// Improvement of a over b in percent: 100 (b - a) / b (the paper's "improvement of NANFSMC").
inline double improvement_pct(double a, double b) { return 100.0 * (b - a) / b; }

// ---- options beyond the paper -----------------------------------------------------------------

struct NanfsmcVariant {
  std::string name;
  paper::NanfsmcController<double>::Params params;
};

/// NANFSMC options beyond the paper, each next to the faithful preset (the first entry).
inline std::vector<NanfsmcVariant> nanfsmc_option_variants() {
  std::vector<NanfsmcVariant> v;
  v.push_back({"faithful (paper preset)", paper::nanfsmc<double>()});
  v.push_back({"boundary layer phi = 0.02 in Eq. (28)", paper::nanfsmc<double>()});
  v.back().params.smc.boundary_layer = 0.02;
  v.push_back({"freeze adaptation when saturated", paper::nanfsmc<double>()});
  v.back().params.freeze_adaptation_when_saturated = true;
  v.push_back({"derivative filter tau = 0.3 s", paper::nanfsmc<double>()});
  v.back().params.derivative.tau_s = 0.3;
  return v;
}

struct VariantResult {
  std::string name;
  /// [benchmark - 1] -> mean over seeds of IAE [cm s] and of TV(u) [V]
  std::array<double, 2> IAE{}, TV{};
};

/// Runs every variant on both benchmarks of `rig` for every seed.
inline std::vector<VariantResult> compare_variants(const std::vector<NanfsmcVariant>& variants, const RigConfig<double>& rig,
                                                   const std::vector<std::uint64_t>& seeds, unsigned threads = 0) {
  std::vector<VariantResult> out;
  const std::size_t ns = seeds.size();
  for (const auto& v : variants) {
    std::vector<RunResult> res(2 * ns);
    parallel_for(res.size(), [&](std::size_t j) {
      paper::NanfsmcController<double> c(v.params);
      auto r = rig;
      r.seed = seeds[j % ns];
      res[j] = run_controller(c, int(j / ns) + 1, r);
    }, threads);
    VariantResult vr;
    vr.name = v.name;
    for (std::size_t j = 0; j < res.size(); ++j) {
      vr.IAE[j / ns] += res[j].indices.IAE / double(ns);
      vr.TV[j / ns] += res[j].total_variation_command / double(ns);
    }
    out.push_back(vr);
  }
  return out;
}

}  // namespace nanfsmc::study
