// SPDX-License-Identifier: BSD-3-Clause
// Minimal Cortex-M4F image: one SISO NANFSMC controller in float with the paper's parameters from
// presets/paper_constexpr.hpp, stepped on a first-order tank model. Built by
// scripts/firmware_size.sh (flash, RAM, instructions per step). No heap, no exceptions, no RTTI,
// no I/O: the library's real-time contract.
//
// Two ways to configure it (the same controller equations and numbers):
//  - default: the compile-time-verified path. kNanfsmc<float> is a constexpr value, checked by
//    Controller::Verified (a static_assert running configure()'s checks); its settings are
//    compile-time constants of the type and the TS table's interpolation is fixed in it
//    (NanfsmcConstexprController): the image holds neither validation code nor the MAX-MIN
//    inference nor the options the paper preset leaves off, and RAM holds no settings.
//  - NANFSMC_FW_RUNTIME: the run-time configure() of NanfsmcController (every parameter checked on
//    the target, named errors, inference chosen at configure()), for comparison.
//
// NANFSMC_FW_STEPS: how many control steps main() runs (the instruction count per step is the
// difference between two images that differ only in this number, both past the start-up). NANFSMC_FW_EMPTY: main() does
// nothing with the controller (the baseline that the flash figures are measured against);
// NANFSMC_FW_CONFIGURE_ONLY: main() configures but never steps (to split configure from step).
#include <nanfsmc/presets/paper_constexpr.hpp>

#include <cstdint>
#include <cstring>

#include "semihosting.hpp"

#ifndef NANFSMC_FW_STEPS
#define NANFSMC_FW_STEPS 1500  // past the 11 s (1100-step) start-up, so the fuzzy gain is in use
#endif

#ifndef NANFSMC_FW_EMPTY
#ifdef NANFSMC_FW_RUNTIME
using Controller = nanfsmc::paper::NanfsmcController<float>;
#else
using Controller = nanfsmc::paper::NanfsmcConstexprController<float>;
// A bad parameter is refused at compile time, named, with its value (the run-time checks' error).
constexpr auto kBad = [] {
  auto p = nanfsmc::paper::kNanfsmc<float>;
  p.rbf.rho(3) = -0.5f;
  return p;
}();
static_assert(Controller::verify(kBad).names("rho") && Controller::verify(kBad).index == 3 &&
                  Controller::verify(kBad).value == -0.5,
              "rho[3] = -0.5 must be refused by name and value");
#endif
Controller controller;  // .bss: the whole controller state and parameters
volatile float g_command;  // observable output so that nothing is optimized away
volatile unsigned g_status;
#endif

int main() {
#ifndef NANFSMC_FW_EMPTY
#ifdef NANFSMC_FW_RUNTIME
  {  // a bad parameter is refused, named, and its value carried exactly (exit code 2 otherwise)
    auto bad = nanfsmc::paper::nanfsmc<float>();
    bad.rbf.rho(3) = -0.5f;
    const auto err = controller.configure(bad);
    std::uint64_t bits;
    std::memcpy(&bits, &err.value, sizeof bits);
    if (err.ok() || err.index != 3 || bits != 0xBFE0000000000000ull) fw::exit(2);  // -0.5 as a double
  }
  if (!controller.configure(nanfsmc::paper::nanfsmc<float>()).ok()) fw::exit(1);
#else
  controller.configure(Controller::Verified<nanfsmc::paper::kNanfsmc<float>>{});
#endif
#ifndef NANFSMC_FW_CONFIGURE_ONLY
  float level = 0.0f;
  for (int k = 0; k < NANFSMC_FW_STEPS; ++k) {
    const float reference = k < 600 ? 10.0f : 15.0f;
    const auto r = controller.step(reference, level, 0.01f);
    level += 0.01f * (0.3f * r.command - 0.05f * level);  // a first-order stand-in for the tank
    g_command = r.command;
    g_status = unsigned(r.status);
  }
#endif
#endif
  fw::exit(0);
}
