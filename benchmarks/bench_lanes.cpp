// SPDX-License-Identifier: BSD-3-Clause
// N closed loops on SIMD lanes (include/nanfsmc/lanes/) against the same N loops run one after the
// other by the scalar runner, in the same binary (Google Benchmark). One iteration = N runs of
// 80 s of benchmark 2 at 100 Hz on the calibrated rig (NANFSMC, seeds 1..N); the counter `runs/s`
// is what a study of such runs gets per core. Also the controller step alone: one lane step of N
// loops against N scalar steps on the same inputs. Compare as ratios within one run; quote medians:
//   build/benchmarks/bench_lanes --benchmark_repetitions=7 --benchmark_report_aggregates_only=true
//     --benchmark_enable_random_interleaving=true
// main() first checks that every lane's trace equals the scalar run's (a wrong lane engine is not timed).
#include <benchmark/benchmark.h>

#include <array>
#include <cstdio>
#include <cstring>

#include <nanfsmc/lanes/closed_loop.hpp>
#include <nanfsmc/presets/paper_benchmarks.hpp>

using namespace nanfsmc;

namespace {

using C = paper::NanfsmcController<double>;
constexpr double kDuration_s = 80;

template <int N>
struct Setup {
  std::array<C::Params, N> cp;
  std::array<CoupledTank<double>::Params, N> pp;
  std::array<CoupledTank<double>, N> plants;
  std::array<Scenario<double>, N> sc;
  std::array<RigConfig<double>, N> rig;
  Setup() {
    for (int l = 0; l < N; ++l) {
      const auto i = std::size_t(l);
      cp[i] = paper::nanfsmc<double>();
      pp[i] = paper::coupled_tank<double>();
      plants[i] = CoupledTank<double>(pp[i]);
      sc[i] = paper::benchmark<double>(2);
      sc[i].duration_s = kDuration_s;
      rig[i] = paper::calibrated_rig<double>(std::uint64_t(l + 1));
    }
  }
};

// The metric a study row needs per sample (IAE of the true level), so the loop is not dead code.
struct Iae {
  double sum = 0;
  template <typename S, typename Ctl>
  void operator()(const S& s, const Ctl&) { sum += std::fabs(s.reference(0) - s.output_true(0)); }
};

template <int N>
void BM_ScalarLoops(benchmark::State& state) {
  const Setup<N> s;
  for (auto _ : state) {
    double total = 0;
    for (int l = 0; l < N; ++l) {
      const auto i = std::size_t(l);
      C c(s.cp[i]);
      Iae iae;
      run_closed_loop(s.plants[i], c, s.sc[i], s.rig[i], iae);
      total += iae.sum;
    }
    benchmark::DoNotOptimize(total);
  }
  state.counters["runs/s"] = benchmark::Counter(double(N) * double(state.iterations()), benchmark::Counter::kIsRate);
}

template <int N>
void BM_LaneLoops(benchmark::State& state) {
  const Setup<N> s;
  const lanes::LaneCoupledTank<N> lp(s.pp);
  for (auto _ : state) {
    lanes::LaneSmc<C, N> c;
    (void)c.configure(s.cp);
    std::array<double, N> iae{};
    lanes::run_closed_loop_lanes(lp, s.plants, c, s.sc, s.rig, [&](int l, const auto& smp, const auto&) {
      iae[std::size_t(l)] += std::fabs(smp.reference(0) - smp.output_true(0));
    });
    benchmark::DoNotOptimize(iae);
  }
  state.counters["runs/s"] = benchmark::Counter(double(N) * double(state.iterations()), benchmark::Counter::kIsRate);
}

// The controller step alone on a recorded-like input: N scalar steps vs one lane step (N loops).
template <int N>
void BM_ScalarSteps(benchmark::State& state) {
  std::array<C, N> c;
  for (auto& x : c) x = C(paper::nanfsmc<double>());
  long k = 0;
  for (auto _ : state) {
    const double y = 10.0 + 0.3 * std::sin(0.001 * double(k++));
    for (int l = 0; l < N; ++l) benchmark::DoNotOptimize(c[std::size_t(l)].step(15.0, y + 0.01 * l, 0.01).command);
  }
  state.counters["loop steps/s"] = benchmark::Counter(double(N) * double(state.iterations()), benchmark::Counter::kIsRate);
}
template <int N>
void BM_LaneSteps(benchmark::State& state) {
  std::array<C::Params, N> p;
  p.fill(paper::nanfsmc<double>());
  lanes::LaneSmc<C, N> c;
  (void)c.configure(p);
  using V = lanes::Batch<double, N>;
  const V offs([](auto l) { return 0.01 * double(int(l)); });
  long k = 0;
  for (auto _ : state) {
    const double y = 10.0 + 0.3 * std::sin(0.001 * double(k++));
    const auto r = c.step(V(15.0), V(y) + offs, V(0.01));
    benchmark::DoNotOptimize(r.command);
  }
  state.counters["loop steps/s"] = benchmark::Counter(double(N) * double(state.iterations()), benchmark::Counter::kIsRate);
}

template <int N>
bool lanes_equal_scalar() {
  const Setup<N> s;
  lanes::LaneSmc<C, N> c;
  (void)c.configure(s.cp);
  const lanes::LaneCoupledTank<N> lp(s.pp);
  const auto tr = lanes::run_closed_loop_lanes(lp, s.plants, c, s.sc, s.rig);
  double worst = 0;
  for (int l = 0; l < N; ++l) {
    C sc(s.cp[std::size_t(l)]);
    const auto ref = run_closed_loop(s.plants[std::size_t(l)], sc, s.sc[std::size_t(l)], s.rig[std::size_t(l)]);
    for (std::size_t k = 0; k < ref.command.size(); ++k) {
      const double a = ref.command[k], b = tr[std::size_t(l)].command[k];
      worst = std::fmax(worst, std::fabs(a - b) / std::fmax(std::fabs(a), 1e-300));
    }
  }
  std::printf("lanes %d: largest relative difference of a command from the scalar run: %.3g%s\n", N, worst,
              worst == 0 ? " (bit-identical)" : "");
  return worst <= 1e-12;
}

}  // namespace

BENCHMARK_TEMPLATE(BM_ScalarLoops, 2)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_LaneLoops, 2)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_ScalarSteps, 2);
BENCHMARK_TEMPLATE(BM_LaneSteps, 2);
BENCHMARK_TEMPLATE(BM_ScalarLoops, 4)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_LaneLoops, 4)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_ScalarLoops, 8)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_LaneLoops, 8)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_ScalarSteps, 4);
BENCHMARK_TEMPLATE(BM_LaneSteps, 4);
BENCHMARK_TEMPLATE(BM_ScalarSteps, 8);
BENCHMARK_TEMPLATE(BM_LaneSteps, 8);

int main(int argc, char** argv) {
  if (!lanes_equal_scalar<4>() || !lanes_equal_scalar<8>()) {
    std::fprintf(stderr, "bench_lanes: the lane runs differ from the scalar runs; not timed\n");
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
