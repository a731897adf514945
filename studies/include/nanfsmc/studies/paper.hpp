// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The paper reproduction, computed and rendered once (the C++ example 02 and `python -m nanfsmc
// paper` both call run_paper_study and write_paper_study):
//  1. calibrate the rig's transport delay and sensor noise on the PID results of Table III alone
//     (all seven Table II cases, benchmark 1) by a grid search;
//  2. run NANFSMC, ANSMC and PID case 1 on both benchmarks of the calibrated rig over seeds, and
//     the seven PID cases once (for the figure of the cases);
//  3. the same predictions at the next-best calibration points (sensitivity);
//  4. NANFSMC options beyond the paper next to the faithful preset.
// Every run is a RunSpec on the study engine.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "nanfsmc/studies/engine.hpp"

namespace nanfsmc::studies {

struct CalibrationGrid {
  std::vector<double> delay_s;
  std::vector<double> noise_std;  ///< [cm]
  std::vector<std::uint64_t> seeds;
  /// delay 0..3 s step 0.25 s, noise 0..0.6 cm step 0.05 cm, seeds 1, 2.
  static CalibrationGrid standard();
  /// delay 0, 1, 2, 3 s, noise 0, 0.1, 0.2 cm, seed 1 (--quick).
  static CalibrationGrid quick();
  std::size_t runs() const { return delay_s.size() * noise_std.size() * 7 * seeds.size(); }
};

struct CalibrationPoint {
  double delay_s = 0, noise_std = 0;
  std::array<double, 7> mae{};  ///< PID cases 1..7, benchmark 1, measured level, mean over seeds [cm]
  std::array<double, 7> iae{};  ///< the same for IAE [cm s]
  double objective = 0;
};

/// Mean over the seven Table II cases of ln(MAE_ours / MAE_paper)^2 on benchmark 1. MAE [cm] is the
/// one index whose scale the paper states unambiguously.
double calibration_objective(const std::array<double, 7>& mae);

struct CalibrationResult {
  CalibrationGrid grid;
  CalibrationPoint best;
  std::vector<CalibrationPoint> points;  ///< every grid point, delay major
  /// The n best points, best first.
  std::vector<CalibrationPoint> best_points(std::size_t n) const;
};

/// The RunSpec of PID case `pid_case` (1..7) of Table II on `scenario` of the paper rig.
RunSpec paper_spec(const std::string& controller, int benchmark, double delay_s, double noise_std, std::uint64_t seed,
                   int pid_case = 1);

CalibrationResult calibrate(const CalibrationGrid& grid, const BatchOptions& options = {});

struct Spread {
  double mean = 0, std = 0, min = 0, max = 0;  ///< std with n - 1
};
Spread spread(const std::vector<double>& v);

/// One controller on one benchmark over seeds; indices on the measured level, as on a rig.
struct BenchmarkRuns {
  int benchmark = 1;
  std::string controller;  ///< NANFSMC, ANSMC, PID
  std::vector<RunRow> runs;  ///< per seed (trace kept for the first seed when asked)
  Spread IAE, MAE, ITAE, ISE, TV;
};

/// NANFSMC, ANSMC and PID case 1 on benchmarks 1 and 2 for every seed:
/// benchmark 1 {NANFSMC, ANSMC, PID}, then benchmark 2 {...}.
std::vector<BenchmarkRuns> reproduce(double delay_s, double noise_std, const std::vector<std::uint64_t>& seeds,
                                     bool keep_first_trace, const BatchOptions& options = {});

/// Improvement of a over b in percent: 100 (b - a) / b.
inline double improvement_pct(double a, double b) { return 100.0 * (b - a) / b; }

struct VariantResult {
  std::string name;
  std::array<double, 2> IAE{}, TV{};  ///< [benchmark - 1], means over seeds
};
/// The NANFSMC options beyond the paper (name, parameter changes), the faithful preset first.
std::vector<std::pair<std::string, std::vector<std::pair<std::string, Value>>>> nanfsmc_option_variants();

struct PaperStudyOptions {
  bool quick = false;  ///< the quick calibration grid
  int seeds = 5;       ///< seeds 1..seeds for Tables IV and V
  BatchOptions batch{};
  /// Progress of the whole study: (done, total) runs; called from worker threads.
  std::function<void(std::size_t, std::size_t)> progress{};
};

struct PaperStudy {
  CalibrationResult calibration;
  std::vector<std::uint64_t> seeds;
  std::vector<BenchmarkRuns> runs;  ///< 6, as reproduce()
  std::vector<RunRow> pid_cases;    ///< PID cases 1..7 on benchmark 1 of the calibrated rig, seed 1, with traces
  std::vector<std::pair<CalibrationPoint, std::vector<BenchmarkRuns>>> sensitivity;  ///< 5 best points, seeds 1, 2
  std::vector<VariantResult> variants;
  double settling_band = 0.5;
};

/// The number of runs run_paper_study makes: each distinct run once (the parts of the study share runs).
std::size_t paper_study_runs(const PaperStudyOptions& o);
PaperStudy run_paper_study(const PaperStudyOptions& options);

std::string tables_markdown(const PaperStudy& s);
std::string tables_csv(const PaperStudy& s);
std::string calibration_csv(const PaperStudy& s);
/// Writes tables.md, tables.csv, calibration.csv and traces/{benchmark1,2}_{NANFSMC,ANSMC,PID}.csv,
/// traces/pid_case{1..7}.csv under out_dir, each to a temporary name first and renamed when
/// complete. Returns the paths written; throws std::runtime_error naming the file on failure.
std::vector<std::string> write_paper_study(const PaperStudy& s, const std::string& out_dir);

}  // namespace nanfsmc::studies
