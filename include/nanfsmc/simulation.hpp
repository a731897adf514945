// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// nanfsmc desktop simulation: the virtual rig (RK4 with zero-order hold, transport delay, seeded
// sensor noise, input limits, disturbances), the closed-loop runner and its trace, the metrics
// (error indices, transients) and the benchmark scenarios of every plant family. Header-only, but
// not for firmware: scenarios and traces allocate, trace_csv writes files.
#include "nanfsmc/nanfsmc.hpp"

#include "nanfsmc/metrics/error_indices.hpp"
#include "nanfsmc/metrics/transients.hpp"
#include "nanfsmc/plants/quadruple_tank_linearization.hpp"
#include "nanfsmc/presets/dc_motor_arm.hpp"
#include "nanfsmc/presets/paper_benchmarks.hpp"
#include "nanfsmc/presets/paper_tables.hpp"
#include "nanfsmc/presets/quadruple_tank.hpp"
#include "nanfsmc/sim/actuator.hpp"
#include "nanfsmc/sim/closed_loop.hpp"
#include "nanfsmc/sim/gaussian_noise.hpp"
#include "nanfsmc/sim/rig.hpp"
#include "nanfsmc/sim/rk4.hpp"
#include "nanfsmc/sim/scenario.hpp"
#include "nanfsmc/sim/sensor.hpp"
#include "nanfsmc/sim/trace.hpp"
#include "nanfsmc/sim/trace_csv.hpp"
#include "nanfsmc/sim/transport_delay.hpp"
