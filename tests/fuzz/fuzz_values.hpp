// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What the libFuzzer harnesses share: the invariant check (all three) and the values the FMU
// harnesses (fuzz_fmu.cpp for FMI 2.0, fuzz_fmu3.cpp for FMI 3.0) feed the C API.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstring>

namespace fuzz {

/// An invariant: a violation stops the fuzzer with a crash it reports.
inline void check(bool ok) {
  if (!ok) __builtin_trap();
}

/// Any double: NaN, +-inf, a plausible value, raw bits, a small integer or any finite value.
inline double any_double(FuzzedDataProvider& fdp) {
  switch (fdp.ConsumeIntegralInRange<int>(0, 5)) {
    case 0: return std::nan("");
    case 1: return fdp.ConsumeBool() ? HUGE_VAL : -HUGE_VAL;
    case 2: return fdp.ConsumeFloatingPointInRange<double>(-50, 50);
    case 3: {
      const std::uint64_t bits = fdp.ConsumeIntegral<std::uint64_t>();
      double x;
      std::memcpy(&x, &bits, sizeof x);
      return x;
    }
    case 4: return double(fdp.ConsumeIntegralInRange<int>(-3, 3));
    default: return fdp.ConsumeFloatingPoint<double>();
  }
}

}  // namespace fuzz
