// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// nanfsmc: adaptive neural fuzzy sliding-mode control. The umbrella header for firmware: the
// controllers (core), the fuzzy gain table, the plant models and the controller presets. Nothing
// here starts a thread, opens a file or prints; the control step allocates nothing.
// Desktop simulation (rig, runner, metrics, benchmark scenarios): nanfsmc/simulation.hpp.
#include "nanfsmc/core/adaptive_law.hpp"
#include "nanfsmc/core/adaptive_neural_smc.hpp"
#include "nanfsmc/core/config_error.hpp"
#include "nanfsmc/core/derivative_filter.hpp"
#include "nanfsmc/core/diagnostics.hpp"
#include "nanfsmc/core/gain_policy.hpp"
#include "nanfsmc/core/mimo_controller.hpp"
#include "nanfsmc/core/pid.hpp"
#include "nanfsmc/core/rbf_network.hpp"
#include "nanfsmc/core/sliding_surface.hpp"
#include "nanfsmc/core/smc_term.hpp"
#include "nanfsmc/core/status.hpp"
#include "nanfsmc/fuzzy/membership.hpp"
#include "nanfsmc/fuzzy/ts_gain_table.hpp"
#include "nanfsmc/plants/coupled_tank.hpp"
#include "nanfsmc/plants/dc_motor_arm.hpp"
#include "nanfsmc/plants/plant.hpp"
#include "nanfsmc/plants/quadruple_tank.hpp"
#include "nanfsmc/presets/paper.hpp"
#include "nanfsmc/presets/paper_constexpr.hpp"
