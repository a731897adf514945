// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Transient figures per event (reference step or disturbance), as the paper reads them off
// Figs. 11-12. For the segment from an event to the next event (target r = y_d after the event):
//  - first crossing: the first sample where the output reaches r (from either side);
//  - peak / trough: max / min output after the first crossing (the paper's "overshoot of
//    21.4 cm" and "undershoot of 15.5 cm" are such levels);
//  - overshoot = max(0, peak - r), undershoot = max(0, r - trough);
//  - settling_s: time from the event until the output stays within +-band of r to the end of
//    the segment (NaN if it never does);
//  - total_variation_command: sum |u_k - u_{k-1}| over the segment, when the command u is given.
// TransientAccumulator computes them one sample at a time while a run goes on (a sample belongs to
// the segment of the last event at or before it; the target is the reference one sample after the
// event, so a segment's first sample is held until its second arrives); transients() over recorded
// vectors is that accumulator run over them. Both throw std::invalid_argument for a band that is
// not finite and > 0 or a non-finite event time; transients() also for columns whose sizes differ
// from t_s's (command: empty or the same size) and times not finite and strictly increasing.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "nanfsmc/metrics/error_indices.hpp"

namespace nanfsmc {

/// Transient figures of one event (reference step or disturbance), read as in Figs. 11-12.
struct Transient {
  /// Time of the event [s].
  double t_event_s = 0;
  /// Reference after the event [output unit].
  double target = 0;
  /// Largest output after the first crossing of the target [output unit] (NaN if none).
  double peak = std::numeric_limits<double>::quiet_NaN();
  /// Smallest output after the first crossing of the target [output unit] (NaN if none).
  double trough = std::numeric_limits<double>::quiet_NaN();
  /// max(0, peak - target) [output unit].
  double overshoot = 0;
  /// max(0, target - trough) [output unit].
  double undershoot = 0;
  /// Time from the event until the output stays within +-band of the target [s] (NaN: never).
  double settling_s = std::numeric_limits<double>::quiet_NaN();
  /// The settling band used [output unit].
  double band = 0;
  double total_variation_command = std::numeric_limits<double>::quiet_NaN();  ///< NaN when u not given
};

/// The transients of every event computed one sample at a time while a run goes on.
class TransientAccumulator {
 public:
  TransientAccumulator() = default;
  /// event_times_s in any order; band: the +-band of the settling time; with_command: whether
  /// add() is given the command (else total_variation_command stays NaN).
  TransientAccumulator(std::vector<double> event_times_s, double band, bool with_command)
      : events_(std::move(event_times_s)), band_(band), with_command_(with_command) {
    throw_if_error(detail::require_positive("band", band));
    for (std::size_t i = 0; i < events_.size(); ++i) throw_if_error(detail::require_finite("event_times_s", events_[i], int(i)));
    std::sort(events_.begin(), events_.end());
  }

  /// Adds a sample: time t_s [s], reference and output [output unit], command [input unit].
  void add(double t_s, double reference, double output, double command = 0) {
    std::size_t seg = next_;
    while (seg < events_.size() && events_[seg] <= t_s) ++seg;
    if (seg != next_) {  // a new segment starts at this sample (events passed without samples are skipped)
      finish();
      next_ = seg;
      n_ = 0;
    }
    if (next_ == 0) return;  // before the first event
    if (n_ == 0) {
      first_ = {t_s, output, command};
      n_ = 1;
      return;
    }
    if (n_ == 1) {  // the target is known from the second sample on
      open(reference);
      process(first_.t, first_.y, first_.u);
    }
    process(t_s, output, command);
    ++n_;
  }

  /// The transients of every event with at least two samples, in time order.
  std::vector<Transient> result() {
    finish();
    n_ = 0;
    return out_;
  }

 private:
  struct Sample { double t, y, u; };
  void open(double reference) {
    tr_ = Transient{};
    tr_.t_event_s = events_[next_ - 1];
    tr_.band = band_;
    tr_.target = reference;
    s0_ = first_.y - reference;
    crossed_ = false;
    any_out_ = prev_out_ = false;
    settle_ = 0;
    pk_ = -std::numeric_limits<double>::infinity();
    tg_ = std::numeric_limits<double>::infinity();
    tv_ = 0;
    have_u_ = false;
  }
  void process(double t, double y, double u) {
    const double r = tr_.target;
    if (!crossed_ && !((y - r) * s0_ > 0)) crossed_ = true;  // first crossing
    if (crossed_) {
      pk_ = std::max(pk_, y);
      tg_ = std::min(tg_, y);
    }
    if (prev_out_) settle_ = t - tr_.t_event_s;  // the sample after the latest one outside the band
    prev_out_ = std::fabs(y - r) > band_;
    any_out_ = any_out_ || prev_out_;
    if (have_u_) tv_ += std::fabs(u - u_last_);
    u_last_ = u;
    have_u_ = true;
  }
  void finish() {
    if (next_ == 0 || n_ < 2) return;
    if (crossed_) {
      tr_.peak = pk_;
      tr_.trough = tg_;
      tr_.overshoot = std::max(0.0, pk_ - tr_.target);
      tr_.undershoot = std::max(0.0, tr_.target - tg_);
    }
    tr_.settling_s = !any_out_ ? 0.0 : (prev_out_ ? std::numeric_limits<double>::quiet_NaN() : settle_);
    if (with_command_) tr_.total_variation_command = tv_;
    out_.push_back(tr_);
    n_ = 0;
  }

  std::vector<double> events_;
  double band_ = 0.5;
  bool with_command_ = false;
  std::size_t next_ = 0;  ///< index of the first event after the current segment's start
  std::size_t n_ = 0;     ///< samples in the current segment so far
  Sample first_{};
  Transient tr_{};
  double s0_ = 0, settle_ = 0, pk_ = 0, tg_ = 0, tv_ = 0, u_last_ = 0;
  bool crossed_ = false, any_out_ = false, prev_out_ = false, have_u_ = false;
  std::vector<Transient> out_;
};

/// The transients of every event in event_times_s [s] over recorded vectors (settling band +-band
/// [output unit]; command optional, for total_variation_command).
template <typename Scalar>
std::vector<Transient> transients(const std::vector<Scalar>& t_s, const std::vector<Scalar>& reference,
                                  const std::vector<Scalar>& output, std::vector<double> event_times_s,
                                  double band = 0.5, const std::vector<Scalar>& command = {}) {
  detail::require_same_size("reference.size", reference, t_s.size());
  detail::require_same_size("output.size", output, t_s.size());
  if (!command.empty()) detail::require_same_size("command.size", command, t_s.size());
  detail::require_increasing_times(t_s);
  const bool with_command = !command.empty();
  TransientAccumulator acc(std::move(event_times_s), band, with_command);
  for (std::size_t k = 0; k < t_s.size(); ++k)
    acc.add(double(t_s[k]), double(reference[k]), double(output[k]), with_command ? double(command[k]) : 0.0);
  return acc.result();
}

}  // namespace nanfsmc
