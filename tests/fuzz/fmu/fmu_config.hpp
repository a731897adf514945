// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The FMU configuration of the libFuzzer harness tests/fuzz/fuzz_fmu.cpp: the paper's NANFSMC
// (what cmake/nanfsmc_fmu.cmake generates for nanfsmc_add_fmu(... CONTROLLER nanfsmc)).
#include "nanfsmc/presets/paper.hpp"

namespace nanfsmc::fmu::config {
using Controller = nanfsmc::paper::NanfsmcController<double>;
inline Controller::Params preset() { return nanfsmc::paper::nanfsmc<double>(); }
constexpr const char* kModelIdentifier = "fuzz_nanfsmc";
constexpr const char* kGuid = "{fuzz}";
constexpr const char* kDescription = "fuzz";
constexpr const char* kOutputUnit = "cm";
constexpr const char* kCommandUnit = "V";
constexpr const char* kVersion = "fuzz";
constexpr double kStepSize = 0.01;
constexpr double kStopTime = 800;
}  // namespace nanfsmc::fmu::config
