// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Fixtures shared by the rig tests: a controller that isolates the rig from any control law, and a
// flat reference.
#include "nanfsmc/simulation.hpp"

namespace nanfsmc::test {
// Holds a constant command and records nothing else: isolates the rig from any control law.
struct ConstantCommand {
  double u = 3.0;
  StepResult<double> step(double, double, double) { return {u, Status::ok}; }
};
inline Scenario<double> flat(double duration, double level = 10) {
  Scenario<double> s;
  s.duration_s = duration;
  s.reference = {{{{0.0, level}}}};
  return s;
}
}  // namespace nanfsmc::test
