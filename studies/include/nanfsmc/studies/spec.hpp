// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Runs as data. A RunSpec names a plant, a controller and a scenario by kind and changes any of
// their parameters, and the rig's, by key:
//   plant.<field>        e.g. plant.C1 = 0.5            (the plant's own units, see its header)
//   controller.<field>   e.g. controller.Q_inv = 0.02   (MIMO: every channel, or channel[1].Q_inv)
//   rig.<field>          e.g. rig.delay_s = 1.75, rig.noise_std = 0.55, rig.seed = 3
//   scenario.time_scale  every time of the scenario multiplied (the levels stay)
//   metrics.settling_band  the +-band of the settling times (default 0.5 output units)
// Everything else comes from the presets of the plant family (the paper preset for the coupled
// tank), so a spec with no parameters is the preset run. The same spec gives the same row on
// any machine, thread count or batch split: every random number comes from rig.seed.
//
// A RunRow holds the metrics of one run as (name, value) pairs, so that a new metric is one new
// column and Python can build a table without knowing the plant:
//   per output channel (suffix "" for one channel, "_y1", "_y2", ... for several):
//     iae, ise, mae, itae             on the true output
//     iae_measured, ..., itae_measured  on the sensor signal (delayed, noisy), as a rig computes
//     ev<j>_t, ev<j>_target, ev<j>_peak, ev<j>_trough, ev<j>_overshoot, ev<j>_undershoot,
//     ev<j>_settling_s, ev<j>_tv     per event j = 1.. (reference steps and disturbances, in time
//                                    order; on the true output; NaN where undefined)
//   per plant input (suffix "" for one input, "_u1", ... for several): tv (total variation)
//   max_abs_w (largest |w_i| reached, NaN without an RBF network), samples, faults (samples whose
//   step was rejected), saturated (samples clipped at a command limit), wall_s (run time [s])
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "nanfsmc/metrics/error_indices.hpp"
#include "nanfsmc/metrics/transients.hpp"
#include "nanfsmc/sim/trace.hpp"
#include "nanfsmc/studies/fields.hpp"

namespace nanfsmc::studies {

struct RunSpec {
  std::string plant = "coupled_tank";  ///< coupled_tank | quadruple_tank_minimum_phase | quadruple_tank_nonminimum_phase | dc_motor_arm
  std::string controller = "nanfsmc";  ///< nanfsmc | ansmc | pid (| nanfsmc_cross on the quadruple tank)
  std::string scenario = "benchmark1";  ///< coupled_tank: benchmark1 | benchmark2; the others: benchmark
  std::vector<std::pair<std::string, Value>> params;  ///< applied in order over the presets
  bool keep_trace = false;             ///< record and return the whole trace (costly; metrics never need it)

  RunSpec& set(std::string key, Value v) {
    params.emplace_back(std::move(key), std::move(v));
    return *this;
  }
};

/// The results of one run on one output channel.
struct ChannelResult {
  ErrorIndices truth;                 ///< on the true output
  ErrorIndices measured;              ///< on the sensor signal
  std::vector<Transient> transients;  ///< per event, on the true output
};

struct RunRow {
  std::string error;  ///< empty when the run completed; else what was wrong with the spec
  std::vector<ChannelResult> channels;
  std::vector<double> tv;  ///< total variation of each plant input
  double max_abs_w = 0;    ///< NaN without an RBF network
  std::size_t samples = 0, faults = 0, saturated = 0;
  double wall_s = 0;       ///< run time [s] (a measurement: the one field that differs between runs)
  Trace<double> trace;     ///< empty unless keep_trace

  bool ok() const { return error.empty(); }
  /// The row as named metrics (the list above), for tables.
  std::vector<std::pair<std::string, double>> metrics() const;
  /// One metric by name; NaN when the row has none.
  double get(const std::string& name) const;
};

/// The kinds a spec can name, for documentation and error messages.
std::vector<std::string> plant_kinds();
std::vector<std::string> controller_kinds(const std::string& plant);
std::vector<std::string> scenario_kinds(const std::string& plant);
/// Every parameter key a spec with this plant and controller accepts, and its meaning, in the order
/// plant, controller, rig, scenario, metrics; std::invalid_argument for a kind not listed above.
std::vector<std::pair<std::string, std::string>> spec_parameters(const std::string& plant,
                                                                 const std::string& controller);

}  // namespace nanfsmc::studies
