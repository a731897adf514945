// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Recorded closed-loop run. Columns are flat, row-major: sample k, channel c at [k * channels + c].
// Outputs are in the plant's output unit, commands in its input unit (output_unit, input_unit).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "nanfsmc/core/config_error.hpp"
#include "nanfsmc/core/status.hpp"

namespace nanfsmc {

/// A recorded closed-loop run: flat, row-major columns (sample k, channel c at k * channels + c).
/// Outputs in the plant's output unit, commands in its input unit. \tparam Scalar float or double.
template <typename Scalar>
struct Trace {
  int channels = 1;  ///< output channels (y, y_d, S, delta_bar, ...)
  int inputs = 1;    ///< plant inputs (u)
  int weights = 0;   ///< RBF weights per channel (0 for PID)
  std::string output_unit;  ///< the plant's output unit (e.g. "cm"), set by run_closed_loop
  std::string input_unit;   ///< the plant's input unit (e.g. "V"), set by run_closed_loop

  /// Sample times [s].
  std::vector<Scalar> t_s;
  std::vector<Scalar> reference;        ///< y_d            [k*channels + c]
  std::vector<Scalar> output_true;      ///< true output y  [k*channels + c]
  std::vector<Scalar> output_measured;  ///< sensor output  [k*channels + c]
  std::vector<Scalar> command;          ///< applied input  [k*inputs + i]
  std::vector<Scalar> u_hat;            ///< Eq. (6)        [k*channels + c]
  std::vector<Scalar> u_sd;             ///< Eq. (28)       [k*channels + c]
  std::vector<Scalar> S;                ///< Eq. (16)       [k*channels + c]
  std::vector<Scalar> delta_bar;        ///< gain in use    [k*channels + c]
  std::vector<Scalar> w;                ///< weights        [(k*channels + c)*weights + j]
  std::vector<StatusBits> status;       ///< Status bits OR-ed over channels (all 16)

  /// How many values a column holds per sample: one, one per output channel, one per plant input,
  /// or `weights` per channel.
  enum class Width { one, channels, inputs, weights };
  /// A column's name, member and width (Trace::columns()).
  struct Column {
    /// The key and CSV header, e.g. "output_true".
    const char* name;
    /// The member holding it.
    std::vector<Scalar> Trace::*values;
    /// How many values it holds per sample.
    Width width;
  };
  /// The real-valued columns in their order (`status` follows them): the keys of a trace and, within
  /// each run of equal widths channel by channel, the columns of its CSV (write_trace_csv).
  static constexpr std::array<Column, 10> columns() {
    return {{{"t_s", &Trace::t_s, Width::one},
             {"reference", &Trace::reference, Width::channels},
             {"output_true", &Trace::output_true, Width::channels},
             {"output_measured", &Trace::output_measured, Width::channels},
             {"command", &Trace::command, Width::inputs},
             {"u_hat", &Trace::u_hat, Width::channels},
             {"u_sd", &Trace::u_sd, Width::channels},
             {"S", &Trace::S, Width::channels},
             {"delta_bar", &Trace::delta_bar, Width::channels},
             {"w", &Trace::w, Width::weights}}};
  }
  /// Values per sample of a column of this width.
  int per_sample(Width width) const {
    return width == Width::one ? 1 : width == Width::inputs ? inputs : width == Width::channels ? channels : channels * weights;
  }

  /// Number of recorded samples.
  std::size_t size() const { return t_s.size(); }
  /// Values per sample of `col`, one of this trace's columns (found by its address); throws
  /// std::invalid_argument for a vector that is not one of them or a column of the wrong length.
  std::size_t width_of(const std::vector<Scalar>& col) const {
    for (const auto& column : columns())
      if (&(this->*column.values) == &col) {
        const auto width = static_cast<std::size_t>(per_sample(column.width));
        if (col.size() != size() * width)
          throw_if_error(detail::error(column.name, double(col.size()), "column size is not samples * values per sample"));
        return width;
      }
    throw_if_error(detail::error("col", double(col.size()), "not a column of this trace"));
    return 0;
  }
  /// Value c of sample k in column `col` (one of this trace's columns: its width is the trace's).
  Scalar at(const std::vector<Scalar>& col, std::size_t k, int c = 0) const {
    const std::size_t width = width_of(col);
    if (k >= size()) throw_if_error(detail::error("k", double(k), "out of range of the samples"));
    if (c < 0 || static_cast<std::size_t>(c) >= width) throw_if_error(detail::error("c", double(c), "out of range of the column's channels"));
    return col[k * width + static_cast<std::size_t>(c)];
  }
  /// One channel c (or input, for `command`) of a column of this trace as its own vector; the
  /// channel count is the trace's (channels, inputs or channels * weights per sample).
  std::vector<Scalar> channel(const std::vector<Scalar>& col, int c) const {
    const std::size_t width = width_of(col);
    if (c < 0 || static_cast<std::size_t>(c) >= width) throw_if_error(detail::error("c", double(c), "out of range of the column's channels"));
    std::vector<Scalar> out;
    out.reserve(size());
    for (std::size_t k = 0; k < size(); ++k) out.push_back(col[k * width + static_cast<std::size_t>(c)]);
    return out;
  }
  /// Deprecated: the width is the trace's; `width` must equal it (std::invalid_argument otherwise).
  [[deprecated("Trace::channel(col, c): the trace knows the column's width")]]
  std::vector<Scalar> channel(const std::vector<Scalar>& col, int c, int width) const {
    if (width < 0 || static_cast<std::size_t>(width) != width_of(col))
      throw_if_error(detail::error("width", double(width), "differs from the column's values per sample"));
    return channel(col, c);
  }
  /// Bytes one recorded sample takes in the columns above (the estimate of a run's memory).
  static std::size_t bytes_per_sample(int channels, int inputs, int weights) {
    const auto c = static_cast<std::size_t>(channels);
    return sizeof(Scalar) * (1 + 7 * c + static_cast<std::size_t>(inputs) + c * static_cast<std::size_t>(weights)) +
           sizeof(StatusBits);
  }
  /// Reserves n samples in every column.
  void reserve(std::size_t n) {
    for (auto* v : {&t_s}) v->reserve(n);
    for (auto* v : {&reference, &output_true, &output_measured, &u_hat, &u_sd, &S, &delta_bar})
      v->reserve(n * std::size_t(channels));
    command.reserve(n * std::size_t(inputs));
    w.reserve(n * std::size_t(channels) * std::size_t(weights));
    status.reserve(n);
  }
};

}  // namespace nanfsmc
