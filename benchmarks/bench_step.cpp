// SPDX-License-Identifier: BSD-3-Clause
// Cost of the control step and of its stages (Google Benchmark). Run by scripts/bench.sh, which
// builds Release at -O3 -march=native and with CMake's default Release flags, repeats, and turns
// the medians into the ratio tables of docs/benchmarks.md. Compare as ratios within one run; quote
// medians.
//
// Inputs are like a closed loop and rule out subnormals: one recording of benchmark 2 on the
// calibrated rig (sensor noise 0.55 cm, 1.75 s delay; NANFSMC in double) gives the reference and
// the measured level of 80 000 samples, replayed to every controller. FTZ/DAZ stay off (the
// default); main() checks that no controller state or output becomes subnormal on the recording.
//  - throughput: the next sample does not depend on the command;
//  - latency: the next measurement carries a data dependence on the command (y + z * u with a z = 0
//    the compiler cannot see through), so steps cannot overlap.
// Peers in the same binary: the straightforward step (reference_step.hpp), the floor
// (floor_kernel.hpp: checked against the library's step on the recording first), and fuzzylite 6
// configured to the same TS table (checked to 1e-12 first).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include <nanfsmc/simulation.hpp>

#include "floor_kernel.hpp"
#include "reference_step.hpp"
#if NANFSMC_HAVE_FUZZYLITE
#include <fl/Headers.h>
#endif

using namespace nanfsmc;

namespace {

constexpr double kTs = 0.01;

template <typename S>
struct Recording {
  std::vector<S> reference, measured, e_bar, e_bar_dot, e2;
};

const Recording<double>& recording_double() {
  static const Recording<double> rec = [] {
    const CoupledTank<double> plant;
    paper::NanfsmcController<double> c(paper::nanfsmc<double>());
    const auto tr = run_closed_loop(plant, c, paper::benchmark2<double>(), paper::calibrated_rig<double>(7));
    Recording<double> r;
    r.reference = tr.reference;
    r.measured = tr.output_measured;
    DerivativeFilter<double> d(DerivativeFilter<double>::Params{1.0});
    for (std::size_t k = 0; k < r.reference.size(); ++k) {
      const double e2 = r.reference[k] - r.measured[k];
      r.e2.push_back(e2);
      r.e_bar.push_back(e2 / 30);
      r.e_bar_dot.push_back(d.update(e2, kTs) / 30);
    }
    return r;
  }();
  return rec;
}
template <typename S>
const Recording<S>& recording() {
  if constexpr (std::is_same<S, double>::value) {
    return recording_double();
  } else {
    static const Recording<S> rec = [] {
      const auto& d = recording_double();
      auto conv = [](const std::vector<double>& v) { return std::vector<S>(v.begin(), v.end()); };
      return Recording<S>{conv(d.reference), conv(d.measured), conv(d.e_bar), conv(d.e_bar_dot), conv(d.e2)};
    }();
    return rec;
  }
}

template <typename R> auto command_of(const R& r) { return r.command; }
inline double command_of(double u) { return u; }
inline float command_of(float u) { return u; }

template <typename S, bool Latency, typename C>
void run_steps(benchmark::State& st, C& c) {
  const auto& in = recording<S>();
  const std::size_t n = in.reference.size();
  std::size_t k = 0;
  S u = 0, zero = 0;
  benchmark::DoNotOptimize(zero);  // the compiler cannot know it is 0, so y + zero * u waits for u
  for (auto _ : st) {
    S y = in.measured[k];
    if constexpr (Latency) y += u * zero;
    u = command_of(c.step(in.reference[k], y, S(kTs)));
    benchmark::DoNotOptimize(u);
    if (++k == n) k = 0;
  }
  st.SetItemsProcessed(st.iterations());
}

template <typename S> struct Ctl {
  using Nanfsmc = paper::NanfsmcController<S>;
  using Ansmc = paper::AnsmcController<S>;
};

template <typename S, bool Latency> void bm_nanfsmc(benchmark::State& st) { typename Ctl<S>::Nanfsmc c(paper::nanfsmc<S>()); run_steps<S, Latency>(st, c); }
template <typename S, bool Latency> void bm_nanfsmc_max_min(benchmark::State& st) {
  auto p = paper::nanfsmc<S>();
  p.gain.inference = FuzzyInference::max_min;
  typename Ctl<S>::Nanfsmc c(p);
  run_steps<S, Latency>(st, c);
}
template <typename S, bool Latency> void bm_ansmc(benchmark::State& st) { typename Ctl<S>::Ansmc c(paper::ansmc<S>()); run_steps<S, Latency>(st, c); }
template <typename S, bool Latency> void bm_pid(benchmark::State& st) { Pid<S> c(paper::pid<S>(1)); run_steps<S, Latency>(st, c); }
template <typename S, bool Latency> void bm_straightforward(benchmark::State& st) { bench::ReferenceStep<S, 15, 16> c(paper::nanfsmc<S>()); run_steps<S, Latency>(st, c); }
template <typename S, bool Latency> void bm_floor(benchmark::State& st) { bench::FloorKernel<S> c; run_steps<S, Latency>(st, c); }

// ---- stages ---------------------------------------------------------------------------------
template <typename S, RbfExp E> void bm_rbf(benchmark::State& st) {  // Eq. (8) and (6): h(x), h^T w
  using Net = RbfNetwork<S, 2, 15>;
  Net net(paper::rbf<S>());
  net.set_weights(Net::Weights::LinSpaced(S(-1), S(2)));
  const auto& in = recording<S>();
  const std::size_t n = in.e_bar.size();
  std::size_t k = 0;
  for (auto _ : st) {
    const S u = net.output(net.template activations<E>(typename Net::Input(in.e_bar[k], in.e_bar_dot[k])));
    benchmark::DoNotOptimize(u);
    if (++k == n) k = 0;
  }
  st.SetItemsProcessed(st.iterations());
}
template <typename S, FuzzyInference I> void bm_fuzzy(benchmark::State& st) {  // Eq. (30)
  auto p = paper::fuzzy_table<S>();
  p.inference = I;
  const TsGainTable<S, 16> t(p);
  const auto& in = recording<S>();
  const std::size_t n = in.e2.size();
  std::size_t k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(t.evaluate(in.e2[k]));
    if (++k == n) k = 0;
  }
  st.SetItemsProcessed(st.iterations());
}

#if NANFSMC_HAVE_FUZZYLITE
// fuzzylite 6: the same 31 sets (triangles, shoulders flat beyond +-e_15), rule i "if e is P_i or
// e is N_i then delta_bar is D_i" (OR = Maximum), TS weighted average. Same function as Eq. (30).
struct FuzzyliteTable {
  fl::Engine engine;
  fl::InputVariable* in = nullptr;
  fl::OutputVariable* out = nullptr;
  FuzzyliteTable() {
    const auto p = paper::fuzzy_table<double>();
    const int B = 16;
    in = new fl::InputVariable("e", -1e6, 1e6);
    out = new fl::OutputVariable("delta_bar", 0, 1);
    out->setDefuzzifier(new fl::WeightedAverage("TakagiSugeno"));
    out->setAggregation(fl::null);
    auto name = [](const char* s, int i) { return std::string(s) + std::to_string(i); };
    for (int i = 0; i < B; ++i) {
      const double inf = fl::inf;
      if (i == 0) in->addTerm(new fl::Triangle("P0", -p.e[1], 0, p.e[1]));
      else if (i == B - 1) {
        in->addTerm(new fl::Trapezoid(name("P", i), p.e[i - 1], p.e[i], inf, inf));
        in->addTerm(new fl::Trapezoid(name("N", i), -inf, -inf, -p.e[i], -p.e[i - 1]));
      } else {
        in->addTerm(new fl::Triangle(name("P", i), p.e[i - 1], p.e[i], p.e[i + 1]));
        in->addTerm(new fl::Triangle(name("N", i), -p.e[i + 1], -p.e[i], -p.e[i - 1]));
      }
      out->addTerm(new fl::Constant(name("D", i), p.delta_bar[i]));
    }
    engine.addInputVariable(in);
    engine.addOutputVariable(out);
    auto* rules = new fl::RuleBlock("rules");
    rules->setConjunction(new fl::Minimum);
    rules->setDisjunction(new fl::Maximum);
    rules->setImplication(fl::null);
    rules->setActivation(new fl::General);
    for (int i = 0; i < B; ++i) {
      const std::string ante = i == 0 ? "e is P0" : "e is " + name("P", i) + " or e is " + name("N", i);
      rules->addRule(fl::Rule::parse("if " + ante + " then delta_bar is " + name("D", i), &engine));
    }
    engine.addRuleBlock(rules);
    std::string status;
    if (!engine.isReady(&status)) std::fprintf(stderr, "fuzzylite engine not ready: %s\n", status.c_str());
  }
  double evaluate(double e) {
    in->setValue(e);
    engine.process();
    return out->getValue();
  }
};
void bm_fuzzylite(benchmark::State& st) {
  FuzzyliteTable t;
  const auto& in = recording<double>();
  const std::size_t n = in.e2.size();
  std::size_t k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(t.evaluate(in.e2[k]));
    if (++k == n) k = 0;
  }
  st.SetItemsProcessed(st.iterations());
}
// Same outputs to 1e-12 on the recording, the breakpoints and beyond, or the run stops.
bool fuzzylite_agrees() {
  FuzzyliteTable fl_table;
  auto p = paper::fuzzy_table<double>();
  p.inference = FuzzyInference::max_min;
  const TsGainTable<double, 16> max_min(p);
  const TsGainTable<double, 16> fast(paper::fuzzy_table<double>());
  std::vector<double> es = recording<double>().e2;
  for (int i = -700; i <= 700; ++i) es.push_back(i * 0.01);
  for (double e : paper::fuzzy_table<double>().e) { es.push_back(e); es.push_back(-e); }
  double worst = 0;
  for (double e : es) {
    const double a = fl_table.evaluate(e);
    worst = std::max({worst, std::fabs(a - max_min.evaluate(e)), std::fabs(a - fast.evaluate(e))});
  }
  std::printf("fuzzylite vs TsGainTable (MAX-MIN and interpolation): max |difference| = %.3g over %zu inputs\n", worst, es.size());
  return worst <= 1e-12;
}
#endif

// ---- scaling --------------------------------------------------------------------------------
template <int N, int A0, int A1>
void bm_neurons(benchmark::State& st) {
  using C = Nanfsmc<double, N, 16>;
  static_assert(A0 * A1 == N, "grid");
  typename C::Rbf::Params rbf;
  std::vector<double> a0, a1;
  for (int i = 0; i < A0; ++i) a0.push_back(A0 == 1 ? 0.0 : -1.0 + 2.0 * i / (A0 - 1));
  for (int i = 0; i < A1; ++i) a1.push_back(A1 == 1 ? 0.0 : -0.1 + 0.2 * i / (A1 - 1));
  throw_if_error(C::Rbf::grid_centres({a0, a1}, rbf.centres));
  rbf.set_equal_width(std::sqrt(0.35));
  C c(C::template with_network<15, 2>(paper::nanfsmc<double>(), rbf));
  run_steps<double, false>(st, c);
}

template <int Channels>
void bm_mimo(benchmark::State& st) {
  using M = MimoNanfsmc<double, Channels>;
  typename M::Params p;
  for (auto& c : p.channel) c = paper::nanfsmc<double>();
  M m(p);
  const auto& in = recording<double>();
  const std::size_t n = in.reference.size();
  std::array<std::size_t, Channels> j{};  // channel c replays the recording from 997 c on (no % per step)
  for (int c = 0; c < Channels; ++c) j[std::size_t(c)] = (997 * std::size_t(c)) % n;
  typename M::Vector r, y;
  for (auto _ : st) {
    for (int c = 0; c < Channels; ++c) {
      auto& i = j[std::size_t(c)];
      r(c) = in.reference[i];
      y(c) = in.measured[i];
      if (++i == n) i = 0;
    }
    benchmark::DoNotOptimize(m.step(r, y, kTs).command);
  }
  st.SetItemsProcessed(st.iterations());
}

// ---- a whole 800 s closed-loop run of benchmark 2 (80 000 samples, the paper rig), for scale ---
void bm_closed_loop(benchmark::State& st) {
  const CoupledTank<double> plant;
  for (auto _ : st) {
    paper::NanfsmcController<double> c(paper::nanfsmc<double>());
    auto tr = run_closed_loop(plant, c, paper::benchmark2<double>(), paper::calibrated_rig<double>());
    benchmark::DoNotOptimize(tr.t_s.data());
  }
}

// The same run keeping only the command of each sample (as the Python loops of
// benchmarks/python_loop.py do): what the run costs when no trace is asked for.
void bm_closed_loop_commands(benchmark::State& st) {
  const CoupledTank<double> plant;
  const auto scenario = paper::benchmark2<double>();
  const auto rig = paper::calibrated_rig<double>();
  std::vector<double> u;
  for (auto _ : st) {
    paper::NanfsmcController<double> c(paper::nanfsmc<double>());
    u.clear();
    u.reserve(80001);
    run_closed_loop(plant, c, scenario, rig,
                    [&u](const LoopSample<CoupledTank<double>>& s, const auto&) { u.push_back(s.command(0)); });
    benchmark::DoNotOptimize(u.data());
  }
}

// ---- the floor computes the library's step -------------------------------------------------
// The floor kernel and the library's paper controller on the whole recording, command by command.
// The floor performs the library's operations in the library's order, but the compiler may fuse a
// different product into an add (FMA contraction) where the floor's constants are visible to it:
// a command may differ in its last bits. Tolerance: 1e-12 V in double, 1e-4 V in float (the
// weights integrate the rounding differences of 80 000 samples); the count of commands that are
// not bit-equal is printed too.
template <typename S>
bool floor_agrees() {
  const auto& in = recording<S>();
  typename Ctl<S>::Nanfsmc c(paper::nanfsmc<S>());
  bench::FloorKernel<S> f;
  constexpr double tol = sizeof(S) == 8 ? 1e-12 : 1e-4;
  std::size_t differ = 0;
  double worst = 0;
  for (std::size_t k = 0; k < in.reference.size(); ++k) {
    const S a = c.step(in.reference[k], in.measured[k], S(kTs)).command;
    const S b = f.step(in.reference[k], in.measured[k], S(kTs));
    differ += std::memcmp(&a, &b, sizeof a) != 0;
    const double d = std::fabs(double(a) - double(b));
    worst = d > worst || d != d ? d : worst;  // NaN sticks
  }
  const bool ok = worst <= tol;
  std::printf("floor kernel vs library step (%s): max |command difference| %.3g V (tolerance %.0e V: %s), %zu of %zu commands not bit-equal\n",
              sizeof(S) == 8 ? "double" : "float", worst, tol, ok ? "ok" : "FAILED", differ, in.reference.size());
  return ok;
}

// ---- subnormal check --------------------------------------------------------------------------
template <typename S>
bool is_subnormal(S x) { return std::fpclassify(x) == FP_SUBNORMAL; }
template <typename S>
long subnormals_on_recording() {
  const auto& in = recording<S>();
  typename Ctl<S>::Nanfsmc n(paper::nanfsmc<S>());
  typename Ctl<S>::Ansmc a(paper::ansmc<S>());
  Pid<S> p(paper::pid<S>(1));
  long count = 0;
  for (std::size_t k = 0; k < in.reference.size(); ++k) {
    n.step(in.reference[k], in.measured[k], S(kTs));
    a.step(in.reference[k], in.measured[k], S(kTs));
    p.step(in.reference[k], in.measured[k], S(kTs));
    const auto& dn = n.diagnostics();
    const auto& dp = p.diagnostics();
    for (S v : {dn.e2, dn.e2_dot, dn.S, dn.u_hat, dn.u_sd, dn.delta_bar, dn.command, a.diagnostics().u_hat, a.diagnostics().e2_dot,
                dp.e2_dot, dp.i, dp.d, dp.command, p.integral()})
      count += is_subnormal(v);
    for (int i = 0; i < 15; ++i) count += is_subnormal(n.weights()(i)) + is_subnormal(a.weights()(i));
  }
  return count;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
#if defined(__SSE__)
  const unsigned csr = _mm_getcsr();
  const bool ftz = csr & 0x8000u, daz = csr & 0x0040u;
#else
  const bool ftz = false, daz = false;
#endif
  benchmark::AddCustomContext("ftz_daz", std::string("FTZ ") + (ftz ? "on" : "off") + ", DAZ " + (daz ? "on" : "off"));
  const long sub = subnormals_on_recording<double>() + subnormals_on_recording<float>();
  std::printf("subnormal values in controller state/outputs on the recording: %ld (FTZ %s, DAZ %s)\n", sub, ftz ? "on" : "off", daz ? "on" : "off");
  if (sub != 0) return 1;
  if (!floor_agrees<double>() || !floor_agrees<float>()) {
    std::fprintf(stderr, "bench_step: the floor kernel does not compute the library's step; no timing\n");
    return 1;
  }
#if NANFSMC_HAVE_FUZZYLITE
  if (!fuzzylite_agrees()) return 1;
  benchmark::AddCustomContext("fuzzylite", fl::fuzzylite::version());
#else
  std::printf("fuzzylite not found at build time: the fuzzylite peer is skipped\n");
#endif
  using benchmark::RegisterBenchmark;
  RegisterBenchmark("step/nanfsmc/double/throughput", bm_nanfsmc<double, false>);
  RegisterBenchmark("step/nanfsmc/double/latency", bm_nanfsmc<double, true>);
  RegisterBenchmark("step/nanfsmc/float/throughput", bm_nanfsmc<float, false>);
  RegisterBenchmark("step/nanfsmc/float/latency", bm_nanfsmc<float, true>);
  RegisterBenchmark("step/nanfsmc_max_min/double/throughput", bm_nanfsmc_max_min<double, false>);
  RegisterBenchmark("step/floor/double/throughput", bm_floor<double, false>);
  RegisterBenchmark("step/floor/double/latency", bm_floor<double, true>);
  RegisterBenchmark("step/floor/float/throughput", bm_floor<float, false>);
  RegisterBenchmark("step/floor/float/latency", bm_floor<float, true>);
  RegisterBenchmark("step/straightforward/double/throughput", bm_straightforward<double, false>);
  RegisterBenchmark("step/straightforward/double/latency", bm_straightforward<double, true>);
  RegisterBenchmark("step/straightforward/float/throughput", bm_straightforward<float, false>);
  RegisterBenchmark("step/straightforward/float/latency", bm_straightforward<float, true>);
  RegisterBenchmark("step/ansmc/double/throughput", bm_ansmc<double, false>);
  RegisterBenchmark("step/ansmc/double/latency", bm_ansmc<double, true>);
  RegisterBenchmark("step/ansmc/float/throughput", bm_ansmc<float, false>);
  RegisterBenchmark("step/ansmc/float/latency", bm_ansmc<float, true>);
  RegisterBenchmark("step/pid/double/throughput", bm_pid<double, false>);
  RegisterBenchmark("step/pid/double/latency", bm_pid<double, true>);
  RegisterBenchmark("step/pid/float/throughput", bm_pid<float, false>);
  RegisterBenchmark("step/pid/float/latency", bm_pid<float, true>);
  RegisterBenchmark("stage/rbf_lane_exp/double", bm_rbf<double, RbfExp::lanes>);
  RegisterBenchmark("stage/rbf_std_exp/double", bm_rbf<double, RbfExp::std_exp>);
  RegisterBenchmark("stage/rbf_lane_exp/float", bm_rbf<float, RbfExp::lanes>);
  RegisterBenchmark("stage/rbf_std_exp/float", bm_rbf<float, RbfExp::std_exp>);
  RegisterBenchmark("stage/fuzzy_interpolation/double", bm_fuzzy<double, FuzzyInference::automatic>);
  RegisterBenchmark("stage/fuzzy_max_min/double", bm_fuzzy<double, FuzzyInference::max_min>);
  RegisterBenchmark("stage/fuzzy_interpolation/float", bm_fuzzy<float, FuzzyInference::automatic>);
  RegisterBenchmark("stage/fuzzy_max_min/float", bm_fuzzy<float, FuzzyInference::max_min>);
#if NANFSMC_HAVE_FUZZYLITE
  RegisterBenchmark("stage/fuzzylite/double", bm_fuzzylite);
#endif
  RegisterBenchmark("neurons/5", bm_neurons<5, 5, 1>);
  RegisterBenchmark("neurons/15", bm_neurons<15, 5, 3>);
  RegisterBenchmark("neurons/50", bm_neurons<50, 10, 5>);
  RegisterBenchmark("neurons/135", bm_neurons<135, 15, 9>);
  RegisterBenchmark("mimo/1", bm_mimo<1>);
  RegisterBenchmark("mimo/2", bm_mimo<2>);
  RegisterBenchmark("mimo/4", bm_mimo<4>);
  RegisterBenchmark("closed_loop/benchmark2", bm_closed_loop)->Unit(benchmark::kMillisecond);
  RegisterBenchmark("closed_loop/benchmark2_commands", bm_closed_loop_commands)->Unit(benchmark::kMillisecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
