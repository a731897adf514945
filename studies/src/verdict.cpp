// SPDX-License-Identifier: BSD-3-Clause
// The verdict study on the study engine (see verdict.hpp).
#include "nanfsmc/studies/verdict.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "nanfsmc/presets/paper.hpp"
#include "nanfsmc/presets/paper_tables.hpp"
#include "nanfsmc/studies/io.hpp"
#include "nanfsmc/studies/paper.hpp"

namespace nanfsmc::studies {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kLevelTolerance_cm = 0.5;  // reading a level off Figs. 11-12
constexpr double kRatioTolerance = 0.05;    // ln-ratio tolerance of an IAE ratio
constexpr double kOvershootTolerance_cm = 0.2;

// Spec layout per (point, seed): PID cases 1..7 on B1, PID case 1 on B2, then (with the
// controllers) NANFSMC B1, B2, ANSMC B1, B2.
constexpr std::size_t kPidSpecs = 8, kControllerSpecs = 4;

struct EventSet {
  int benchmark;
  std::vector<double> t, next;
};
const EventSet& settling_events(int benchmark) {
  static const EventSet b1{1, {200, 400, 600}, {400, 600, 800}}, b2{2, {300, 500}, {400, 600}};
  return benchmark == 1 ? b1 : b2;
}

const Transient* find_event(const RunRow& r, double t) {
  for (const auto& tr : r.channels.at(0).transients)
    if (std::fabs(tr.t_event_s - t) < 1e-6) return &tr;
  return nullptr;
}

ControllerOutcome outcome(const RunRow& r, int benchmark) {
  ControllerOutcome o;
  o.iae_measured = r.channels.at(0).measured.IAE;
  o.iae_true = r.channels.at(0).truth.IAE;
  const auto& ev = settling_events(benchmark);
  double s = 0;
  for (std::size_t j = 0; j < ev.t.size(); ++j) {
    const Transient* tr = find_event(r, ev.t[j]);
    const double len = ev.next[j] - ev.t[j];
    s += tr && std::isfinite(tr->settling_s) ? std::min(tr->settling_s, len) : len;
    if (benchmark == 2 && tr) o.overshoot_after_disturbance = std::max(o.overshoot_after_disturbance, tr->overshoot);
  }
  o.settling_s = s / double(ev.t.size());
  return o;
}

void accumulate(ControllerOutcome& a, const ControllerOutcome& b, double w) {
  a.iae_measured += w * b.iae_measured;
  a.iae_true += w * b.iae_true;
  a.settling_s += w * b.settling_s;
  a.overshoot_after_disturbance += w * b.overshoot_after_disturbance;
}

RunSpec with_extra(RunSpec s, const ParamList& extra) {
  for (const auto& kv : extra) s.params.push_back(kv);
  return s;
}

std::vector<RunSpec> point_specs(const RigPoint& p, std::uint64_t seed, bool with_controllers) {
  std::vector<RunSpec> v;
  for (int k = 1; k <= 7; ++k) v.push_back(with_extra(paper_spec("pid", 1, p.delay_s, p.noise_std, seed, k), p.extra));
  v.push_back(with_extra(paper_spec("pid", 2, p.delay_s, p.noise_std, seed, 1), p.extra));
  if (with_controllers)
    for (const char* c : {"nanfsmc", "ansmc"})
      for (int b = 1; b <= 2; ++b) v.push_back(with_extra(paper_spec(c, b, p.delay_s, p.noise_std, seed), p.extra));
  return v;
}

std::vector<RunRow> run_checked(const std::vector<RunSpec>& specs, const BatchOptions& o) {
  auto rows = run_batch(specs, o);
  for (const auto& r : rows)
    if (!r.ok()) throw std::runtime_error("verdict study: " + r.error);
  return rows;
}

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string fmt_num(double x) {
  if (std::isnan(x)) return "nan";
  return format("%.6g", x);
}
}  // namespace

const char* reading_name(int reading) {
  static const char* const n[kReadings] = {"mae_cm", "iae_cm_s", "scale_free"};
  return reading >= 0 && reading < kReadings ? n[reading] : "?";
}

std::string RigPoint::label() const {
  std::string s = format("delay %.2f s, sigma %.2f cm", delay_s, noise_std);
  for (const auto& [k, v] : extra) s += ", " + k + " = " + (v.is_word ? v.word : format("%g", v.number));
  return s;
}

VerdictGrid VerdictGrid::standard() {
  VerdictGrid g;
  for (int i = 0; i <= 12; ++i) g.delay_s.push_back(0.25 * i);
  for (int i = 0; i <= 12; ++i) g.noise_std.push_back(0.05 * i);
  g.seeds = {1, 2, 3};
  return g;
}
VerdictGrid VerdictGrid::tiny() { return {{1.0, 2.0}, {0.2, 0.5}, {1, 2}, {}}; }

bool Regions::in_region(int reading, std::size_t i) const {
  const auto& r = region[std::size_t(reading)];
  return std::find(r.begin(), r.end(), i) != r.end();
}

std::array<QuotedLevel, 10> quoted_pid_levels() {
  std::array<QuotedLevel, 10> q{};
  std::size_t n = 0;
  for (const auto& t : paper::kTransients) {
    if (t.controller != 2) continue;
    q.at(n++) = {t.benchmark, t.t_event_s, true, t.peak};
    q.at(n++) = {t.benchmark, t.t_event_s, false, t.trough};
  }
  return q;
}

double reading_objective(int reading, const std::array<double, 7>& mae, const std::array<double, 7>& iae,
                         const std::array<double, 10>& levels, double* levels_term, double* ratios_term) {
  double s = 0;
  if (reading == int(Reading::mae_cm) || reading == int(Reading::iae_cm_s)) {
    for (std::size_t k = 0; k < 7; ++k) {
      const double ours = reading == 0 ? mae[k] : iae[k];
      const double theirs = reading == 0 ? paper::kTable3[k].MAE : paper::kTable3[k].IAE;
      const double r = std::log(ours / theirs);
      s += r * r;
    }
    return s / 7.0;
  }
  const auto q = quoted_pid_levels();
  double lt = 0, rt = 0;
  for (std::size_t j = 0; j < q.size(); ++j) {
    const double d = (levels[j] - q[j].value) / kLevelTolerance_cm;
    lt += d * d;
  }
  lt /= double(q.size());
  for (std::size_t k = 1; k < 7; ++k) {
    const double r = std::log((iae[k] / iae[0]) / (paper::kTable3[k].IAE / paper::kTable3[0].IAE)) / kRatioTolerance;
    rt += r * r;
  }
  rt /= 6.0;
  if (levels_term) *levels_term = lt;
  if (ratios_term) *ratios_term = rt;
  return 0.5 * lt + 0.5 * rt;
}

Regions calibrate_readings(const VerdictGrid& grid, bool with_controllers, const BatchOptions& options) {
  if (grid.delay_s.empty() || grid.noise_std.empty() || grid.seeds.empty())
    throw std::invalid_argument("verdict study: the grid needs at least one delay, noise level and seed");
  const std::size_t nd = grid.delay_s.size(), nn = grid.noise_std.size(), ns = grid.seeds.size();
  const std::size_t per = kPidSpecs + (with_controllers ? kControllerSpecs : 0);
  std::vector<RunSpec> specs;
  specs.reserve(nd * nn * ns * per);
  for (std::size_t p = 0; p < nd * nn; ++p)
    for (auto seed : grid.seeds) {
      const RigPoint rp{grid.delay_s[p / nn], grid.noise_std[p % nn], grid.extra};
      auto v = point_specs(rp, seed, with_controllers);
      specs.insert(specs.end(), v.begin(), v.end());
    }
  const auto rows = run_checked(specs, options);
  const auto q = quoted_pid_levels();

  Regions res;
  res.grid = grid;
  res.points.resize(nd * nn);
  std::array<std::vector<double>, kReadings> ses;
  for (std::size_t p = 0; p < nd * nn; ++p) {
    auto& pt = res.points[p];
    pt.rig = {grid.delay_s[p / nn], grid.noise_std[p % nn], grid.extra};
    pt.has_controllers = with_controllers;
    std::array<std::vector<double>, kReadings> per_seed;
    const double w = 1.0 / double(ns);
    for (std::size_t s = 0; s < ns; ++s) {
      const RunRow* r = &rows[(p * ns + s) * per];
      std::array<double, 7> mae{}, iae{};
      std::array<double, 10> lv{};
      for (std::size_t k = 0; k < 7; ++k) {
        mae[k] = r[k].channels.at(0).measured.MAE;
        iae[k] = r[k].channels.at(0).measured.IAE;
      }
      for (std::size_t j = 0; j < q.size(); ++j) {
        const Transient* tr = find_event(r[q[j].benchmark == 1 ? 0 : 7], q[j].t_event_s);
        lv[j] = tr ? (q[j].peak ? tr->peak : tr->trough) : kNaN;
      }
      for (std::size_t k = 0; k < 7; ++k) {
        pt.mae[k] += w * mae[k];
        pt.iae[k] += w * iae[k];
      }
      for (std::size_t j = 0; j < q.size(); ++j) pt.levels[j] += w * lv[j];
      for (int m = 0; m < kReadings; ++m) {
        double lt = 0, rt = 0;
        per_seed[std::size_t(m)].push_back(reading_objective(m, mae, iae, lv, &lt, &rt));
        if (m == int(Reading::scale_free)) {
          pt.levels_term += w * lt;
          pt.ratios_term += w * rt;
        }
      }
      if (with_controllers) {
        accumulate(pt.pid[0], outcome(r[0], 1), w);
        accumulate(pt.pid[1], outcome(r[7], 2), w);
        accumulate(pt.nanfsmc[0], outcome(r[8], 1), w);
        accumulate(pt.nanfsmc[1], outcome(r[9], 2), w);
        accumulate(pt.ansmc[0], outcome(r[10], 1), w);
        accumulate(pt.ansmc[1], outcome(r[11], 2), w);
      }
    }
    for (int m = 0; m < kReadings; ++m) {
      const auto sp = spread(per_seed[std::size_t(m)]);
      pt.objective[std::size_t(m)] = sp.mean;
      pt.se[std::size_t(m)] = ns > 1 ? sp.std / std::sqrt(double(ns)) : 0.0;
      ses[std::size_t(m)].push_back(pt.se[std::size_t(m)]);
    }
    pt.best_case = int(std::min_element(pt.iae.begin(), pt.iae.end()) - pt.iae.begin()) + 1;
  }
  for (int m = 0; m < kReadings; ++m) {
    const auto mi = std::size_t(m);
    res.best[mi] = std::size_t(std::min_element(res.points.begin(), res.points.end(),
                                                [&](const auto& a, const auto& b) { return a.objective[mi] < b.objective[mi]; }) -
                               res.points.begin());
    res.seed_noise[mi] = median(ses[mi]);
    const double limit = res.points[res.best[mi]].objective[mi] + 2.0 * std::sqrt(2.0) * res.seed_noise[mi];
    for (std::size_t p = 0; p < res.points.size(); ++p)
      if (res.points[p].objective[mi] <= limit) res.region[mi].push_back(p);
  }
  return res;
}

std::vector<EffectSpec> standard_effects() {
  return {
      {"coloured noise", "rig.noise_tau_s", {0.3, 1.0, 3.0}, {}},
      {"sensor low-pass (amplifier)", "rig.sensor_tau_s", {0.3, 1.0, 3.0}, {}},
      {"ADC quantization", "rig.quantization", {0.1, 0.2}, {}},
      {"pump lag", "rig.pump_tau_s", {0.5, 2.0}, {}},
      {"pump dead zone", "rig.pump_dead_zone", {0.3, 0.8}, {}},
      {"noise grows with the pump's flow", "rig.noise_per_command", {0.05, 0.1}, {}},
      {"noise grows with the level", "rig.noise_per_output", {0.01, 0.02}, {}},
  };
}

namespace {
VerdictGrid effect_grid(bool quick) {
  if (quick) return {{1.0, 2.0}, {0.2, 0.5}, {1, 2}, {}};
  VerdictGrid g;
  for (int i = 0; i <= 7; ++i) g.delay_s.push_back(0.75 + 0.25 * i);
  for (int i = 2; i <= 6; ++i) g.noise_std.push_back(0.1 * i);
  g.seeds = {1, 2};
  return g;
}

std::vector<PlantCell> plant_map(const RigPoint& at, const std::vector<std::uint64_t>& seeds, bool quick,
                                 const BatchOptions& o) {
  std::vector<double> cs = quick ? std::vector<double>{0.7, 1.3} : std::vector<double>{0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3};
  std::vector<double> ks = quick ? std::vector<double>{0.8, 1.2} : std::vector<double>{0.8, 0.9, 1.0, 1.1, 1.2};
  std::vector<PlantCell> cells;
  for (double c1 : cs)
    for (double c2 : cs) cells.push_back({c1, c2, 1.0, {}, {}, {}});
  for (double kp : ks)
    for (double c2 : cs) cells.push_back({1.0, c2, kp, {}, {}, {}});
  const auto plant = paper::coupled_tank<double>();
  std::vector<RunSpec> specs;
  for (const auto& c : cells)
    for (auto seed : seeds)
      for (const char* ctl : {"nanfsmc", "ansmc", "pid"})
        for (int b = 1; b <= 2; ++b) {
          auto s = with_extra(paper_spec(ctl, b, at.delay_s, at.noise_std, seed), at.extra);
          s.set("plant.C1", plant.C1 * c.C1_scale).set("plant.C2", plant.C2 * c.C2_scale);
          s.set("plant.Kp_cm3_s_V", plant.Kp_cm3_s_V * c.Kp_scale);
          specs.push_back(std::move(s));
        }
  const auto rows = run_checked(specs, o);
  const double w = 1.0 / double(seeds.size());
  std::size_t i = 0;
  for (auto& c : cells)
    for (std::size_t s = 0; s < seeds.size(); ++s)
      for (auto* out : {&c.nanfsmc, &c.ansmc, &c.pid})
        for (int b = 1; b <= 2; ++b) accumulate((*out)[std::size_t(b - 1)], outcome(rows[i++], b), w);
  return cells;
}

std::vector<SteadyState> steady_states(const std::vector<RigPoint>& rigs, const std::vector<std::uint64_t>& seeds,
                                       const BatchOptions& o) {
  std::vector<SteadyState> out(rigs.size());
  std::vector<RunSpec> specs;
  for (const auto& r : rigs)
    for (auto seed : seeds)
      for (const char* ctl : {"nanfsmc", "ansmc"}) {
        auto s = with_extra(paper_spec(ctl, 2, r.delay_s, r.noise_std, seed), r.extra);
        s.set("rig.record_every", 10);
        s.keep_trace = true;
        specs.push_back(std::move(s));
      }
  const std::size_t chunk = 32;
  const double w = 1.0 / double(seeds.size());
  for (std::size_t b = 0; b < specs.size(); b += chunk) {
    const std::vector<RunSpec> part(specs.begin() + long(b), specs.begin() + long(std::min(specs.size(), b + chunk)));
    const auto rows = run_checked(part, o);
    for (std::size_t j = 0; j < rows.size(); ++j) {
      const std::size_t i = b + j, rig = i / (2 * seeds.size());
      const bool nan = i % 2 == 0;
      const auto& tr = rows[j].trace;
      double db = 0, band = 0, band_true = 0;
      std::size_t n = 0;
      for (std::size_t k = 0; k < tr.t_s.size(); ++k) {
        if (tr.t_s[k] < 780.0) continue;
        db += tr.delta_bar[k];
        band = std::max(band, std::fabs(tr.reference[k] - tr.output_measured[k]));
        band_true = std::max(band_true, std::fabs(tr.reference[k] - tr.output_true[k]));
        ++n;
      }
      db /= double(std::max<std::size_t>(n, 1));
      auto& ss = out[rig];
      (nan ? ss.delta_bar_nanfsmc : ss.delta_bar_ansmc) += w * db;
      (nan ? ss.band_nanfsmc : ss.band_ansmc) += w * band;
      (nan ? ss.band_true_nanfsmc : ss.band_true_ansmc) += w * band_true;
    }
  }
  return out;
}

double paper_improvement(int bench, int other) {
  const auto& t = bench == 1 ? paper::kTable4 : paper::kTable5;
  return improvement_pct(t[0].IAE, t[std::size_t(other)].IAE);
}

double paper_settling(int bench, int controller) {
  double s = 0;
  int n = 0;
  for (const auto& t : paper::kTransients) {
    if (t.benchmark != bench || t.controller != controller) continue;
    if (bench == 2 && t.t_event_s != 300 && t.t_event_s != 500) continue;
    s += t.settling_s;
    ++n;
  }
  return s / n;
}

std::vector<Claim> judge(const VerdictStudy& st) {
  struct Def {
    std::string text, metric, figure;
    double paper;
    std::function<double(const EvidencePoint&, const SteadyState&)> f;
    double threshold;  // holds where f > threshold
  };
  auto imp = [](const ControllerOutcome& n, const ControllerOutcome& o, bool truth) {
    return truth ? improvement_pct(n.iae_true, o.iae_true) : improvement_pct(n.iae_measured, o.iae_measured);
  };
  std::vector<Def> defs;
  for (int b = 1; b <= 2; ++b)
    for (int other = 1; other <= 2; ++other)
      for (bool truth : {false, true}) {
        const std::string on = other == 1 ? "ANSMC" : "PID";
        defs.push_back({format("NANFSMC IAE below %s's, benchmark %d (%s level)", on.c_str(), b, truth ? "true" : "measured"),
                        "IAE improvement [%]", format("verdict_rig_vs_%s_b%d.png", other == 1 ? "ansmc" : "pid", b),
                        paper_improvement(b, other),
                        [b, other, truth, imp](const EvidencePoint& p, const SteadyState&) {
                          const auto& o = other == 1 ? p.ansmc : p.pid;
                          return imp(p.nanfsmc[std::size_t(b - 1)], o[std::size_t(b - 1)], truth);
                        },
                        0.0});
      }
  for (int b = 1; b <= 2; ++b)
    for (int other = 1; other <= 2; ++other) {
      const std::string on = other == 1 ? "ANSMC" : "PID";
      defs.push_back({format("NANFSMC settles faster than %s, benchmark %d (%s)", on.c_str(), b,
                             b == 1 ? "steps at 200, 400, 600 s" : "disturbances at 300, 500 s"),
                      "mean settling, other - NANFSMC [s]", format("verdict_rig_vs_%s_b%d.png", other == 1 ? "ansmc" : "pid", b),
                      paper_settling(b, other) - paper_settling(b, 0),
                      [b, other](const EvidencePoint& p, const SteadyState&) {
                        const auto& o = other == 1 ? p.ansmc : p.pid;
                        return o[std::size_t(b - 1)].settling_s - p.nanfsmc[std::size_t(b - 1)].settling_s;
                      },
                      0.0});
    }
  defs.push_back({format("NANFSMC: no overshoot after the disturbances (<= %.1f cm)", kOvershootTolerance_cm),
                  "max overshoot after a disturbance, tolerance - NANFSMC [cm]", "verdict_overshoot.png", kOvershootTolerance_cm,
                  [](const EvidencePoint& p, const SteadyState&) {
                    return kOvershootTolerance_cm - p.nanfsmc[1].overshoot_after_disturbance;
                  },
                  0.0});
  defs.push_back({"smaller delta_bar than ANSMC's 0.1 at steady state (780-800 s, benchmark 2)",
                  "0.1 - mean delta_bar of NANFSMC", "-", 0.1 - 0.055,
                  [](const EvidencePoint&, const SteadyState& s) { return s.delta_bar_ansmc - s.delta_bar_nanfsmc; }, 0.0});
  defs.push_back({"smaller steady-state error band than ANSMC (780-800 s, benchmark 2, measured level)",
                  "max abs(e) ANSMC - NANFSMC [cm]", "-", 0.3 - 0.1,
                  [](const EvidencePoint&, const SteadyState& s) { return s.band_ansmc - s.band_nanfsmc; }, 0.0});

  std::vector<Claim> out;
  for (const auto& d : defs) {
    Claim c;
    c.text = d.text;
    c.metric = d.metric;
    c.figure = d.figure;
    c.paper = d.paper;
    c.min = std::numeric_limits<double>::infinity();
    c.max = -c.min;
    std::size_t holds = 0;
    std::vector<std::string> fails, passes;
    for (std::size_t i = 0; i < st.plausible.size(); ++i) {
      const double v = d.f(st.plausible[i].second, st.steady[i]);
      c.min = std::min(c.min, v);
      c.max = std::max(c.max, v);
      if (v > d.threshold) {
        ++holds;
        passes.push_back(st.plausible[i].first.label());
      } else {
        fails.push_back(st.plausible[i].first.label());
      }
    }
    const std::size_t n = st.plausible.size();
    if (holds == n) c.verdict = "holds on every plausible rig";
    else if (holds == 0) c.verdict = "not reproduced";
    else c.verdict = "depends on the rig";
    c.where = format("holds on %zu of %zu", holds, n);
    if (holds != n && holds != 0) {
      const auto& list = holds * 2 < n ? passes : fails;
      c.where += holds * 2 < n ? "; holds at: " : "; fails at: ";
      for (std::size_t j = 0; j < std::min<std::size_t>(list.size(), 4); ++j) c.where += (j ? "; " : "") + list[j];
      if (list.size() > 4) c.where += format("; +%zu more", list.size() - 4);
    }
    out.push_back(c);
  }
  return out;
}
}  // namespace

VerdictStudy run_verdict_study(const VerdictOptions& o) {
  VerdictStudy st;
  auto stage = [&](const char* name, std::size_t done, std::size_t total) {
    if (o.progress) o.progress(name, done, total);
  };
  const std::size_t stages = 5;
  // 1. delay x white noise with the controllers: the readings' regions and the rig map
  stage("calibration (delay x white noise) and rig map", 0, stages);
  st.white = calibrate_readings(o.quick ? VerdictGrid::tiny() : VerdictGrid::standard(), true, o.batch);
  const auto& seeds = st.white.grid.seeds;

  // 2. rig effects, one at a time, in the calibration
  stage("rig effects in the calibration", 1, stages);
  const VerdictGrid eg = effect_grid(o.quick);
  const Regions off = calibrate_readings(eg, false, o.batch);
  auto effects = standard_effects();
  if (o.quick) effects.resize(2);
  for (auto& e : effects) {
    if (o.quick) e.values.resize(1);
    EffectResult er;
    er.effect = e;
    er.by_value.push_back(off);
    for (double v : e.values) {
      VerdictGrid g = eg;
      g.extra = e.fixed;
      g.extra.emplace_back(e.key, v);
      er.by_value.push_back(calibrate_readings(g, false, o.batch));
    }
    for (int m = 0; m < kReadings; ++m) {
      const auto mi = std::size_t(m);
      er.off_objective[mi] = off.points[off.best[mi]].objective[mi];
      er.best_objective[mi] = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < er.by_value.size(); ++j) {
        const auto& r = er.by_value[j];
        const auto& bp = r.points[r.best[mi]];
        if (bp.objective[mi] < er.best_objective[mi]) {
          er.best_objective[mi] = bp.objective[mi];
          er.best_value[mi] = j == 0 ? 0.0 : e.values[j - 1];
          er.best_point[mi] = bp.rig;
          er.best_case[mi] = bp.best_case;
        }
      }
    }
    st.effects.push_back(std::move(er));
  }

  // 3. the plausible rigs: every point of every reading's region, and each effect's best point
  stage("plausible rigs", 2, stages);
  std::set<std::size_t> in_any;
  for (int m = 0; m < kReadings; ++m)
    for (auto i : st.white.region[std::size_t(m)]) in_any.insert(i);
  for (auto i : in_any) st.plausible.emplace_back(st.white.points[i].rig, st.white.points[i]);
  for (const auto& er : st.effects)
    for (int m = 0; m < kReadings; ++m) {
      const auto& rp = er.best_point[std::size_t(m)];
      if (rp.extra.empty() || er.best_value[std::size_t(m)] == 0.0) continue;
      bool seen = false;
      for (const auto& p : st.plausible) seen |= p.first.label() == rp.label();
      if (seen) continue;
      const Regions one = calibrate_readings({{rp.delay_s}, {rp.noise_std}, seeds, rp.extra}, true, o.batch);
      st.plausible.emplace_back(rp, one.points[0]);
    }
  std::vector<RigPoint> rigs;
  for (const auto& p : st.plausible) rigs.push_back(p.first);
  st.steady = steady_states(rigs, seeds, o.batch);

  // 4. plant maps at each reading's best point
  stage("plant maps", 3, stages);
  for (int m = 0; m < kReadings; ++m)
    st.plant_map[std::size_t(m)] =
        plant_map(st.white.points[st.white.best[std::size_t(m)]].rig, std::vector<std::uint64_t>(seeds.begin(),
                                                                                                 seeds.begin() + long(std::min<std::size_t>(2, seeds.size()))),
                  o.quick, o.batch);

  // 5. the claims
  stage("claims", 4, stages);
  st.claims = judge(st);
  stage("done", stages, stages);
  return st;
}

// ---- rendering ---------------------------------------------------------------------------------

namespace {
std::string range_of(const Regions& r, int m) {
  double d0 = 1e9, d1 = -1e9, n0 = 1e9, n1 = -1e9;
  for (auto i : r.region[std::size_t(m)]) {
    d0 = std::min(d0, r.points[i].rig.delay_s);
    d1 = std::max(d1, r.points[i].rig.delay_s);
    n0 = std::min(n0, r.points[i].rig.noise_std);
    n1 = std::max(n1, r.points[i].rig.noise_std);
  }
  return format("delay %.2f-%.2f s, sigma %.2f-%.2f cm", d0, d1, n0, n1);
}

std::string outcome_cols(const std::array<ControllerOutcome, 2>& o) {
  std::string s;
  for (const auto& x : o)
    s += "," + fmt_num(x.iae_measured) + "," + fmt_num(x.iae_true) + "," + fmt_num(x.settling_s) + "," +
         fmt_num(x.overshoot_after_disturbance);
  return s;
}
std::string outcome_header(const char* who) {
  std::string s;
  for (int b = 1; b <= 2; ++b)
    s += format(",%s_b%d_iae_measured,%s_b%d_iae_true,%s_b%d_settling_s,%s_b%d_overshoot_dist", who, b, who, b, who, b, who, b);
  return s;
}
}  // namespace

std::string verdict_markdown(const VerdictStudy& st) {
  std::string o;
  const auto& w = st.white;
  o += "# Verdict study\n\n## Calibration on PID evidence only, under each reading of the paper's indices\n\n";
  o += format("Grid: delay %g..%g s (%zu) x white-noise sigma %g..%g cm (%zu) x seeds %zu; PID cases 1..7 on benchmark 1 "
              "and case 1 on benchmark 2. Region: objective within 2 sqrt(2) x the median seed standard error of the best.\n\n",
              w.grid.delay_s.front(), w.grid.delay_s.back(), w.grid.delay_s.size(), w.grid.noise_std.front(),
              w.grid.noise_std.back(), w.grid.noise_std.size(), w.grid.seeds.size());
  o += "| reading | best point | objective | seed noise (SE) | region size | region span | best PID case at best |\n";
  o += "|---|---|---|---|---|---|---|\n";
  for (int m = 0; m < kReadings; ++m) {
    const auto& b = w.points[w.best[std::size_t(m)]];
    o += format("| %s | %.2f s, %.2f cm | %.4g | %.2g | %zu | %s | %d |\n", reading_name(m), b.rig.delay_s, b.rig.noise_std,
                b.objective[std::size_t(m)], w.seed_noise[std::size_t(m)], w.region[std::size_t(m)].size(),
                range_of(w, m).c_str(), b.best_case);
  }
  o += "\nOverlap of the regions (points in both):\n\n| | mae_cm | iae_cm_s | scale_free |\n|---|---|---|---|\n";
  for (int a = 0; a < kReadings; ++a) {
    o += format("| %s |", reading_name(a));
    for (int b = 0; b < kReadings; ++b) {
      std::size_t n = 0;
      for (auto i : w.region[std::size_t(a)]) n += w.in_region(b, i);
      o += format(" %zu |", n);
    }
    o += "\n";
  }
  o += "\n## Rig effects added to the calibration (one at a time)\n\n";
  o += "Best objective over delay x noise x the effect's values (value 0 = off); grid delay 0.75..2.5 s x sigma 0.2..0.6 cm, seeds 1, 2.\n\n";
  o += "| effect | key | reading | off | with the effect | ratio | value | at | best PID case |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& e : st.effects)
    for (int m = 0; m < kReadings; ++m) {
      const auto mi = std::size_t(m);
      o += format("| %s | %s | %s | %.4g | %.4g | %.2f | %g | %.2f s, %.2f cm | %d |\n", e.effect.name.c_str(), e.effect.key.c_str(),
                  reading_name(m), e.off_objective[mi], e.best_objective[mi], e.best_objective[mi] / e.off_objective[mi],
                  e.best_value[mi], e.best_point[mi].delay_s, e.best_point[mi].noise_std, e.best_case[mi]);
    }
  o += format("\n## The paper's claims on the %zu plausible rigs\n\n", st.plausible.size());
  o += "| claim | metric | paper | ours min | ours max | verdict | where |\n|---|---|---|---|---|---|---|\n";
  for (const auto& c : st.claims)
    o += format("| %s | %s | %.3g | %.3g | %.3g | %s | %s |\n", c.text.c_str(), c.metric.c_str(), c.paper, c.min, c.max,
                c.verdict.c_str(), c.where.c_str());
  return o;
}

std::vector<std::string> write_verdict_study(const VerdictStudy& st, const std::string& dir) {
  make_directories(dir);
  std::vector<std::string> paths;
  auto put = [&](const std::string& name, const std::string& text) {
    write_text_file(dir + "/" + name, text);
    paths.push_back(dir + "/" + name);
  };
  put("verdict.md", verdict_markdown(st));

  auto evidence_header = [] {
    std::string h = "delay_s,noise_std";
    for (int m = 0; m < kReadings; ++m) h += format(",obj_%s,se_%s,in_region_%s", reading_name(m), reading_name(m), reading_name(m));
    h += ",levels_term,ratios_term,best_case";
    for (int k = 1; k <= 7; ++k) h += format(",mae_case%d", k);
    for (int k = 1; k <= 7; ++k) h += format(",iae_case%d", k);
    for (int j = 1; j <= 10; ++j) h += format(",pid_level%d", j);
    return h;
  };
  auto evidence_row = [](const Regions* r, std::size_t i, const EvidencePoint& p) {
    std::string s = fmt_num(p.rig.delay_s) + "," + fmt_num(p.rig.noise_std);
    for (int m = 0; m < kReadings; ++m)
      s += "," + fmt_num(p.objective[std::size_t(m)]) + "," + fmt_num(p.se[std::size_t(m)]) + "," +
           (r ? (r->in_region(m, i) ? "1" : "0") : "");
    s += "," + fmt_num(p.levels_term) + "," + fmt_num(p.ratios_term) + "," + std::to_string(p.best_case);
    for (double x : p.mae) s += "," + fmt_num(x);
    for (double x : p.iae) s += "," + fmt_num(x);
    for (double x : p.levels) s += "," + fmt_num(x);
    return s;
  };

  std::string cal = evidence_header() + outcome_header("nanfsmc") + outcome_header("ansmc") + outcome_header("pid") + "\n";
  for (std::size_t i = 0; i < st.white.points.size(); ++i) {
    const auto& p = st.white.points[i];
    cal += evidence_row(&st.white, i, p) + outcome_cols(p.nanfsmc) + outcome_cols(p.ansmc) + outcome_cols(p.pid) + "\n";
  }
  put("calibration.csv", cal);

  std::string ef = "effect,key,value," + evidence_header() + "\n";
  for (const auto& e : st.effects)
    for (std::size_t j = 0; j < e.by_value.size(); ++j)
      for (std::size_t i = 0; i < e.by_value[j].points.size(); ++i)
        ef += "\"" + e.effect.name + "\"," + e.effect.key + "," + fmt_num(j == 0 ? 0.0 : e.effect.values[j - 1]) + "," +
              evidence_row(&e.by_value[j], i, e.by_value[j].points[i]) + "\n";
  put("effects.csv", ef);

  std::string pm = "reading,delay_s,noise_std,C1_scale,C2_scale,Kp_scale" + outcome_header("nanfsmc") + outcome_header("ansmc") +
                   outcome_header("pid") + "\n";
  for (int m = 0; m < kReadings; ++m) {
    const auto& at = st.white.points[st.white.best[std::size_t(m)]].rig;
    for (const auto& c : st.plant_map[std::size_t(m)])
      pm += std::string(reading_name(m)) + "," + fmt_num(at.delay_s) + "," + fmt_num(at.noise_std) + "," + fmt_num(c.C1_scale) + "," +
            fmt_num(c.C2_scale) + "," + fmt_num(c.Kp_scale) + outcome_cols(c.nanfsmc) + outcome_cols(c.ansmc) + outcome_cols(c.pid) +
            "\n";
  }
  put("plant_map.csv", pm);

  std::string pl = "rig," + evidence_header() + outcome_header("nanfsmc") + outcome_header("ansmc") + outcome_header("pid") +
                   ",delta_bar_nanfsmc,delta_bar_ansmc,band_nanfsmc,band_ansmc,band_true_nanfsmc,band_true_ansmc\n";
  for (std::size_t i = 0; i < st.plausible.size(); ++i) {
    const auto& [rp, p] = st.plausible[i];
    const auto& s = st.steady[i];
    pl += "\"" + rp.label() + "\"," + evidence_row(nullptr, 0, p) + outcome_cols(p.nanfsmc) + outcome_cols(p.ansmc) +
          outcome_cols(p.pid) + "," + fmt_num(s.delta_bar_nanfsmc) + "," + fmt_num(s.delta_bar_ansmc) + "," + fmt_num(s.band_nanfsmc) +
          "," + fmt_num(s.band_ansmc) + "," + fmt_num(s.band_true_nanfsmc) + "," + fmt_num(s.band_true_ansmc) + "\n";
  }
  put("plausible.csv", pl);

  std::string cl = "claim,metric,figure,paper,min,max,verdict,where\n";
  for (const auto& c : st.claims)
    cl += "\"" + c.text + "\",\"" + c.metric + "\"," + c.figure + "," + fmt_num(c.paper) + "," + fmt_num(c.min) + "," + fmt_num(c.max) +
          ",\"" + c.verdict + "\",\"" + c.where + "\"\n";
  put("claims.csv", cl);
  return paths;
}

}  // namespace nanfsmc::studies
