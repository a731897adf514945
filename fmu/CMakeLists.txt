# SPDX-License-Identifier: BSD-3-Clause
# The FMI 2.0 co-simulation FMUs of the paper's controllers, in ${CMAKE_BINARY_DIR}/fmu/:
# nanfsmc_paper.fmu, ansmc_paper.fmu, pid_paper.fmu and the quadruple tank's mimo_nanfsmc_qts.fmu
# and the plants coupled_tank.fmu, quadruple_tank.fmu, dc_motor_arm.fmu (tests/python/test_fmu.py
# runs them in FMPy).
# cmake/nanfsmc_fmu.cmake's nanfsmc_add_fmu() builds one for any other preset.
nanfsmc_add_fmu(nanfsmc_paper CONTROLLER nanfsmc
                DESCRIPTION "NANFSMC of the coupled tank, the paper's preset (Sec. III-IV): level [cm] -> pump [V]")
nanfsmc_add_fmu(ansmc_paper CONTROLLER ansmc
                DESCRIPTION "ANSMC of the coupled tank, the paper's preset (fixed delta_bar): level [cm] -> pump [V]")
nanfsmc_add_fmu(pid_paper CONTROLLER pid
                DESCRIPTION "PID of Eq. (31), Table II case 1: level [cm] -> pump [V]")
nanfsmc_add_fmu(mimo_nanfsmc_qts
                CONTROLLER "nanfsmc::qts::NanfsmcController<double>"
                INCLUDE "nanfsmc/presets/quadruple_tank.hpp"
                PRESET "nanfsmc::qts::nanfsmc<double>(nanfsmc::QtsSetting::minimum_phase)"
                STOP_TIME 1800
                DESCRIPTION "MIMO NANFSMC of the quadruple tank, setting P- (two channels): levels h1, h2 [cm] -> pumps [V]")
# The plants, so that a whole closed loop can be assembled from FMUs.
nanfsmc_add_plant_fmu(coupled_tank PLANT coupled_tank
                      DESCRIPTION "The coupled tank of Eq. (1), Table I: pump voltage u [V] -> level of tank 2 y [cm]")
nanfsmc_add_plant_fmu(quadruple_tank PLANT quadruple_tank STOP_TIME 1800
                      DESCRIPTION "The quadruple tank (Johansson): pump voltages u[0], u[1] [V] -> levels y[0], y[1] (h1, h2) [cm]")
nanfsmc_add_plant_fmu(dc_motor_arm PLANT dc_motor_arm STEP_SIZE 0.001 STOP_TIME 10
                      DESCRIPTION "The DC motor with an arm: voltage u [V] -> arm angle y")
# All of them: cmake --build build --target nanfsmc_fmus
add_custom_target(nanfsmc_fmus)
add_dependencies(nanfsmc_fmus nanfsmc_paper_fmu ansmc_paper_fmu pid_paper_fmu mimo_nanfsmc_qts_fmu coupled_tank_fmu
                 quadruple_tank_fmu dc_motor_arm_fmu)
