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
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace nanfsmc {

struct Transient {
  double t_event_s = 0;
  double target = 0;
  double peak = std::numeric_limits<double>::quiet_NaN();
  double trough = std::numeric_limits<double>::quiet_NaN();
  double overshoot = 0;
  double undershoot = 0;
  double settling_s = std::numeric_limits<double>::quiet_NaN();
  double band = 0;
  double total_variation_command = std::numeric_limits<double>::quiet_NaN();  ///< NaN when u not given
};

template <typename Scalar>
std::vector<Transient> transients(const std::vector<Scalar>& t_s, const std::vector<Scalar>& reference,
                                  const std::vector<Scalar>& output, std::vector<double> event_times_s,
                                  double band = 0.5, const std::vector<Scalar>& command = {}) {
  std::vector<Transient> out;
  std::sort(event_times_s.begin(), event_times_s.end());
  const std::size_t n = t_s.size();
  for (std::size_t i = 0; i < event_times_s.size(); ++i) {
    const double t0 = event_times_s[i];
    const double t1 = i + 1 < event_times_s.size() ? event_times_s[i + 1] : std::numeric_limits<double>::infinity();
    std::size_t b = 0;
    while (b < n && double(t_s[b]) < t0) ++b;
    std::size_t e = b;
    while (e < n && double(t_s[e]) < t1) ++e;
    if (e <= b + 1) continue;
    // The target is taken one sample after the event (the new reference).
    Transient tr;
    tr.t_event_s = t0;
    tr.band = band;
    tr.target = double(reference[std::min(b + 1, e - 1)]);
    const double r = tr.target;
    const double s0 = double(output[b]) - r;
    std::size_t c = b;
    while (c < e && (double(output[c]) - r) * s0 > 0) ++c;  // first crossing
    if (c < e) {
      double pk = -std::numeric_limits<double>::infinity(), tg = std::numeric_limits<double>::infinity();
      for (std::size_t k = c; k < e; ++k) {
        pk = std::max(pk, double(output[k]));
        tg = std::min(tg, double(output[k]));
      }
      tr.peak = pk;
      tr.trough = tg;
      tr.overshoot = std::max(0.0, pk - r);
      tr.undershoot = std::max(0.0, r - tg);
    }
    std::size_t last_out = e;  // last sample outside the band
    for (std::size_t k = e; k-- > b;)
      if (std::fabs(double(output[k]) - r) > band) { last_out = k; break; }
    if (last_out == e) tr.settling_s = 0;
    else if (last_out + 1 < e) tr.settling_s = double(t_s[last_out + 1]) - t0;
    if (command.size() == n) {
      tr.total_variation_command = 0;
      for (std::size_t k = b + 1; k < e; ++k) tr.total_variation_command += std::fabs(double(command[k]) - double(command[k - 1]));
    }
    out.push_back(tr);
  }
  return out;
}

}  // namespace nanfsmc
