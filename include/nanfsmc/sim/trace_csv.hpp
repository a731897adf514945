// SPDX-License-Identifier: BSD-3-Clause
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

/// Calls cell(column, index within the sample, channel or input c, weight j, count n) for every
/// value of one sample in CSV order: the columns of Trace::columns(), each run of equal widths
/// channel by channel (reference1, output_true1, output_measured1, reference2, ...).
template <typename Scalar, typename Cell>
void for_each_csv_value(const Trace<Scalar>& tr, Cell&& cell) {
  using W = typename Trace<Scalar>::Width;
  constexpr auto cols = Trace<Scalar>::columns();
  for (std::size_t a = 0; a < cols.size();) {
    std::size_t b = a + 1;
    while (b < cols.size() && cols[b].width == cols[a].width) ++b;
    const W width = cols[a].width;
    const int n = width == W::one ? 1 : (width == W::inputs ? tr.inputs : tr.channels);
    const int nw = width == W::weights ? tr.weights : 1;
    for (int c = 0; c < n; ++c)
      for (std::size_t i = a; i < b; ++i)
        for (int j = 0; j < nw; ++j) cell(cols[i], c * nw + j, c, j, n);
    a = b;
  }
}

/// Returns false if the file cannot be opened or written.
template <typename Scalar>
bool write_trace_csv(const Trace<Scalar>& tr, const std::string& path) {
  using Column = typename Trace<Scalar>::Column;
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  std::string line;
  for_each_csv_value(tr, [&](const Column& col, int, int c, int j, int n) {
    if (!line.empty()) line += ',';
    line += col.name;
    if (col.width == Trace<Scalar>::Width::weights)
      line += (tr.channels == 1 ? "" : std::to_string(c + 1)) + "_" + std::to_string(j + 1);
    else if (n > 1)
      line += std::to_string(c + 1);
  });
  line += ",status\n";
  bool ok = std::fwrite(line.data(), 1, line.size(), f) == line.size();
  for (std::size_t k = 0; k < tr.size() && ok; ++k) {
    line.clear();
    for_each_csv_value(tr, [&](const Column& col, int index, int, int, int) {
      const auto per_sample = static_cast<std::size_t>(tr.per_sample(col.width));
      const double x = double((tr.*col.values)[k * per_sample + static_cast<std::size_t>(index)]);
      const bool first = line.empty();  // t_s: "%.4f"
      detail::append_number(line, first ? 0 : ',', x, first ? 4 : 6, first);
    });
    line += ',';
    line += std::to_string(unsigned(tr.status[k]));
    line += '\n';
    ok = std::fwrite(line.data(), 1, line.size(), f) == line.size();
  }
  return std::fclose(f) == 0 && ok;
}

}  // namespace nanfsmc
