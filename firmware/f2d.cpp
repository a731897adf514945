// SPDX-License-Identifier: BSD-3-Clause
// float -> double for the configuration-error path. ConfigError carries the offending value as a
// double (for its message); on a single-precision FPU the compiler calls the run-time helper
// __aeabi_f2d for that, and libgcc keeps it in one object with the soft-double adder (~1.4 KB of
// flash for code that only ever widens a float). This is the same conversion in integer
// arithmetic (exact: every float is a double). main.cpp checks it on a rejected parameter.
#include <cstdint>
#include <cstring>

extern "C" __attribute__((pcs("aapcs"))) double __aeabi_f2d(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  const std::uint64_t sign = std::uint64_t(b >> 31) << 63;
  std::uint32_t e = (b >> 23) & 0xffu, m = b & 0x7fffffu;
  std::uint64_t out;
  if (e == 0xffu) {
    out = sign | (std::uint64_t(0x7ff) << 52) | (std::uint64_t(m) << 29);  // inf, NaN (payload kept)
  } else if (e == 0) {
    if (m == 0) {
      out = sign;
    } else {  // subnormal float: normal double
      int ex = 1 - 127;
      while (!(m & 0x800000u)) {
        m <<= 1;
        --ex;
      }
      out = sign | (std::uint64_t(ex + 1023) << 52) | (std::uint64_t(m & 0x7fffffu) << 29);
    }
  } else {
    out = sign | (std::uint64_t(int(e) - 127 + 1023) << 52) | (std::uint64_t(m) << 29);
  }
  double d;
  std::memcpy(&d, &out, sizeof d);
  return d;
}
