// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The verdict study: which of the paper's claims hold on every rig the paper's PID evidence allows,
// and which depend on a rig property the paper does not give. Every run is a RunSpec on the study
// engine; no controller parameter is fitted to anything.
//
//  1. Readings. The paper's IAE, MAE and ITAE are one number scaled three ways (IAE/MAE ~ 590.6
//     and ITAE/IAE ~ 5906 for every controller), so at most one is in the unit it claims. The
//     rig's unknowns (delay x noise, and any rig effect) are calibrated on the PID runs alone under
//     each reading:
//       mae_cm      mean over the 7 Table II cases of ln(MAE_ours / MAE_paper)^2 (MAE in cm)
//       iae_cm_s    the same with IAE in cm s
//       scale_free  0.5 mean_j ((L_j - L_paper_j) / 0.5 cm)^2 over the 10 PID transient levels the
//                   text quotes (peak and trough after each step of benchmark 1 and each
//                   disturbance of benchmark 2; tolerance 0.5 cm, the reading of a figure)
//                   + 0.5 mean_k (ln(r_k / r_paper_k) / 0.05)^2 over the IAE ratios r_k =
//                   IAE_k / IAE_1 of cases 2..7 (tolerance 5 %); no absolute index enters.
//     Indices on the measured level (as a rig computes them); transients on the true level.
//  2. Region. The objective of a point is the mean over seeds of its per-seed objective; its seed
//     noise is the median over the grid of the standard error of that mean. The region of a
//     reading is every point within 2 sqrt(2) (two standard errors of a difference) of the best.
//  3. Verdict maps: NANFSMC against ANSMC and PID (case 1) on both benchmarks over the grid (IAE
//     on the true and measured level, mean settling time), and over C1, C2 (+-30 %) and Kp
//     (+-20 %) at a calibrated rig.
//  4. Rig effects (sim/sensor.hpp, sim/actuator.hpp) added to the calibration one at a time: how
//     much each improves each reading's fit, and whether any makes case 1 the best of the seven.
//  5. Claims: each of the paper's claims evaluated at every plausible rig (the union of the
//     regions, and each effect's best point); holds everywhere / depends / not reproduced.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "nanfsmc/studies/engine.hpp"

namespace nanfsmc::studies {

constexpr int kReadings = 3;
enum class Reading { mae_cm = 0, iae_cm_s = 1, scale_free = 2 };
const char* reading_name(int reading);

using ParamList = std::vector<std::pair<std::string, Value>>;

/// A rig (and plant) hypothesis: delay, white-noise sigma and any other rig./plant. changes.
struct RigPoint {
  double delay_s = 0, noise_std = 0;
  ParamList extra;
  std::string label() const;
};

struct VerdictGrid {
  std::vector<double> delay_s, noise_std;
  std::vector<std::uint64_t> seeds;
  ParamList extra;  ///< applied at every point (a rig effect, a plant change)
  /// delay 0..3 s step 0.25, noise 0..0.6 cm step 0.05, seeds 1..3.
  static VerdictGrid standard();
  /// delay 1, 2 s, noise 0.2, 0.5 cm, seeds 1, 2 (tests).
  static VerdictGrid tiny();
};

/// What one controller did on one benchmark (mean over seeds).
struct ControllerOutcome {
  double iae_measured = 0, iae_true = 0;
  double settling_s = 0;       ///< mean over the events (B1: steps 200/400/600 s; B2: disturbances 300/500 s);
                               ///< not settled counts as the time to the next event
  double overshoot_after_disturbance = 0;  ///< B2: max over the two disturbances of the overshoot [cm]
};

/// The PID evidence and the objectives at one grid point.
struct EvidencePoint {
  RigPoint rig;
  std::array<double, 7> mae{}, iae{};  ///< PID cases 1..7, benchmark 1, measured level, seed means
  std::array<double, 10> levels{};     ///< the quoted PID transient levels (paper order), seed means
  std::array<double, kReadings> objective{}, se{};  ///< mean over seeds of the per-seed objective, its standard error
  double levels_term = 0, ratios_term = 0;           ///< the two halves of scale_free (seed means)
  int best_case = 1;                                  ///< the PID case with the smallest IAE (1..7)
  bool has_controllers = false;
  std::array<ControllerOutcome, 2> nanfsmc{}, ansmc{}, pid{};  ///< [benchmark - 1]
};

struct Regions {
  VerdictGrid grid;
  std::vector<EvidencePoint> points;  ///< delay major
  std::array<std::size_t, kReadings> best{};
  std::array<double, kReadings> seed_noise{};  ///< median standard error of the objective
  std::array<std::vector<std::size_t>, kReadings> region;
  bool in_region(int reading, std::size_t i) const;
};

/// The quoted PID levels in the order of EvidencePoint::levels: (benchmark, event time, is_peak).
struct QuotedLevel {
  int benchmark;
  double t_event_s;
  bool peak;
  double value;
};
std::array<QuotedLevel, 10> quoted_pid_levels();

/// Objective of one reading from one seed's (or the mean) evidence.
double reading_objective(int reading, const std::array<double, 7>& mae, const std::array<double, 7>& iae,
                         const std::array<double, 10>& levels, double* levels_term = nullptr, double* ratios_term = nullptr);

/// The PID evidence (and, with controllers, NANFSMC and ANSMC on both benchmarks) over a grid,
/// and the three readings' regions.
Regions calibrate_readings(const VerdictGrid& grid, bool with_controllers, const BatchOptions& options = {});

/// One rig effect tried in the calibration: a rig key and the values tried (0 = off is added).
struct EffectSpec {
  std::string name, key;
  std::vector<double> values;
  ParamList fixed;  ///< other changes that come with it (e.g. a noise time constant)
};
std::vector<EffectSpec> standard_effects();

struct EffectResult {
  EffectSpec effect;
  std::vector<Regions> by_value;  ///< [0] off, then effect.values
  /// Per reading: best objective with the effect free, the value and point it takes, and
  /// whether case 1 is then the best PID case.
  std::array<double, kReadings> best_objective{}, best_value{}, off_objective{};
  std::array<RigPoint, kReadings> best_point{};
  std::array<int, kReadings> best_case{};
};

/// A plant map at one rig point: NANFSMC, ANSMC, PID on both benchmarks at C1, C2, Kp scaled.
struct PlantCell {
  double C1_scale = 1, C2_scale = 1, Kp_scale = 1;
  std::array<ControllerOutcome, 2> nanfsmc{}, ansmc{}, pid{};
};

/// Steady state of benchmark 2 (780..800 s) at one rig point, seed means.
struct SteadyState {
  double delta_bar_nanfsmc = 0, delta_bar_ansmc = 0;  ///< mean delta_bar
  double band_nanfsmc = 0, band_ansmc = 0;            ///< max |e| on the measured level [cm]
  double band_true_nanfsmc = 0, band_true_ansmc = 0;  ///< max |e| on the true level [cm]
};

struct Claim {
  std::string text, metric, figure;
  double paper = 0;                 ///< the paper's value (NaN: a statement without a number)
  double min = 0, max = 0;          ///< over the plausible rigs
  std::string verdict, where;       ///< holds everywhere / depends on the rig / not reproduced; where it flips
};

struct VerdictOptions {
  bool quick = false;  ///< tiny grids (a smoke run)
  BatchOptions batch{};
  std::function<void(const std::string& stage, std::size_t done, std::size_t total)> progress{};
};

struct VerdictStudy {
  Regions white;  ///< delay x white noise, with the controllers (the rig map)
  std::vector<EffectResult> effects;
  std::array<std::vector<PlantCell>, kReadings> plant_map;  ///< at each reading's best point
  std::vector<std::pair<RigPoint, EvidencePoint>> plausible;  ///< rigs the claims are judged on
  std::vector<SteadyState> steady;                            ///< per plausible rig
  std::vector<Claim> claims;
};

VerdictStudy run_verdict_study(const VerdictOptions& options);

std::string verdict_markdown(const VerdictStudy& s);
/// Writes verdict.md, calibration.csv (delay x noise, objectives, regions, controller outcomes),
/// effects.csv, plant_map.csv, plausible.csv and claims.csv under out_dir; returns the paths.
std::vector<std::string> write_verdict_study(const VerdictStudy& s, const std::string& out_dir);

}  // namespace nanfsmc::studies
