// SPDX-License-Identifier: BSD-3-Clause
// The paper reproduction on the study engine, and its tables (see paper.hpp).
#include "nanfsmc/studies/paper.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "nanfsmc/presets/paper.hpp"
#include "nanfsmc/presets/paper_tables.hpp"
#include "nanfsmc/sim/trace_csv.hpp"
#include "nanfsmc/studies/io.hpp"

namespace nanfsmc::studies {

namespace {
const char* const kControllers[3] = {"nanfsmc", "ansmc", "pid"};
const char* const kNames[3] = {"NANFSMC", "ANSMC", "PID"};

/// Runs specs with the study's progress counter.
std::vector<RunRow> run_counted(const std::vector<RunSpec>& specs, const BatchOptions& base, std::size_t& done,
                                std::size_t total, const std::function<void(std::size_t, std::size_t)>& progress) {
  BatchOptions o = base;
  const std::size_t offset = done;
  if (progress) o.on_done = [&, offset](std::size_t d) { progress(offset + d, total); };
  auto rows = run_batch(specs, o);
  done += specs.size();
  for (const auto& r : rows)
    if (!r.ok()) throw std::runtime_error("paper study: " + r.error);
  return rows;
}
}  // namespace

CalibrationGrid CalibrationGrid::standard() {
  CalibrationGrid g;
  for (int i = 0; i <= 12; ++i) g.delay_s.push_back(0.25 * i);
  for (int i = 0; i <= 12; ++i) g.noise_std.push_back(0.05 * i);
  g.seeds = {1, 2};
  return g;
}
CalibrationGrid CalibrationGrid::quick() { return {{0.0, 1.0, 2.0, 3.0}, {0.0, 0.1, 0.2}, {1}}; }

double calibration_objective(const std::array<double, 7>& mae) {
  double s = 0;
  for (int k = 0; k < 7; ++k) {
    const double r = std::log(mae[std::size_t(k)] / paper::kTable3[std::size_t(k)].MAE);
    s += r * r;
  }
  return s / 7.0;
}

std::vector<CalibrationPoint> CalibrationResult::best_points(std::size_t n) const {
  auto pts = points;
  std::stable_sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.objective < b.objective; });
  pts.resize(std::min(n, pts.size()));
  return pts;
}

RunSpec paper_spec(const std::string& controller, int benchmark, double delay_s, double noise_std, std::uint64_t seed,
                   int pid_case) {
  RunSpec s;
  s.plant = "coupled_tank";
  s.controller = controller;
  s.scenario = benchmark == 1 ? "benchmark1" : "benchmark2";
  s.set("rig.delay_s", delay_s).set("rig.noise_std", noise_std).set("rig.seed", double(seed));
  if (controller == "pid" && pid_case != 1) {
    const auto& g = paper::kPidCases[std::size_t(pid_case - 1)];
    s.set("controller.kp", g[0]).set("controller.ki", g[1]).set("controller.kd", g[2]);
  }
  return s;
}

namespace {
std::vector<RunSpec> calibration_specs(const CalibrationGrid& grid) {
  std::vector<RunSpec> specs;
  for (double d : grid.delay_s)
    for (double n : grid.noise_std)
      for (int k = 1; k <= 7; ++k)
        for (auto seed : grid.seeds) specs.push_back(paper_spec("pid", 1, d, n, seed, k));
  return specs;
}

CalibrationResult calibration_from_rows(const CalibrationGrid& grid, const std::vector<RunRow>& rows) {
  CalibrationResult res;
  res.grid = grid;
  const std::size_t nd = grid.delay_s.size(), nn = grid.noise_std.size(), ns = grid.seeds.size();
  res.points.resize(nd * nn);
  for (std::size_t p = 0; p < nd * nn; ++p) {
    auto& pt = res.points[p];
    pt.delay_s = grid.delay_s[p / nn];
    pt.noise_std = grid.noise_std[p % nn];
    for (std::size_t k = 0; k < 7; ++k) {
      double m = 0, a = 0;
      for (std::size_t s = 0; s < ns; ++s) {
        const auto& ch = rows[(p * 7 + k) * ns + s].channels.at(0);
        m += ch.measured.MAE;
        a += ch.measured.IAE;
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

std::vector<RunSpec> reproduction_specs(double delay_s, double noise_std, const std::vector<std::uint64_t>& seeds,
                                        bool keep_first_trace) {
  std::vector<RunSpec> specs;
  for (int cfg = 0; cfg < 6; ++cfg)
    for (std::size_t s = 0; s < seeds.size(); ++s) {
      specs.push_back(paper_spec(kControllers[cfg % 3], cfg / 3 + 1, delay_s, noise_std, seeds[s]));
      specs.back().keep_trace = keep_first_trace && s == 0;
    }
  return specs;
}

std::vector<BenchmarkRuns> reproduction_from_rows(std::vector<RunRow> rows, std::size_t ns) {
  std::vector<BenchmarkRuns> out(6);
  for (std::size_t cfg = 0; cfg < 6; ++cfg) {
    auto& b = out[cfg];
    b.benchmark = int(cfg / 3) + 1;
    b.controller = kNames[cfg % 3];
    std::vector<double> iae, mae, itae, ise, tv;
    for (std::size_t s = 0; s < ns; ++s) {
      b.runs.push_back(std::move(rows[cfg * ns + s]));
      const auto& m = b.runs.back().channels.at(0).measured;
      iae.push_back(m.IAE);
      mae.push_back(m.MAE);
      itae.push_back(m.ITAE);
      ise.push_back(m.ISE);
      tv.push_back(b.runs.back().tv.at(0));
    }
    b.IAE = spread(iae);
    b.MAE = spread(mae);
    b.ITAE = spread(itae);
    b.ISE = spread(ise);
    b.TV = spread(tv);
  }
  return out;
}
}  // namespace

CalibrationResult calibrate(const CalibrationGrid& grid, const BatchOptions& options) {
  const auto specs = calibration_specs(grid);
  std::size_t done = 0;
  return calibration_from_rows(grid, run_counted(specs, options, done, specs.size(), {}));
}

Spread spread(const std::vector<double>& v) {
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

std::vector<BenchmarkRuns> reproduce(double delay_s, double noise_std, const std::vector<std::uint64_t>& seeds,
                                     bool keep_first_trace, const BatchOptions& options) {
  std::size_t done = 0;
  const auto specs = reproduction_specs(delay_s, noise_std, seeds, keep_first_trace);
  return reproduction_from_rows(run_counted(specs, options, done, specs.size(), {}), seeds.size());
}

std::vector<std::pair<std::string, std::vector<std::pair<std::string, Value>>>> nanfsmc_option_variants() {
  return {{"faithful (paper preset)", {}},
          {"boundary layer phi = 0.02 in Eq. (28)", {{"controller.boundary_layer", 0.02}}},
          {"freeze adaptation when saturated", {{"controller.freeze_adaptation_when_saturated", 1.0}}},
          {"derivative filter tau = 0.3 s", {{"controller.derivative_tau_s", 0.3}}}};
}

namespace {
/// What decides a spec's row: everything but keep_trace. The engine is deterministic (every random
/// number comes from rig.seed), so two specs with the same key give the same row.
std::string spec_key(const RunSpec& s) {
  std::string k = s.plant + '|' + s.controller + '|' + s.scenario;
  for (const auto& [name, v] : s.params) k += '|' + name + '=' + (v.is_word ? v.word : format("%.17g", v.number));
  return k;
}

/// The study's runs, each made once. The parts of the study overlap: the sensitivity's PID runs on
/// benchmark 1 are calibration runs, its best point is the reproduction's, the faithful option is
/// the reproduction's NANFSMC, PID case 1 with its trace is the reproduction's PID. A spec whose key
/// ran before (with a trace if it asks for one) takes that row; the others run in one batch. With
/// `dry` nothing runs: only the runs that would be made are counted (paper_study_runs).
class RunOnce {
 public:
  RunOnce(const BatchOptions& base, std::size_t total, std::function<void(std::size_t, std::size_t)> progress, bool dry = false)
      : base_(base), total_(total), progress_(std::move(progress)), dry_(dry) {}

  std::vector<RunRow> run(const std::vector<RunSpec>& specs) {
    std::vector<RunSpec> todo;
    std::map<std::string, std::size_t> queued;  // key -> index in todo
    for (const auto& s : specs) {
      const std::string k = spec_key(s);
      const auto c = rows_.find(k);
      if (c != rows_.end() && (!s.keep_trace || c->second.has_trace)) continue;
      const auto q = queued.find(k);
      if (q != queued.end()) {
        todo[q->second].keep_trace = todo[q->second].keep_trace || s.keep_trace;
        continue;
      }
      queued.emplace(k, todo.size());
      todo.push_back(s);
    }
    ran_ += todo.size();
    if (dry_) {
      for (const auto& s : todo) rows_[spec_key(s)].has_trace = s.keep_trace;
      return {};
    }
    BatchOptions o = base_;
    const std::size_t offset = done_;
    if (progress_) o.on_done = [this, offset](std::size_t d) { progress_(offset + d, total_); };
    auto fresh = run_batch(todo, o);
    done_ += todo.size();
    for (std::size_t i = 0; i < todo.size(); ++i) {
      if (!fresh[i].ok()) throw std::runtime_error("paper study: " + fresh[i].error);
      rows_[spec_key(todo[i])] = {std::move(fresh[i]), todo[i].keep_trace};
    }
    std::vector<RunRow> out;
    out.reserve(specs.size());
    for (const auto& s : specs) {
      out.push_back(rows_.at(spec_key(s)).row);
      if (!s.keep_trace) out.back().trace = Trace<double>{};
    }
    return out;
  }
  /// Runs made (or, dry, that would be made) so far.
  std::size_t ran() const { return ran_; }

 private:
  struct Done {
    RunRow row;
    bool has_trace = false;
  };
  BatchOptions base_;
  std::size_t total_ = 0, done_ = 0, ran_ = 0;
  std::function<void(std::size_t, std::size_t)> progress_;
  bool dry_ = false;
  std::map<std::string, Done> rows_;
};

/// Steps 2-4 of the study at the calibrated point `best` and the sensitivity points `valley`.
struct Plan {
  std::vector<RunSpec> predictions;  ///< reproduction_specs over seeds, then PID cases 1..7 (seed 1, traces)
  std::vector<RunSpec> sensitivity;  ///< per valley point, reproduction_specs over seeds 1, 2
  std::vector<RunSpec> options;      ///< per variant, NANFSMC on benchmark 1 then 2 over seeds
};
Plan plan(const CalibrationPoint& best, const std::vector<CalibrationPoint>& valley, const std::vector<std::uint64_t>& seeds) {
  Plan p;
  p.predictions = reproduction_specs(best.delay_s, best.noise_std, seeds, true);
  for (int k = 1; k <= 7; ++k) {
    p.predictions.push_back(paper_spec("pid", 1, best.delay_s, best.noise_std, 1, k));
    p.predictions.back().keep_trace = true;
  }
  for (const auto& pt : valley) {
    const auto s = reproduction_specs(pt.delay_s, pt.noise_std, {1, 2}, false);
    p.sensitivity.insert(p.sensitivity.end(), s.begin(), s.end());
  }
  const std::size_t ns = seeds.size();
  for (const auto& v : nanfsmc_option_variants())
    for (std::size_t j = 0; j < 2 * ns; ++j) {
      auto s = paper_spec("nanfsmc", int(j / ns) + 1, best.delay_s, best.noise_std, seeds[j % ns]);
      for (const auto& kv : v.second) s.params.push_back(kv);
      p.options.push_back(std::move(s));
    }
  return p;
}

std::vector<std::uint64_t> study_seeds(int n) {
  std::vector<std::uint64_t> s;
  for (int i = 1; i <= n; ++i) s.push_back(std::uint64_t(i));
  return s;
}
constexpr std::size_t kSensitivityPoints = 5;
}  // namespace

std::size_t paper_study_runs(const PaperStudyOptions& o) {
  // The overlaps do not depend on where the calibration lands: the best point is always the first
  // of the valley, and the valley's points are distinct grid points. So count on the first ones.
  const auto grid = o.quick ? CalibrationGrid::quick() : CalibrationGrid::standard();
  RunOnce count({}, 0, {}, true);
  count.run(calibration_specs(grid));
  std::vector<CalibrationPoint> valley;
  const std::size_t nn = grid.noise_std.size();
  for (std::size_t i = 0; i < std::min(kSensitivityPoints, grid.delay_s.size() * nn); ++i) {
    valley.emplace_back();
    valley.back().delay_s = grid.delay_s[i / nn];
    valley.back().noise_std = grid.noise_std[i % nn];
  }
  const auto p = plan(valley.front(), valley, study_seeds(std::max(o.seeds, 1)));
  count.run(p.predictions);
  count.run(p.sensitivity);
  count.run(p.options);
  return count.ran();
}

PaperStudy run_paper_study(const PaperStudyOptions& o) {
  if (o.seeds < 1) throw std::invalid_argument("paper study: seeds must be >= 1, got " + std::to_string(o.seeds));
  PaperStudy st;
  RunOnce runs(o.batch, paper_study_runs(o), o.progress);
  const auto grid = o.quick ? CalibrationGrid::quick() : CalibrationGrid::standard();

  // 1. calibration on Table III
  st.calibration = calibration_from_rows(grid, runs.run(calibration_specs(grid)));
  const auto& b = st.calibration.best;

  // 2. predictions on the calibrated rig; the seven PID cases once
  st.seeds = study_seeds(o.seeds);
  const auto valley = st.calibration.best_points(kSensitivityPoints);
  const auto p = plan(b, valley, st.seeds);
  auto rows = runs.run(p.predictions);
  st.pid_cases.assign(std::make_move_iterator(rows.end() - 7), std::make_move_iterator(rows.end()));
  rows.resize(rows.size() - 7);
  st.runs = reproduction_from_rows(std::move(rows), st.seeds.size());

  // 3. sensitivity: the same predictions at the 5 best calibration points, seeds 1-2
  rows = runs.run(p.sensitivity);
  for (std::size_t i = 0; i < valley.size(); ++i) {
    std::vector<RunRow> part(std::make_move_iterator(rows.begin() + long(i * 12)),
                             std::make_move_iterator(rows.begin() + long((i + 1) * 12)));
    st.sensitivity.emplace_back(valley[i], reproduction_from_rows(std::move(part), 2));
  }

  // 4. options beyond the paper, next to the faithful NANFSMC
  const auto variants = nanfsmc_option_variants();
  const std::size_t ns = st.seeds.size();
  rows = runs.run(p.options);
  for (std::size_t i = 0; i < variants.size(); ++i) {
    VariantResult vr;
    vr.name = variants[i].first;
    for (std::size_t j = 0; j < 2 * ns; ++j) {
      const auto& r = rows[i * 2 * ns + j];
      vr.IAE[j / ns] += r.channels.at(0).measured.IAE / double(ns);
      vr.TV[j / ns] += r.tv.at(0) / double(ns);
    }
    st.variants.push_back(vr);
  }
  return st;
}

// ---- rendering ---------------------------------------------------------------------------------

namespace {
std::string pm(const Spread& s, const char* fmt) {
  char a[64], b[64];
  std::snprintf(a, sizeof a, fmt, s.mean);
  std::snprintf(b, sizeof b, fmt, s.std);
  return std::string(a) + " ± " + b;
}
const paper::PublishedIndices* published(int bench) { return bench == 1 ? paper::kTable4.data() : paper::kTable5.data(); }
}  // namespace

std::string tables_markdown(const PaperStudy& st) {
  std::string o;
  const auto& grid = st.calibration.grid;
  const auto& b = st.calibration.best;
  const int n_seeds = int(st.seeds.size());
  o += "# NANFSMC paper reproduction\n\n";
  o += "## Rig calibration on Table III (PID cases only)\n\n";
  o += format("Grid: delay %g..%g s (%zu values), noise sigma %g..%g cm (%zu values), seeds %zu; objective = mean over the 7 "
              "cases of ln(MAE_ours/MAE_paper)^2 on benchmark 1.\n\n",
              grid.delay_s.front(), grid.delay_s.back(), grid.delay_s.size(), grid.noise_std.front(), grid.noise_std.back(),
              grid.noise_std.size(), grid.seeds.size());
  o += format("**Calibrated rig: transport delay = %.2f s, sensor noise sigma = %.2f cm** (objective %.4f; C1 = C2 = 0.55, Ts = 0.01 s)\n\n",
              b.delay_s, b.noise_std, b.objective);
  o += "### Table III: PID cases (benchmark 1)\n\n";
  o += "| case | kp | ki | kd | MAE ours [cm] | MAE paper | IAE ours [cm s] | IAE paper | IAE ratio to case 1, ours | paper |\n";
  o += "|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < 7; ++k) {
    const auto& g = paper::kPidCases[k];
    o += format("| %zu | %g | %g | %g | %.3f | %.3f | %.1f | %.3f | %.3f | %.3f |\n", k + 1, g[0], g[1], g[2], b.mae[k],
                paper::kTable3[k].MAE, b.iae[k], paper::kTable3[k].IAE, b.iae[k] / b.iae[0],
                paper::kTable3[k].IAE / paper::kTable3[0].IAE);
  }
  const char* names[3] = {"IAE", "MAE", "ITAE"};
  for (int bench = 1; bench <= 2; ++bench) {
    const auto* pub = published(bench);
    o += format("\n## Table %s: benchmark %d%s (%d seeds, mean ± std; indices on the measured level)\n\n", bench == 1 ? "IV" : "V",
                bench, bench == 2 ? " with disturbances at 300 s and 500 s" : "", n_seeds);
    o += "| index | NANFSMC ours | NANFSMC paper | ANSMC ours | ANSMC paper | PID ours | PID paper |\n|---|---|---|---|---|---|---|\n";
    const auto* r = &st.runs[std::size_t(bench - 1) * 3];
    o += format("| IAE [cm s] | %s | %.4f | %s | %.4f | %s | %.4f |\n", pm(r[0].IAE, "%.1f").c_str(), pub[0].IAE,
                pm(r[1].IAE, "%.1f").c_str(), pub[1].IAE, pm(r[2].IAE, "%.1f").c_str(), pub[2].IAE);
    o += format("| MAE [cm] | %s | %.4f | %s | %.4f | %s | %.4f |\n", pm(r[0].MAE, "%.4f").c_str(), pub[0].MAE,
                pm(r[1].MAE, "%.4f").c_str(), pub[1].MAE, pm(r[2].MAE, "%.4f").c_str(), pub[2].MAE);
    o += format("| ITAE [cm s²] | %s | %.4g | %s | %.4g | %s | %.4g |\n", pm(r[0].ITAE, "%.4g").c_str(), pub[0].ITAE,
                pm(r[1].ITAE, "%.4g").c_str(), pub[1].ITAE, pm(r[2].ITAE, "%.4g").c_str(), pub[2].ITAE);
    o += format("| ISE [cm² s] | %s | - | %s | - | %s | - |\n", pm(r[0].ISE, "%.1f").c_str(), pm(r[1].ISE, "%.1f").c_str(),
                pm(r[2].ISE, "%.1f").c_str());
    o += format("| TV(u) [V] | %s | - | %s | - | %s | - |\n", pm(r[0].TV, "%.0f").c_str(), pm(r[1].TV, "%.0f").c_str(),
                pm(r[2].TV, "%.0f").c_str());
    o += "\nImprovement of NANFSMC (100 (other - NANFSMC) / other, on the means):\n\n";
    o += "| index | vs ANSMC ours | vs ANSMC paper | vs PID ours | vs PID paper |\n|---|---|---|---|---|\n";
    const double ours[3][3] = {{r[0].IAE.mean, r[0].MAE.mean, r[0].ITAE.mean},
                               {r[1].IAE.mean, r[1].MAE.mean, r[1].ITAE.mean},
                               {r[2].IAE.mean, r[2].MAE.mean, r[2].ITAE.mean}};
    const double theirs[3][3] = {{pub[0].IAE, pub[0].MAE, pub[0].ITAE}, {pub[1].IAE, pub[1].MAE, pub[1].ITAE},
                                 {pub[2].IAE, pub[2].MAE, pub[2].ITAE}};
    for (int i = 0; i < 3; ++i)
      o += format("| %s | %.1f %% | %.1f %% | %.1f %% | %.1f %% |\n", names[i], improvement_pct(ours[0][i], ours[1][i]),
                  improvement_pct(theirs[0][i], theirs[1][i]), improvement_pct(ours[0][i], ours[2][i]),
                  improvement_pct(theirs[0][i], theirs[2][i]));
    int wins = 0;
    for (int s = 0; s < n_seeds; ++s)
      wins += r[0].runs[std::size_t(s)].channels.at(0).measured.IAE < r[1].runs[std::size_t(s)].channels.at(0).measured.IAE;
    o += format("\nNANFSMC IAE below ANSMC's on %d of %d seeds.\n", wins, n_seeds);

    o += format("\n### Transients, benchmark %d (seed 1, true level; band ±%.1f cm)\n\n", bench, st.settling_band);
    o += "| event t [s] | target [cm] | controller | peak ours [cm] | peak paper | trough ours [cm] | trough paper | settling ours [s] | settling paper |\n";
    o += "|---|---|---|---|---|---|---|---|---|\n";
    for (int c = 0; c < 3; ++c)
      for (const auto& t : r[c].runs[0].channels.at(0).transients) {
        const paper::PublishedTransient* pt = nullptr;
        for (const auto& p : paper::kTransients)
          if (p.benchmark == bench && p.t_event_s == t.t_event_s && p.controller == c) pt = &p;
        std::string pk = "-", tg = "-", stl = "-";
        if (pt) {
          pk = format("%.1f", pt->peak);
          tg = format("%.1f", pt->trough);
          stl = format("%s%.0f", pt->at_least ? ">" : "", pt->settling_s);
        }
        const std::string sv = std::isnan(t.settling_s) ? std::string("not settled") : format("%.1f", t.settling_s);
        o += format("| %.0f | %.0f | %s | %.2f | %s | %.2f | %s | %s | %s |\n", t.t_event_s, t.target, r[c].controller.c_str(),
                    t.peak, pk.c_str(), t.trough, tg.c_str(), sv.c_str(), stl.c_str());
      }
  }

  o += format("\n## Sensitivity to the calibration (the %zu best grid points, seeds 1-2, IAE mean)\n\n", st.sensitivity.size());
  o += "| delay [s] | noise sigma [cm] | objective | B1 NANFSMC | B1 ANSMC | B1 PID | B2 NANFSMC | B2 ANSMC | B2 PID |\n";
  o += "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [p, rr] : st.sensitivity)
    o += format("| %.2f | %.2f | %.4f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n", p.delay_s, p.noise_std, p.objective,
                rr[0].IAE.mean, rr[1].IAE.mean, rr[2].IAE.mean, rr[3].IAE.mean, rr[4].IAE.mean, rr[5].IAE.mean);

  o += format("\n## NANFSMC options beyond the paper (calibrated rig, seeds 1-%d, means)\n\n", n_seeds);
  o += "| variant | B1 IAE | B1 TV(u) [V] | B2 IAE | B2 TV(u) [V] |\n|---|---|---|---|---|\n";
  for (const auto& v : st.variants)
    o += format("| %s | %.1f | %.0f | %.1f | %.0f |\n", v.name.c_str(), v.IAE[0], v.TV[0], v.IAE[1], v.TV[1]);
  return o;
}

std::string tables_csv(const PaperStudy& st) {
  std::string o = "table,benchmark,controller,index,ours_mean,ours_std,ours_min,ours_max,paper\n";
  const char* names[3] = {"IAE", "MAE", "ITAE"};
  for (int bench = 1; bench <= 2; ++bench) {
    const auto* pub = published(bench);
    const auto* r = &st.runs[std::size_t(bench - 1) * 3];
    for (int c = 0; c < 3; ++c) {
      const Spread* sp[3] = {&r[c].IAE, &r[c].MAE, &r[c].ITAE};
      const double theirs[3] = {pub[c].IAE, pub[c].MAE, pub[c].ITAE};
      for (int i = 0; i < 3; ++i)
        o += format("%s,%d,%s,%s,%.6g,%.6g,%.6g,%.6g,%.6g\n", bench == 1 ? "IV" : "V", bench, r[c].controller.c_str(), names[i],
                    sp[i]->mean, sp[i]->std, sp[i]->min, sp[i]->max, theirs[i]);
    }
  }
  return o;
}

std::string calibration_csv(const PaperStudy& st) {
  std::string o = "delay_s,noise_std_cm,objective";
  for (int k = 1; k <= 7; ++k) o += format(",mae_case%d_cm", k);
  o += "\n";
  for (const auto& p : st.calibration.points) {
    o += format("%g,%g,%.6g", p.delay_s, p.noise_std, p.objective);
    for (double m : p.mae) o += format(",%.6g", m);
    o += "\n";
  }
  return o;
}

std::vector<std::string> write_paper_study(const PaperStudy& st, const std::string& out_dir) {
  std::vector<std::string> written;
  make_directories(out_dir + "/traces");
  auto text = [&](const std::string& name, const std::string& s) {
    write_text_file(out_dir + "/" + name, s);
    written.push_back(out_dir + "/" + name);
  };
  text("tables.md", tables_markdown(st));
  text("tables.csv", tables_csv(st));
  text("calibration.csv", calibration_csv(st));
  // The traces (13 x 80 000 rows) on every core: formatting the numbers is most of the writing.
  std::vector<std::pair<std::string, const Trace<double>*>> traces;
  for (const auto& b : st.runs)
    traces.emplace_back("benchmark" + std::to_string(b.benchmark) + "_" + b.controller + ".csv", &b.runs.at(0).trace);
  for (std::size_t k = 0; k < st.pid_cases.size(); ++k) traces.emplace_back("pid_case" + std::to_string(k + 1) + ".csv", &st.pid_cases[k].trace);
  std::vector<std::string> errors(traces.size());
  parallel_for(traces.size(), [&](std::size_t i) {
    try {
      write_file_atomically(out_dir + "/traces/" + traces[i].first,
                            [&](const std::string& tmp) { return write_trace_csv(*traces[i].second, tmp); });
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
  });
  for (const auto& e : errors)
    if (!e.empty()) throw std::runtime_error(e);
  for (const auto& t : traces) written.push_back(out_dir + "/traces/" + t.first);
  return written;
}

}  // namespace nanfsmc::studies
