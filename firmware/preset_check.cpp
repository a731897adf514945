// SPDX-License-Identifier: BSD-3-Clause
// Steps a controller configured from an exported preset (`python -m nanfsmc export`) on a fixed
// sequence of references and measurements and prints each command's bit pattern in hex, one a line:
// built for the host (g++) and for the Cortex-M4F (semihosting console under QEMU), the lines are
// compared with the desktop controller of the same parameters (tests/python/test_export.py).
// NANFSMC_PRESET_HEADER: the header's path (a string literal); NANFSMC_PRESET: its namespace.
#include NANFSMC_PRESET_HEADER

#include <cstdint>
#include <cstring>

#ifdef NANFSMC_FW_SEMIHOSTING
#include "semihosting.hpp"
#else
#include <cstdio>
#endif

#ifndef NANFSMC_CHECK_STEPS
#define NANFSMC_CHECK_STEPS 1500  // past the 11 s start-up: the fuzzy gain is in use
#endif

using Controller = NANFSMC_PRESET::Controller;
using Scalar = Controller::Scalar;
Controller controller;

namespace {
void print_bits(Scalar v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof v);
  char line[20];
  const int digits = int(2 * sizeof v);
  for (int i = 0; i < digits; ++i) line[i] = "0123456789abcdef"[(bits >> (4 * (digits - 1 - i))) & 0xF];
  line[digits] = '\n';
  line[digits + 1] = '\0';
#ifdef NANFSMC_FW_SEMIHOSTING
  fw::write0(line);
#else
  std::fputs(line, stdout);
#endif
}
}  // namespace

int main() {
  controller.configure(Controller::Verified<NANFSMC_PRESET::kParams>{});
  for (int k = 0; k < NANFSMC_CHECK_STEPS; ++k) {
    const Scalar reference = k < 600 ? Scalar(10) : Scalar(15);
    const Scalar level = Scalar(5) + Scalar(0.0125) * Scalar(k % 800);  // the same numbers in the test
    print_bits(controller.step(reference, level, Scalar(0.01)).command);
  }
#ifdef NANFSMC_FW_SEMIHOSTING
  fw::exit(0);
#else
  return 0;
#endif
}
