// SPDX-License-Identifier: BSD-3-Clause
// nanfsmc._core: the pybind11 module. Thin: conversion only; the numbers come from the headers.
// Each area is bound in its own source file (bindings.hpp lists them).
#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  namespace b = nanfsmc::bindings;
  m.doc() =
      "nanfsmc C++ core: plants, controllers, rig, scenarios, closed-loop simulation, metrics, paper study.";
  m.attr("__version__") = NANFSMC_VERSION;
  // order: types before the functions whose signatures name them (stubs name Python classes)
  b::bind_sim(m);  // Rig, Scenario, Trace
  b::bind_plants(m);
  b::bind_controllers(m);
  b::bind_simulate(m);
  b::bind_python_plant(m);
  b::bind_plant_presets(m);
  b::bind_metrics(m);
  b::bind_study(m);
  b::bind_mimo(m);
  b::bind_recording(m);
  b::harden_classes(m);  // last: it covers every class bound above
}
