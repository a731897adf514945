// SPDX-License-Identifier: BSD-3-Clause
// The study engine: runs as data, deterministic rows whatever the threads or the batch split,
// error rows for bad specs, streaming metrics equal to the metrics of the recorded trace.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <thread>
#include <utility>

#include "nanfsmc/simulation.hpp"
#include "nanfsmc/studies/engine.hpp"
#include "nanfsmc/studies/paper.hpp"
#include "nanfsmc/studies/params.hpp"

using namespace nanfsmc;
using namespace nanfsmc::studies;

namespace {
/// Every metric of two rows equal to the bit (NaN == NaN), wall time excepted.
void expect_same_row(const RunRow& a, const RunRow& b) {
  ASSERT_EQ(a.error, b.error);
  const auto ma = a.metrics(), mb = b.metrics();
  ASSERT_EQ(ma.size(), mb.size());
  for (std::size_t i = 0; i < ma.size(); ++i) {
    ASSERT_EQ(ma[i].first, mb[i].first);
    if (ma[i].first == "wall_s") continue;
    if (std::isnan(ma[i].second)) EXPECT_TRUE(std::isnan(mb[i].second)) << ma[i].first;
    else EXPECT_EQ(ma[i].second, mb[i].second) << ma[i].first;
  }
}

std::vector<RunSpec> mixed_specs() {
  std::vector<RunSpec> s;
  for (const char* c : {"nanfsmc", "ansmc", "pid"})
    for (int seed : {1, 2}) {
      RunSpec r;
      r.controller = c;
      r.scenario = "benchmark2";
      r.set("rig.seed", seed).set("scenario.time_scale", 0.25);
      s.push_back(r);
    }
  RunSpec q;
  q.plant = "quadruple_tank_minimum_phase";
  q.controller = "nanfsmc";
  q.scenario = "benchmark";
  q.set("scenario.time_scale", 0.1);
  s.push_back(q);
  RunSpec d;
  d.plant = "dc_motor_arm";
  d.controller = "pid";
  d.scenario = "benchmark";
  d.set("scenario.time_scale", 0.25);
  s.push_back(d);
  return s;
}
}  // namespace

TEST(Engine, SameRowsOnOneAndTwoThreadsAndInAnyBatchSplit) {
  const auto specs = mixed_specs();
  BatchOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = run_batch(specs, one);
  const auto b = run_batch(specs, two);
  std::vector<RunRow> c;
  for (std::size_t i = 0; i < specs.size(); i += 3) {  // batches of 3, in reverse order of submission
    std::vector<RunSpec> part(specs.begin() + long(i), specs.begin() + long(std::min(i + 3, specs.size())));
    for (auto& r : run_batch(part, two)) c.push_back(std::move(r));
  }
  ASSERT_EQ(a.size(), specs.size());
  for (std::size_t i = 0; i < specs.size(); ++i) {
    ASSERT_TRUE(a[i].ok()) << a[i].error;
    expect_same_row(a[i], b[i]);
    expect_same_row(a[i], c[i]);
  }
}

TEST(Engine, ABadSpecGivesAnErrorRowNamingTheParameterAndTheRestComplete) {
  auto specs = mixed_specs();
  RunSpec bad;
  bad.set("controller.rho", 0.0);
  specs.insert(specs.begin() + 1, bad);
  RunSpec unknown;
  unknown.set("plant.C3", 0.5);
  specs.push_back(unknown);
  RunSpec wrap;
  wrap.set("rig.substeps", 4294967297.0);
  specs.push_back(wrap);
  RunSpec frac;
  frac.set("rig.seed", 1.5);
  specs.push_back(frac);
  const auto rows = run_batch(specs);
  EXPECT_NE(rows[1].error.find("rho"), std::string::npos) << rows[1].error;
  EXPECT_NE(rows[1].error.find("= 0"), std::string::npos) << rows[1].error;
  EXPECT_NE(rows[rows.size() - 3].error.find("C3"), std::string::npos) << rows[rows.size() - 3].error;
  EXPECT_NE(rows[rows.size() - 2].error.find("substeps"), std::string::npos) << rows[rows.size() - 2].error;
  EXPECT_NE(rows[rows.size() - 1].error.find("seed"), std::string::npos) << rows[rows.size() - 1].error;
  for (std::size_t i = 0; i < rows.size() - 3; ++i)
    if (i != 1) {
      EXPECT_TRUE(rows[i].ok()) << i << ": " << rows[i].error;
    }
}

TEST(Engine, UnknownKindsAreErrorsThatListTheValidOnes) {
  RunSpec s;
  s.plant = "boiler";
  EXPECT_NE(run(s).error.find("coupled_tank"), std::string::npos);
  s = RunSpec{};
  s.controller = "lqr";
  EXPECT_NE(run(s).error.find("nanfsmc, ansmc, pid"), std::string::npos);
  s = RunSpec{};
  s.scenario = "benchmark3";
  EXPECT_NE(run(s).error.find("benchmark1, benchmark2"), std::string::npos);
  s = RunSpec{};
  s.set("Q_inv", 0.1);
  EXPECT_NE(run(s).error.find("section"), std::string::npos);
}

TEST(Engine, StreamingMetricsEqualTheMetricsOfTheRecordedTrace) {
  for (const char* c : {"nanfsmc", "pid"}) {
    RunSpec s = paper_spec(c, 2, 1.75, 0.55, 3);
    s.keep_trace = true;
    const auto row = run(s);
    ASSERT_TRUE(row.ok()) << row.error;
    const auto& tr = row.trace;
    const auto truth = error_indices(tr.t_s, tr.reference, tr.output_true);
    const auto meas = error_indices(tr.t_s, tr.reference, tr.output_measured);
    EXPECT_EQ(row.channels[0].truth.IAE, truth.IAE);
    EXPECT_EQ(row.channels[0].truth.ITAE, truth.ITAE);
    EXPECT_EQ(row.channels[0].measured.MAE, meas.MAE);
    EXPECT_EQ(row.channels[0].measured.ISE, meas.ISE);
    EXPECT_EQ(row.tv[0], total_variation(tr.command));
    const auto tt = transients(tr.t_s, tr.reference, tr.output_true, {0, 200, 300, 400, 500, 600}, 0.5, tr.command);
    ASSERT_EQ(tt.size(), row.channels[0].transients.size());
    for (std::size_t j = 0; j < tt.size(); ++j) {
      const auto& a = tt[j];
      const auto& b = row.channels[0].transients[j];
      EXPECT_EQ(a.t_event_s, b.t_event_s);
      EXPECT_EQ(a.peak, b.peak);
      EXPECT_EQ(a.trough, b.trough);
      if (std::isnan(a.settling_s)) EXPECT_TRUE(std::isnan(b.settling_s));
      else EXPECT_EQ(a.settling_s, b.settling_s);
      EXPECT_EQ(a.total_variation_command, b.total_variation_command);
    }
    // a spec without keep_trace records nothing and gives the same metrics
    s.keep_trace = false;
    const auto lean = run(s);
    EXPECT_EQ(lean.trace.size(), 0u);
    expect_same_row(row, lean);
  }
}

TEST(Engine, CancelledBatchesMarkTheRowsNotRun) {
  std::atomic<bool> cancel{true};
  BatchOptions o;
  o.cancel = &cancel;
  const auto rows = run_batch(mixed_specs(), o);
  for (const auto& r : rows) EXPECT_EQ(r.error, "cancelled");
}

TEST(Engine, CancelStopsARunInsideItsClosedLoop) {
  // one run of 8e8 samples (Ts 1 us; minutes of work) and one of 1e9 RK4 sub-steps in its first
  // sample: the flag, set 0.2 s in, reaches inside each within a sub-step
  for (const auto& [key, value] : {std::pair<const char*, double>{"rig.Ts_s", 1e-6}, {"rig.substeps", 1e9}}) {
    RunSpec s;
    s.plant = "coupled_tank";
    s.controller = "pid";
    s.scenario = "benchmark1";
    s.set(key, Value(value));
    std::atomic<bool> cancel{false};
    BatchOptions o;
    o.threads = 1;
    o.cancel = &cancel;
    const auto t0 = std::chrono::steady_clock::now();
    std::thread flag([&cancel] {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      cancel = true;
    });
    const auto rows = run_batch({s}, o);
    flag.join();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].error, "cancelled") << key;
    EXPECT_LT(wall, 1.0) << key;
  }
}

TEST(PaperStudy, NanfsmcIaeBelowAnsmcOnBothBenchmarks) {
  const auto runs = reproduce(paper::kCalibratedDelay_s, paper::kCalibratedNoiseStd_cm, {1, 2, 3}, false);
  for (int b = 0; b < 2; ++b) {
    const auto& n = runs[std::size_t(b) * 3 + 0];
    const auto& a = runs[std::size_t(b) * 3 + 1];
    ASSERT_EQ(n.controller, "NANFSMC");
    ASSERT_EQ(a.controller, "ANSMC");
    EXPECT_LT(n.IAE.mean, a.IAE.mean) << "benchmark " << b + 1;
    for (std::size_t s = 0; s < n.runs.size(); ++s)
      EXPECT_LT(n.runs[s].channels[0].measured.IAE, a.runs[s].channels[0].measured.IAE) << "benchmark " << b + 1 << " seed " << s + 1;
    // and on the true level, where sensor noise does not enter the index
    EXPECT_LT(n.runs[0].channels[0].truth.IAE, a.runs[0].channels[0].truth.IAE) << "benchmark " << b + 1;
  }
}

TEST(PaperStudy, CalibrationStillLandsOnThePreset) {
  // The neighbourhood of the preset inside the standard grid (same seeds): the preset must be the
  // minimum there, as it is on the whole grid (examples/02_paper_reproduction).
  CalibrationGrid g;
  g.delay_s = {paper::kCalibratedDelay_s - 0.25, paper::kCalibratedDelay_s, paper::kCalibratedDelay_s + 0.25};
  g.noise_std = {paper::kCalibratedNoiseStd_cm - 0.05, paper::kCalibratedNoiseStd_cm, paper::kCalibratedNoiseStd_cm + 0.05};
  g.seeds = CalibrationGrid::standard().seeds;
  const auto cal = calibrate(g);
  EXPECT_NEAR(cal.best.delay_s, paper::kCalibratedDelay_s, 1e-12);
  EXPECT_NEAR(cal.best.noise_std, paper::kCalibratedNoiseStd_cm, 1e-12);
}

TEST(PaperStudy, TraceCarriesThePlantUnitsAndPidLeavesTheSmcColumnsZero) {
  RunSpec s = paper_spec("pid", 1, 1.75, 0.55, 1);
  s.keep_trace = true;
  const auto pid = run(s);
  EXPECT_EQ(pid.trace.output_unit, "cm");
  EXPECT_EQ(pid.trace.input_unit, "V");
  for (std::size_t k = 0; k < pid.trace.size(); ++k) {
    ASSERT_EQ(pid.trace.u_hat[k], 0.0);
    ASSERT_EQ(pid.trace.u_sd[k], 0.0);
    ASSERT_EQ(pid.trace.S[k], 0.0);
    ASSERT_EQ(pid.trace.delta_bar[k], 0.0);
  }
  s.controller = "nanfsmc";
  const auto nanf = run(s);
  double du = 0;
  for (std::size_t k = 0; k < nanf.trace.size(); ++k) du += std::fabs(nanf.trace.u_hat[k]);
  EXPECT_GT(du, 0.0);
  EXPECT_TRUE(std::isnan(pid.max_abs_w));
  EXPECT_GT(nanf.max_abs_w, 0.0);
}

// An integer field takes any value of its type exactly (a seed is any uint64: 2^60 and 2^60 + 1 are
// one double), refuses one outside it naming the range, and reads back exactly; a bool is refused
// by every field but a flag.
TEST(FieldValues, IntegersExactlyAndBoolsOnlyForFlags) {
  const auto& t = rig_fields();
  RigConfig<double> r;
  for (const std::uint64_t seed : {std::uint64_t(1) << 60, (std::uint64_t(1) << 60) + 1, ~std::uint64_t(0)}) {
    ASSERT_EQ(t.set(r, "seed", Value::exact(seed)), "");
    EXPECT_EQ(r.seed, seed);
    const Value back = t.find("seed")->get(r, 0);
    EXPECT_TRUE(back.is_integer && !back.negative);
    EXPECT_EQ(back.magnitude, seed);
  }
  const std::string neg = t.set(r, "seed", Value::exact(1, true));
  EXPECT_NE(neg.find("out of range: -1 (0..18446744073709551615)"), std::string::npos) << neg;
  EXPECT_NE(t.set(r, "seed", 18446744073709551616.0).find("out of range"), std::string::npos);  // 2^64 wrapped to 0
  EXPECT_EQ(r.seed, ~std::uint64_t(0));                                                         // untouched
  EXPECT_NE(t.set(r, "substeps", Value::exact(std::uint64_t(1) << 31)).find("out of range"), std::string::npos);
  const std::string b = t.set(r, "delay_s", Value(true));
  EXPECT_NE(b.find("delay_s = true: must be a number, got a bool"), std::string::npos) << b;
  EXPECT_NE(t.set(r, "seed", Value(true)).find("got a bool"), std::string::npos);
  auto p = paper::nanfsmc<double>();
  EXPECT_EQ(adaptive_fields<paper::NanfsmcController<double>>().set(p, "clip_normalized", Value(true)), "");
  EXPECT_TRUE(p.surface.clip_normalized);

  RunSpec a, c;  // the engine runs each exactly: distinct seeds, distinct noise
  for (RunSpec* s : {&a, &c}) {
    s->controller = "pid";
    s->set("rig.noise_std", 0.1).set("scenario.time_scale", 0.01);
  }
  a.set("rig.seed", Value::exact(std::uint64_t(1) << 60));
  c.set("rig.seed", Value::exact((std::uint64_t(1) << 60) + 1));
  const auto rows = run_batch({a, c});
  ASSERT_TRUE(rows[0].ok() && rows[1].ok()) << rows[0].error << rows[1].error;
  EXPECT_NE(rows[0].get("iae_measured"), rows[1].get("iae_measured"));
}
