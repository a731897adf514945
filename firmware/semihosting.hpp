// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// ARM semihosting exit (SYS_EXIT, ADP_Stopped_ApplicationExit): ends the run under an emulator
// (qemu-system-arm -semihosting). On a board without a debugger it would halt at the breakpoint.
namespace fw {
[[noreturn]] inline void exit(int code) {
  static volatile unsigned block[2];
  block[0] = 0x20026u;  // ADP_Stopped_ApplicationExit
  block[1] = unsigned(code);
  register unsigned r0 asm("r0") = 0x20u;  // SYS_EXIT_EXTENDED
  register volatile unsigned* r1 asm("r1") = block;
  asm volatile("bkpt 0xab" : : "r"(r0), "r"(r1) : "memory");
  for (;;) {
  }
}
}  // namespace fw

namespace fw {
/// Writes a NUL-terminated string to the debugger's console (SYS_WRITE0).
inline void write0(const char* s) {
  register unsigned r0 asm("r0") = 0x04u;  // SYS_WRITE0
  register const char* r1 asm("r1") = s;
  asm volatile("bkpt 0xab" : : "r"(r0), "r"(r1) : "memory");
}
}  // namespace fw
