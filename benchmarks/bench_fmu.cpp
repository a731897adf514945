// SPDX-License-Identifier: BSD-3-Clause
// Cost of one sample through the NANFSMC FMU (fmi2SetReal of reference and measurement,
// fmi2DoStep, fmi2GetReal of the command; the FMU's shared library loaded with dlopen, as an
// importer does) against the native step() of the same controller and preset, in the same run.
// Inputs: one recording of benchmark 2 on the calibrated rig (as bench_step), replayed cyclically.
// benchmarks/fmu_overhead.py runs it with repetitions and writes the ratio of the medians into
// docs/benchmarks.md.
#include <benchmark/benchmark.h>
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

#include <nanfsmc/simulation.hpp>

#include "fmi2FunctionTypes.h"

using namespace nanfsmc;

namespace {
constexpr double kTs = 0.01;

struct Recording {
  std::vector<double> reference, measured;
};
const Recording& recording() {
  static const Recording rec = [] {
    paper::NanfsmcController<double> c(paper::nanfsmc<double>());
    const auto tr = run_closed_loop(CoupledTank<double>{}, c, paper::benchmark2<double>(), paper::calibrated_rig<double>(7));
    return Recording{tr.reference, tr.output_measured};
  }();
  return rec;
}

void logger(fmi2ComponentEnvironment, fmi2String name, fmi2Status, fmi2String, fmi2String message, ...) {
  std::fprintf(stderr, "%s: %s\n", name, message);
}

struct Fmu {
  void* lib = nullptr;
  fmi2InstantiateTYPE* instantiate = nullptr;
  fmi2FreeInstanceTYPE* free_instance = nullptr;
  fmi2SetupExperimentTYPE* setup = nullptr;
  fmi2EnterInitializationModeTYPE* enter = nullptr;
  fmi2ExitInitializationModeTYPE* exit = nullptr;
  fmi2SetRealTYPE* set_real = nullptr;
  fmi2GetRealTYPE* get_real = nullptr;
  fmi2DoStepTYPE* do_step = nullptr;
  template <typename F>
  F* sym(const char* name) {
    void* p = dlsym(lib, name);
    if (!p) {
      std::fprintf(stderr, "bench_fmu: %s not in %s\n", name, NANFSMC_FMU_LIBRARY);
      std::exit(1);
    }
    return reinterpret_cast<F*>(p);
  }
  Fmu() {
    lib = dlopen(NANFSMC_FMU_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
      std::fprintf(stderr, "bench_fmu: %s\n", dlerror());
      std::exit(1);
    }
    instantiate = sym<fmi2InstantiateTYPE>("fmi2Instantiate");
    free_instance = sym<fmi2FreeInstanceTYPE>("fmi2FreeInstance");
    setup = sym<fmi2SetupExperimentTYPE>("fmi2SetupExperiment");
    enter = sym<fmi2EnterInitializationModeTYPE>("fmi2EnterInitializationMode");
    exit = sym<fmi2ExitInitializationModeTYPE>("fmi2ExitInitializationMode");
    set_real = sym<fmi2SetRealTYPE>("fmi2SetReal");
    get_real = sym<fmi2GetRealTYPE>("fmi2GetReal");
    do_step = sym<fmi2DoStepTYPE>("fmi2DoStep");
  }
};

// Value references of modelDescription.xml (model.hpp's order: inputs, then the outputs).
constexpr fmi2ValueReference kInputs[2] = {0, 1};  // reference, measurement
constexpr fmi2ValueReference kCommand = 2;

void BM_native_step(benchmark::State& st) {
  const auto& r = recording();
  paper::NanfsmcController<double> c(paper::nanfsmc<double>());
  std::size_t k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(c.step(r.reference[k], r.measured[k], kTs).command);
    if (++k == r.reference.size()) k = 0;
  }
}

void BM_fmu_sample(benchmark::State& st) {
  static Fmu f;
  const auto& r = recording();
  fmi2CallbackFunctions cb{logger, nullptr, nullptr, nullptr, nullptr};
  fmi2Component c = f.instantiate("bench", fmi2CoSimulation, NANFSMC_FMU_GUID, "", &cb, fmi2False, fmi2False);
  if (!c || f.setup(c, fmi2False, 0, 0, fmi2False, 0) != fmi2OK || f.enter(c) != fmi2OK || f.exit(c) != fmi2OK) {
    st.SkipWithError("the FMU did not initialize");
    return;
  }
  std::size_t k = 0;
  double t = 0, in[2], u = 0;
  for (auto _ : st) {
    in[0] = r.reference[k];
    in[1] = r.measured[k];
    f.set_real(c, kInputs, 2, in);
    f.do_step(c, t, kTs, fmi2True);
    f.get_real(c, &kCommand, 1, &u);
    benchmark::DoNotOptimize(u);
    t += kTs;
    if (++k == r.reference.size()) k = 0;
  }
  f.free_instance(c);
}
}  // namespace

BENCHMARK(BM_native_step);
BENCHMARK(BM_fmu_sample);
BENCHMARK_MAIN();
