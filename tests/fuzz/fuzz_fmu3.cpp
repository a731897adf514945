// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer harness over the FMU's FMI 3.0 C API (fmu/src/fmu.cpp compiled in for FMI 3.0,
// configured by tests/fuzz/fmu3/fmu_config.hpp: the paper's NANFSMC). scripts/fuzz.sh builds it
// with clang++ -fsanitize=fuzzer,address,undefined. As tests/fuzz/fuzz_fmu.cpp does for FMI 2.0,
// the bytes are a sequence of calls in any order and state: fmi3Set{Float64,Int32,Int64,Boolean}
// on any value reference (valid or not, nValues right or wrong) with arbitrary values,
// Enter/ExitInitializationMode, DoStep with any h, Get of every variable, Get/Set/Serialize/
// Deserialize of the FMU state (the bytes possibly damaged), EnterEventMode, Terminate, Reset.
// Invariants:
//  - no call crashes, leaks or reads out of bounds (the sanitizers);
//  - every status is fmi3OK or fmi3Error;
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
void quiet_logger(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String) {}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider fdp(data, size);
  fmi3Instance c = fmi3InstantiateCoSimulation("fuzz", config::kGuid, "", false, false, false, false, nullptr, 0, nullptr,
                                               quiet_logger, nullptr);
  check(c != nullptr);
  const auto& vars = FmuModel::vars();
  const auto n_vars = fmi3ValueReference(vars.size());
  const fmi3ValueReference command = 2;  // model.hpp's order: reference, measurement, command
  fmi3ValueReference status_vr = 0;
  for (fmi3ValueReference k = 0; k < n_vars; ++k)
    if (vars[k].signal == Signal::status) status_vr = k;
  std::vector<fmi3FMUState> states;
  bool running = false;
  double t = 0;
  auto ok_or_error = [](fmi3Status s) { check(s == fmi3OK || s == fmi3Error); return s; };
  while (fdp.remaining_bytes() > 0) {
    const fmi3ValueReference vr = fdp.ConsumeIntegralInRange<fmi3ValueReference>(0, n_vars + 2);
    const std::size_t n_values = fdp.ConsumeIntegralInRange<int>(0, 7) == 0 ? 0 : 1;  // now and then a wrong nValues
    switch (fdp.ConsumeIntegralInRange<int>(0, 15)) {
      case 0: {
        const double x = any_double(fdp);
        ok_or_error(fmi3SetFloat64(c, &vr, 1, &x, n_values));
        break;
      }
      case 1: {
        const fmi3Int32 x = fdp.ConsumeIntegralInRange<fmi3Int32>(-2, 4);
        ok_or_error(fmi3SetInt32(c, &vr, 1, &x, n_values));
        break;
      }
      case 2: {
        const fmi3Boolean x = fdp.ConsumeBool();
        ok_or_error(fmi3SetBoolean(c, &vr, 1, &x, n_values));
        break;
      }
      case 3: ok_or_error(fmi3EnterInitializationMode(c, false, 0, any_double(fdp), false, 0)); break;
      case 4:
        if (ok_or_error(fmi3ExitInitializationMode(c)) == fmi3OK) running = true;
        break;
      case 5: {
        double before = 0, after = 0;
        fmi3Int32 st = 0;
        const bool was = running && fmi3GetFloat64(c, &command, 1, &before, 1) == fmi3OK;
        const double h = fdp.ConsumeBool() ? 0.01 : any_double(fdp);
        fmi3Boolean event = true, terminate = true, early = true;
        fmi3Float64 last = -1;
        if (ok_or_error(fmi3DoStep(c, t, h, true, &event, &terminate, &early, &last)) == fmi3OK) {
          check(!event && !terminate && !early && last == (std::isfinite(h) && h > 0 ? t + h : t));
          t += 0.01;
          check(fmi3GetFloat64(c, &command, 1, &after, 1) == fmi3OK);
          check(std::isfinite(after));
          check(fmi3GetInt32(c, &status_vr, 1, &st, 1) == fmi3OK);
          const auto s = Status(StatusBits(st));
          if (was && is_fault(s) && !has(s, Status::hold_timeout)) check(after == before);
        }
        break;
      }
      case 6:
        for (fmi3ValueReference k = 0; k <= n_vars; ++k) {
          double x;
          fmi3Int32 i;
          fmi3Int64 e;
          fmi3Boolean b;
          (void)fmi3GetFloat64(c, &k, 1, &x, 1);
          (void)fmi3GetInt32(c, &k, 1, &i, 1);
          (void)fmi3GetInt64(c, &k, 1, &e, 1);
          (void)fmi3GetBoolean(c, &k, 1, &b, 1);
        }
        break;
      case 7: {
        fmi3FMUState s = nullptr;
        if (ok_or_error(fmi3GetFMUState(c, &s)) == fmi3OK) states.push_back(s);
        break;
      }
      case 8:
        if (!states.empty()) {
          fmi3FMUState s = states[fdp.ConsumeIntegralInRange<std::size_t>(0, states.size() - 1)];
          ok_or_error(fmi3SetFMUState(c, s));
          const auto* d = static_cast<const fmi3::Api::Snapshot*>(s);
          running = d->mode == Mode::step_complete || d->mode == Mode::terminated;
        }
        break;
      case 9:
        if (!states.empty()) {
          fmi3FMUState s = states.back();
          std::size_t n = 0;
          if (ok_or_error(fmi3SerializedFMUStateSize(c, s, &n)) != fmi3OK) break;
          std::vector<fmi3Byte> bytes(n);
          if (ok_or_error(fmi3SerializeFMUState(c, s, bytes.data(), n)) != fmi3OK) break;
          if (fdp.ConsumeBool() && n > 0) bytes[fdp.ConsumeIntegralInRange<std::size_t>(0, n - 1)] ^= fdp.ConsumeIntegral<fmi3Byte>();
          if (fdp.ConsumeBool() && n > 0) bytes.resize(fdp.ConsumeIntegralInRange<std::size_t>(0, n));
          fmi3FMUState r = nullptr;
          if (ok_or_error(fmi3DeserializeFMUState(c, bytes.data(), bytes.size(), &r)) == fmi3OK) states.push_back(r);
        }
        break;
      case 10: ok_or_error(fmi3Terminate(c)); break;
      case 11:
        ok_or_error(fmi3Reset(c));
        running = false;
        break;
      case 12: {
        const fmi3Int64 x = fdp.ConsumeIntegralInRange<fmi3Int64>(-2, 4);
        ok_or_error(fmi3SetInt64(c, &vr, 1, &x, n_values));
        break;
      }
      case 13: check(fmi3EnterEventMode(c) == fmi3Error); break;
      default: {
        fmi3FMUState s = nullptr;
        if (!states.empty()) {
          s = states.back();
          states.pop_back();
          ok_or_error(fmi3FreeFMUState(c, &s));
        }
      }
    }
  }
  for (auto s : states) (void)fmi3FreeFMUState(c, &s);
  fmi3FreeInstance(c);
  return 0;
}
