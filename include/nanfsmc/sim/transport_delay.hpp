// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Transport delay of a sampled signal by a whole number of samples (ring buffer).
// Capacity is set at configuration; `push` neither allocates nor throws.
#include <vector>

namespace nanfsmc {

/// Transport delay by a whole number of samples (ring buffer); push neither allocates nor throws.
/// \tparam T the delayed value's type.
template <typename T>
class TransportDelay {
 public:
  TransportDelay() = default;
  /// delay_samples >= 0; the line starts filled with `initial`.
  TransportDelay(int delay_samples, const T& initial) { reset(delay_samples, initial); }
  /// Refills the line with initial for a delay of delay_samples (>= 0) samples. Allocates.
  void reset(int delay_samples, const T& initial) {
    buf_.assign(static_cast<std::size_t>(delay_samples > 0 ? delay_samples : 0) + 1, initial);
    head_ = 0;
  }
  /// Pushes the current sample and returns the one from delay_samples ago.
  T push(const T& x) {
    if (buf_.empty()) return x;  // default-constructed: no delay
    buf_[head_] = x;
    if (++head_ == buf_.size()) head_ = 0;  // no integer division per sample
    return buf_[head_];  // the oldest sample (== x when the delay is 0)
  }
  /// The delay in samples.
  int delay_samples() const { return buf_.empty() ? 0 : static_cast<int>(buf_.size()) - 1; }

 private:
  std::vector<T> buf_;
  std::size_t head_ = 0;
};

}  // namespace nanfsmc
