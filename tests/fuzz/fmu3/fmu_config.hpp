// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The FMU configuration of the FMI 3.0 libFuzzer harness tests/fuzz/fuzz_fmu3.cpp: the FMI 2.0
// harness's (the paper's NANFSMC), built for FMI 3.0.
#include "../fmu/fmu_config.hpp"

#define NANFSMC_FMI_VERSION 3
