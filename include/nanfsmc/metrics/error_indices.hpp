// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Error-based performance indices (Tables III-V), standard definitions in seconds, computed by
// the rectangle rule on the samples of e = y_d - y:
//   IAE = sum |e_k| Ts      [unit s]      ISE = sum e_k^2 Ts        [unit^2 s]
//   MAE = mean |e_k|        [unit]        ITAE = sum t_k |e_k| Ts   [unit s^2]
// (unit: the plant's output unit). ErrorIndexAccumulator computes them one sample at a time while
// a run goes on; error_indices() over recorded vectors is that accumulator run over them, so both
// give the same numbers to the last bit. The paper's tables use another scale (IAE/MAE ~ 590 s in
// runs of ~800 s, ITAE/IAE ~ 5900 s): compare ours with theirs by ratios between controllers.
// error_indices() checks its vectors: equal sizes, times finite and strictly increasing (else
// std::invalid_argument naming t_s, reference or output). On non-uniform times (an interval more
// than 0.1 % off the first, beyond Scalar's rounding of t) it holds each e_k over its own interval
// [t_k, t_k+1) (the last over the interval before it) instead of Ts, and MAE is the time average.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "nanfsmc/core/config_error.hpp"

namespace nanfsmc {

/// Error indices of one run (standard definitions in seconds, rectangle rule).
struct ErrorIndices {
  /// @{
  /// IAE [unit s], ISE [unit^2 s], MAE [unit], ITAE [unit s^2] (unit: the plant's output unit).
  double IAE = 0, ISE = 0, MAE = 0, ITAE = 0;
  /// @}
  /// Number of samples summed.
  std::size_t samples = 0;
};

/// The error indices computed one sample at a time while a run goes on.
class ErrorIndexAccumulator {
 public:
  /// An accumulator for samples Ts_s [s] apart.
  explicit ErrorIndexAccumulator(double Ts_s = 0) : Ts_(Ts_s) {}
  /// Adds the error e [output unit] of the sample at time t_s [s].
  void add(double t_s, double e) {
    const double a = std::fabs(e);
    m_.IAE += a * Ts_;
    m_.ISE += e * e * Ts_;
    m_.ITAE += t_s * a * Ts_;
    ++m_.samples;
  }
  /// The indices of the samples so far.
  ErrorIndices result() const {
    ErrorIndices r = m_;
    r.MAE = r.samples > 0 ? r.IAE / (Ts_ * double(r.samples)) : 0.0;
    return r;
  }

 private:
  double Ts_;
  ErrorIndices m_{};
};

/// Total variation sum |u_k - u_{k-1}|, one sample at a time.
class TotalVariationAccumulator {
 public:
  /// Adds the command u [input unit] of the next sample.
  void add(double u) {
    if (primed_) tv_ += std::fabs(u - last_);
    last_ = u;
    primed_ = true;
  }
  /// sum |u_k - u_{k-1}| so far [input unit].
  double result() const { return tv_; }

 private:
  double tv_ = 0, last_ = 0;
  bool primed_ = false;
};

namespace detail {
/// Throws std::invalid_argument unless `column` has t_s's size (`name`: the column's name).
template <typename Scalar>
void require_same_size(const char* name, const std::vector<Scalar>& column, std::size_t n) {
  if (column.size() != n) throw_if_error(error(name, double(column.size()), "its size must equal t_s's (one value per sample)"));
}
/// Throws std::invalid_argument unless every t_s is finite and each one greater than the one before.
template <typename Scalar>
void require_increasing_times(const std::vector<Scalar>& t_s) {
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    throw_if_error(require_finite("t_s", t_s[k], int(k)));
    if (k > 0 && !(t_s[k] > t_s[k - 1])) throw_if_error(error("t_s", double(t_s[k]), "times must be strictly increasing", int(k)));
  }
}
}  // namespace detail

/// e = reference - output over samples [begin, end) (see the header comment: equally spaced t_k,
/// or each sample held over its own interval).
template <typename Scalar>
ErrorIndices error_indices(const std::vector<Scalar>& t_s, const std::vector<Scalar>& reference,
                           const std::vector<Scalar>& output, std::size_t begin = 0,
                           std::size_t end = static_cast<std::size_t>(-1)) {
  detail::require_same_size("reference.size", reference, t_s.size());
  detail::require_same_size("output.size", output, t_s.size());
  detail::require_increasing_times(t_s);
  end = std::min(end, t_s.size());
  if (end <= begin + 1) return {};
  const double Ts = double(t_s[begin + 1] - t_s[begin]);
  bool uniform = true;
  for (std::size_t k = begin + 1; k + 1 < end && uniform; ++k) {
    const double rounding = 8 * double(std::numeric_limits<Scalar>::epsilon()) * std::fabs(double(t_s[k + 1]));
    uniform = std::fabs(double(t_s[k + 1] - t_s[k]) - Ts) <= 1e-3 * Ts + rounding;
  }
  if (uniform) {
    ErrorIndexAccumulator acc(Ts);
    for (std::size_t k = begin; k < end; ++k) acc.add(double(t_s[k]), double(reference[k]) - double(output[k]));
    return acc.result();
  }
  ErrorIndices m;
  double held_s = 0;
  for (std::size_t k = begin; k < end; ++k) {
    const double dt = k + 1 < end ? double(t_s[k + 1]) - double(t_s[k]) : double(t_s[k]) - double(t_s[k - 1]);
    const double e = double(reference[k]) - double(output[k]), a = std::fabs(e);
    m.IAE += a * dt;
    m.ISE += e * e * dt;
    m.ITAE += double(t_s[k]) * a * dt;
    held_s += dt;
    ++m.samples;
  }
  m.MAE = m.IAE / held_s;
  return m;
}

/// Total variation of a command, sum |u_k - u_{k-1}| [input unit].
template <typename Scalar>
double total_variation(const std::vector<Scalar>& u, std::size_t begin = 0, std::size_t end = static_cast<std::size_t>(-1)) {
  end = std::min(end, u.size());
  TotalVariationAccumulator acc;
  for (std::size_t k = begin; k < end; ++k) acc.add(double(u[k]));
  return acc.result();
}

}  // namespace nanfsmc
