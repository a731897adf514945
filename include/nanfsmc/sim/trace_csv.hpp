#pragma once
// Writes a Trace as CSV (one row per recorded sample). Desktop I/O, not for the control loop.
// Column names are unit-neutral (reference, output_true, output_measured, command, ...); the units
// are the plant's (Trace::output_unit, Trace::input_unit).
#include <cstdio>
#include <string>

#include "nanfsmc/sim/trace.hpp"

namespace nanfsmc {

/// Returns false if the file cannot be opened.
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
  for (std::size_t k = 0; k < tr.size(); ++k) {
    std::fprintf(f, "%.4f", double(tr.t_s[k]));
    for (int c = 0; c < ny; ++c)
      std::fprintf(f, ",%.6g,%.6g,%.6g", double(tr.reference[k * ny + c]), double(tr.output_true[k * ny + c]),
                   double(tr.output_measured[k * ny + c]));
    for (int i = 0; i < nu; ++i) std::fprintf(f, ",%.6g", double(tr.command[k * nu + i]));
    for (int c = 0; c < ny; ++c)
      std::fprintf(f, ",%.6g,%.6g,%.6g,%.6g", double(tr.u_hat[k * ny + c]), double(tr.u_sd[k * ny + c]),
                   double(tr.S[k * ny + c]), double(tr.delta_bar[k * ny + c]));
    for (int c = 0; c < ny; ++c)
      for (int j = 0; j < nw; ++j) std::fprintf(f, ",%.6g", double(tr.w[(k * ny + c) * nw + j]));
    std::fprintf(f, ",%u\n", unsigned(tr.status[k]));
  }
  return std::fclose(f) == 0;
}

}  // namespace nanfsmc
