// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer harness over the FMU's C API (fmu/src/fmu.cpp compiled in, configured by
// tests/fuzz/fmu/fmu_config.hpp: the paper's NANFSMC). scripts/fuzz.sh builds it with
// clang++ -fsanitize=fuzzer,address,undefined. The bytes are a sequence of FMI calls in any order
// and state: fmi2Set{Real,Integer,Boolean} on any value reference (valid or not) with arbitrary
// values (NaN, inf, huge, raw bits), Enter/ExitInitializationMode, DoStep with any h, Get of every
// variable, Get/Set/Serialize/DeSerialize of the FMU state (the bytes possibly damaged),
// Terminate, Reset. Invariants:
//  - no call crashes, leaks or reads out of bounds (the sanitizers);
//  - every status is fmi2OK or fmi2Error (the FMU never answers Warning, Discard, Pending);
//  - once initialized, `command` is always finite, and a step whose status has a fault bit
//    returns the command held before it (or the safe command after a hold time-out).
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "../../fmu/src/fmu.cpp"
#include "fuzz_values.hpp"

using namespace nanfsmc;
using namespace nanfsmc::fmu;
using fuzz::any_double;
using fuzz::check;

namespace {
void quiet_logger(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...) {}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider fdp(data, size);
  fmi2CallbackFunctions cb{quiet_logger, nullptr, nullptr, nullptr, nullptr};
  fmi2Component c = fmi2Instantiate("fuzz", fmi2CoSimulation, config::kGuid, "", &cb, fmi2False, fmi2False);
  check(c != nullptr);
  const auto& vars = FmuModel::vars();
  const auto n_vars = fmi2ValueReference(vars.size());
  const fmi2ValueReference command = 2;  // model.hpp's order: reference, measurement, command
  fmi2ValueReference status_vr = 0;
  for (fmi2ValueReference k = 0; k < n_vars; ++k)
    if (vars[k].signal == Signal::status) status_vr = k;
  std::vector<fmi2FMUstate> states;
  bool running = false;
  double t = 0;
  auto ok_or_error = [](fmi2Status s) { check(s == fmi2OK || s == fmi2Error); return s; };
  while (fdp.remaining_bytes() > 0) {
    const fmi2ValueReference vr = fdp.ConsumeIntegralInRange<fmi2ValueReference>(0, n_vars + 2);
    switch (fdp.ConsumeIntegralInRange<int>(0, 13)) {
      case 0: {
        const double x = any_double(fdp);
        ok_or_error(fmi2SetReal(c, &vr, 1, &x));
        break;
      }
      case 1: {
        const fmi2Integer x = fdp.ConsumeIntegralInRange<fmi2Integer>(-2, 4);
        ok_or_error(fmi2SetInteger(c, &vr, 1, &x));
        break;
      }
      case 2: {
        const fmi2Boolean x = fdp.ConsumeIntegral<fmi2Boolean>();
        ok_or_error(fmi2SetBoolean(c, &vr, 1, &x));
        break;
      }
      case 3: ok_or_error(fmi2EnterInitializationMode(c)); break;
      case 4:
        if (ok_or_error(fmi2ExitInitializationMode(c)) == fmi2OK) running = true;
        break;
      case 5: {
        double before = 0, after = 0;
        fmi2Integer st = 0;
        const bool was = running && fmi2GetReal(c, &command, 1, &before) == fmi2OK;
        const double h = fdp.ConsumeBool() ? 0.01 : any_double(fdp);
        if (ok_or_error(fmi2DoStep(c, t, h, fmi2True)) == fmi2OK) {
          t += 0.01;
          check(fmi2GetReal(c, &command, 1, &after) == fmi2OK);
          check(std::isfinite(after));
          check(fmi2GetInteger(c, &status_vr, 1, &st) == fmi2OK);
          const auto s = Status(StatusBits(st));
          if (was && is_fault(s) && !has(s, Status::hold_timeout)) check(after == before);
        }
        break;
      }
      case 6:
        for (fmi2ValueReference k = 0; k < n_vars; ++k) {
          double x;
          fmi2Integer i;
          fmi2Boolean b;
          (void)fmi2GetReal(c, &k, 1, &x);
          (void)fmi2GetInteger(c, &k, 1, &i);
          (void)fmi2GetBoolean(c, &k, 1, &b);
        }
        break;
      case 7: {
        fmi2FMUstate s = nullptr;
        if (ok_or_error(fmi2GetFMUstate(c, &s)) == fmi2OK) states.push_back(s);
        break;
      }
      case 8:
        if (!states.empty()) {
          fmi2FMUstate s = states[fdp.ConsumeIntegralInRange<std::size_t>(0, states.size() - 1)];
          ok_or_error(fmi2SetFMUstate(c, s));
          const auto* d = static_cast<const fmi2::Api::Snapshot*>(s);
          running = d->mode == Mode::step_complete || d->mode == Mode::terminated;
        }
        break;
      case 9:
        if (!states.empty()) {
          fmi2FMUstate s = states.back();
          std::size_t n = 0;
          if (ok_or_error(fmi2SerializedFMUstateSize(c, s, &n)) != fmi2OK) break;
          std::vector<fmi2Byte> bytes(n);
          if (ok_or_error(fmi2SerializeFMUstate(c, s, bytes.data(), n)) != fmi2OK) break;
          if (fdp.ConsumeBool() && n > 0) bytes[fdp.ConsumeIntegralInRange<std::size_t>(0, n - 1)] ^= fmi2Byte(fdp.ConsumeIntegral<char>());
          if (fdp.ConsumeBool() && n > 0) bytes.resize(fdp.ConsumeIntegralInRange<std::size_t>(0, n));
          fmi2FMUstate r = nullptr;
          if (ok_or_error(fmi2DeSerializeFMUstate(c, bytes.data(), bytes.size(), &r)) == fmi2OK) states.push_back(r);
        }
        break;
      case 10: ok_or_error(fmi2Terminate(c)); break;
      case 11:
        ok_or_error(fmi2Reset(c));
        running = false;
        break;
      case 12: ok_or_error(fmi2SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0)); break;
      default: {
        fmi2FMUstate s = nullptr;
        if (!states.empty()) {
          s = states.back();
          states.pop_back();
          ok_or_error(fmi2FreeFMUstate(c, &s));
        }
      }
    }
  }
  for (auto s : states) (void)fmi2FreeFMUstate(c, &s);
  fmi2FreeInstance(c);
  return 0;
}
