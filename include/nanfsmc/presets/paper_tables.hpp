// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The published results (Tables III-V; transients quoted in Sec. IV.A-B from Figs. 11-12),
// for setting ours side by side. Units as printed in the paper (see metrics/error_indices.hpp on
// the paper's scale).
#include <array>
#include <limits>

namespace nanfsmc::paper {

/// Published error indices of one controller and benchmark (the paper's own scale).
struct PublishedIndices {
  /// @{
  /// IAE, MAE, ITAE as printed in Tables III-V.
  double IAE, MAE, ITAE;
/// @}
};

/// Table III: PID cases 1..7 on benchmark 1.
constexpr std::array<PublishedIndices, 7> kTable3 = {{{478.467, 0.808, 2.832e6},
                                                      {572.071, 0.966, 3.386e6},
                                                      {509.696, 0.861, 3.017e6},
                                                      {534.829, 0.903, 3.166e6},
                                                      {481.773, 0.814, 2.852e6},
                                                      {485.603, 0.820, 2.874e6},
                                                      {504.112, 0.852, 2.984e6}}};

/// Tables IV (benchmark 1) and V (benchmark 2): {NANFSMC, ANSMC, PID case 1}.
constexpr std::array<PublishedIndices, 3> kTable4 = {{{444.0404, 0.7518, 2.6225e6},
                                                      {582.5631, 0.9864, 3.4406e6},
                                                      {478.4671, 0.8101, 2.8258e6}}};
/// Table V (benchmark 2): {NANFSMC, ANSMC, PID case 1}.
constexpr std::array<PublishedIndices, 3> kTable5 = {{{587.664, 0.9955, 3.469e6},
                                                      {761.7629, 1.2905, 4.4967e6},
                                                      {684.7973, 1.1601, 4.0424e6}}};

/// A transient quoted in the text: peak and trough levels [cm] after the event and the settling
/// (or recovery) time [s]. NaN = not quoted; "no overshoot/undershoot" is quoted as the target;
/// settling quoted as "more than 100 s" is stored as 100 with at_least = true.
struct PublishedTransient {
  /// Benchmark 1 or 2.
  int benchmark;
  /// Time of the event [s].
  double t_event_s;
  /// Reference after the event [cm].
  double target;
  int controller;  ///< 0 NANFSMC, 1 ANSMC, 2 PID
  /// @{
  /// Peak and trough levels [cm], settling time [s] (NaN: not quoted).
  double peak, trough, settling_s;
  /// @}
  /// True when the settling time is quoted as "more than".
  bool at_least;
};

/// Quiet NaN: a figure the text does not quote.
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// The transients quoted in the text (Figs. 11-12, Sec. IV).
constexpr std::array<PublishedTransient, 15> kTransients = {{
    // Benchmark 1 (Fig. 11, Sec. IV.A)
    {1, 200, 17, 2, 21.4, 15.5, 100, false},
    {1, 200, 17, 0, 18.0, 17.0, 50, false},
    {1, 200, 17, 1, 18.0, 17.0, 90, false},
    {1, 400, 22, 2, 25.0, 20.8, 100, false},
    {1, 400, 22, 0, 23.0, 22.0, 52, false},
    {1, 400, 22, 1, 23.0, 22.0, 82, false},
    {1, 600, 13, 2, 14.5, 10.0, 100, true},
    {1, 600, 13, 0, 13.0, 12.5, 40, false},
    {1, 600, 13, 1, 13.0, 12.1, 60, false},
    // Benchmark 2 disturbances (Fig. 12, Sec. IV.B)
    {2, 300, 17, 2, 19.6, 12.2, 100, true},
    {2, 300, 17, 0, 17.0, 16.1, 48, false},
    {2, 300, 17, 1, 17.0, 15.9, 75, false},
    {2, 500, 20, 2, 21.4, 17.0, 100, true},
    {2, 500, 20, 0, 20.0, 19.0, 52, false},
    {2, 500, 20, 1, 20.0, 18.0, 82, false},
}};

}  // namespace nanfsmc::paper
