// Cost of one control step (Google Benchmark). Compare as ratios within one run; quote medians:
//   build/benchmarks/bench_step --benchmark_repetitions=9 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <nanfsmc/simulation.hpp>

using namespace nanfsmc;

template <typename Controller, typename Scalar>
static void run_steps(benchmark::State& state, Controller& c) {
  Scalar y = 0;
  for (auto _ : state) {
    const auto r = c.step(Scalar(10), y, Scalar(0.01));
    y += Scalar(0.01) * (Scalar(0.3) * r.command - Scalar(0.02) * y);
    benchmark::DoNotOptimize(r);
  }
}

static void BM_NanfsmcStep_double(benchmark::State& s) { paper::NanfsmcController<double> c(paper::nanfsmc<double>()); run_steps<decltype(c), double>(s, c); }
static void BM_NanfsmcStep_float(benchmark::State& s) { paper::NanfsmcController<float> c(paper::nanfsmc<float>()); run_steps<decltype(c), float>(s, c); }
static void BM_AnsmcStep_double(benchmark::State& s) { paper::AnsmcController<double> c(paper::ansmc<double>()); run_steps<decltype(c), double>(s, c); }
static void BM_PidStep_double(benchmark::State& s) { Pid<double> c(paper::pid<double>(1)); run_steps<decltype(c), double>(s, c); }
static void BM_TsTable_double(benchmark::State& s) {
  TsGainTable<double, 16> t(paper::fuzzy_table<double>());
  double e = 0;
  for (auto _ : s) { benchmark::DoNotOptimize(t.evaluate(e)); e = e > 5 ? -5 : e + 0.37; }
}
static void BM_Benchmark2_closed_loop(benchmark::State& s) {  // a whole 800 s run (80 000 samples)
  const CoupledTank<double> plant;
  for (auto _ : s) {
    paper::NanfsmcController<double> c(paper::nanfsmc<double>());
    auto tr = run_closed_loop(plant, c, paper::benchmark2<double>(), paper::calibrated_rig<double>());
    benchmark::DoNotOptimize(tr.t_s.data());
  }
}
BENCHMARK(BM_NanfsmcStep_double);
BENCHMARK(BM_NanfsmcStep_float);
BENCHMARK(BM_AnsmcStep_double);
BENCHMARK(BM_PidStep_double);
BENCHMARK(BM_TsTable_double);
BENCHMARK(BM_Benchmark2_closed_loop)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
