#pragma once
// Writes a Trace as CSV (one row per recorded sample). Desktop I/O, not for the control loop.
// Column names are unit-neutral (reference, output_true, output_measured, command, ...); the units
// are the plant's (Trace::output_unit, Trace::input_unit). Numbers: t_s as "%.4f", the rest as
// "%.6g". Where the standard library has floating-point std::to_chars it formats them (the same
// text, as the standard defines it by printf, several times faster: traces of 80 000 rows are
// written on every paper reproduction); elsewhere std::snprintf.
#include <cstdio>
#include <string>

#if __has_include(<charconv>)
#include <charconv>
#endif

#include "nanfsmc/sim/trace.hpp"

namespace nanfsmc {
namespace detail {
/// Appends a separator and x printed as "%.<precision>g" (fixed: "%.<precision>f") to line.
inline void append_number(std::string& line, char sep, double x, int precision, bool fixed = false) {
  char buf[352];  // "%.4f" of the largest double: 309 digits, the point, 4 decimals, sign
  buf[0] = sep;
  char* begin = sep ? buf + 1 : buf;
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
  const auto r = std::to_chars(begin, buf + sizeof buf, x, fixed ? std::chars_format::fixed : std::chars_format::general, precision);
  line.append(buf, r.ec == std::errc() ? r.ptr : begin);
#else
  const int n = std::snprintf(begin, sizeof buf - 1, fixed ? "%.*f" : "%.*g", precision, x);
  line.append(buf, begin + (n > 0 && n < int(sizeof buf) - 1 ? n : 0));
#endif
}
}  // namespace detail

/// Returns false if the file cannot be opened or written.
template <typename Scalar>
bool write_trace_csv(const Trace<Scalar>& tr, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  const int ny = tr.channels, nu = tr.inputs, nw = tr.weights;
  auto sfx = [&](const char* base, int c, int n) {
    return n == 1 ? std::string(base) : std::string(base) + std::to_string(c + 1);
  };
  std::fprintf(f, "t_s");
  for (int c = 0; c < ny; ++c)
    std::fprintf(f, ",%s,%s,%s", sfx("reference", c, ny).c_str(), sfx("output_true", c, ny).c_str(),
                 sfx("output_measured", c, ny).c_str());
  for (int i = 0; i < nu; ++i) std::fprintf(f, ",%s", sfx("command", i, nu).c_str());
  for (int c = 0; c < ny; ++c)
    std::fprintf(f, ",%s,%s,%s,%s", sfx("u_hat", c, ny).c_str(), sfx("u_sd", c, ny).c_str(), sfx("S", c, ny).c_str(),
                 sfx("delta_bar", c, ny).c_str());
  for (int c = 0; c < ny; ++c)
    for (int j = 0; j < nw; ++j) std::fprintf(f, ",w%s_%d", ny == 1 ? "" : std::to_string(c + 1).c_str(), j + 1);
  std::fprintf(f, ",status\n");
  std::string line;
  bool ok = true;
  for (std::size_t k = 0; k < tr.size() && ok; ++k) {
    line.clear();
    detail::append_number(line, 0, double(tr.t_s[k]), 4, true);
    for (int c = 0; c < ny; ++c) {
      detail::append_number(line, ',', double(tr.reference[k * ny + c]), 6);
      detail::append_number(line, ',', double(tr.output_true[k * ny + c]), 6);
      detail::append_number(line, ',', double(tr.output_measured[k * ny + c]), 6);
    }
    for (int i = 0; i < nu; ++i) detail::append_number(line, ',', double(tr.command[k * nu + i]), 6);
    for (int c = 0; c < ny; ++c) {
      detail::append_number(line, ',', double(tr.u_hat[k * ny + c]), 6);
      detail::append_number(line, ',', double(tr.u_sd[k * ny + c]), 6);
      detail::append_number(line, ',', double(tr.S[k * ny + c]), 6);
      detail::append_number(line, ',', double(tr.delta_bar[k * ny + c]), 6);
    }
    for (int c = 0; c < ny; ++c)
      for (int j = 0; j < nw; ++j) detail::append_number(line, ',', double(tr.w[(k * ny + c) * nw + j]), 6);
    line += ',';
    line += std::to_string(unsigned(tr.status[k]));
    line += '\n';
    ok = std::fwrite(line.data(), 1, line.size(), f) == line.size();
  }
  return std::fclose(f) == 0 && ok;
}

}  // namespace nanfsmc
