// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The paper's experiments on the virtual rig: the two benchmarks (Sec. IV.A-B) and the rig
// (sample time, sub-steps, pump limits; delay and noise as calibrated on Table III). Desktop code:
// scenarios hold std::vector; the controller presets are in presets/paper.hpp.
#include <cstdint>

#include "nanfsmc/presets/paper.hpp"
#include "nanfsmc/sim/rig.hpp"
#include "nanfsmc/sim/scenario.hpp"

namespace nanfsmc::paper {

/// Reference steps at 0, 200, 400, 600 s over 800 s: the paper's figures run to ~800 s and
/// every event its text names fits these times.
template <typename Scalar>
Scenario<Scalar> benchmark(int which) {
  Scenario<Scalar> s;
  s.duration_s = Scalar(800);
  if (which == 1) {
    s.name = "benchmark1";
    s.reference = {{{{Scalar(0), Scalar(10)}, {Scalar(200), Scalar(17)}, {Scalar(400), Scalar(22)}, {Scalar(600), Scalar(13)}}}};
  } else if (which == 2) {
    s.name = "benchmark2";
    s.reference = {{{{Scalar(0), Scalar(10)}, {Scalar(200), Scalar(17)}, {Scalar(400), Scalar(20)}, {Scalar(600), Scalar(13)}}}};
    // Sec. IV.B: water equal to 7 cm of level poured into the measured tank (tank 2, index 1).
    s.disturbances = {{Scalar(300), 1, Scalar(7)}, {Scalar(500), 1, Scalar(7)}};
  } else {
    throw_if_error(detail::error("benchmark", which, "the paper has benchmarks 1 and 2"));
  }
  return s;
}
/// Benchmark 1: benchmark<Scalar>(1).
template <typename Scalar> Scenario<Scalar> benchmark1() { return benchmark<Scalar>(1); }
/// Benchmark 2: benchmark<Scalar>(2).
template <typename Scalar> Scenario<Scalar> benchmark2() { return benchmark<Scalar>(2); }

/// RK4 sub-steps per sample of the paper rig. One suffices: against 64 sub-steps the level differs by
/// < 3e-5 cm on both benchmarks, open and closed loop (largest at the empty-tank start, where
/// sqrt(x) is not smooth), the tolerance being 1e-4 cm (tests/sim/test_rig_substeps.cpp).
constexpr int kRigSubsteps = 1;

/// The rig at 100 Hz (the paper gives no sample time); delay and noise are set by the calibration.
template <typename Scalar>
RigConfig<Scalar> rig(Scalar delay_s = Scalar(0), Scalar noise_std = Scalar(0), std::uint64_t seed = 1) {
  RigConfig<Scalar> r;
  r.Ts_s = Scalar(0.01);
  r.substeps = kRigSubsteps;
  r.delay_s = delay_s;
  r.noise_std = noise_std;
  r.seed = seed;
  r.u_min = Scalar(0);
  r.u_max = Scalar(12);
  return r;
}

/// The rig as calibrated on Table III by study::calibrate with CalibrationGrid::standard()
/// (printed by examples/02_paper_reproduction; tests/sim/test_closed_loop.cpp re-checks that the
/// calibration still lands here). The delay/noise trade-off is a shallow valley: see docs/explanation/verdict.md.
constexpr double kCalibratedDelay_s = 1.75;
/// The calibrated sensor-noise standard deviation [cm].
constexpr double kCalibratedNoiseStd_cm = 0.55;
/// The calibrated rig: rig(kCalibratedDelay_s, kCalibratedNoiseStd_cm, seed).
template <typename Scalar>
RigConfig<Scalar> calibrated_rig(std::uint64_t seed = 1) {
  return rig<Scalar>(Scalar(kCalibratedDelay_s), Scalar(kCalibratedNoiseStd_cm), seed);
}

}  // namespace nanfsmc::paper
