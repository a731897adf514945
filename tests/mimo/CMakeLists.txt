# SPDX-License-Identifier: BSD-3-Clause
# The quadruple tank, the MIMO controller, plants beyond tanks.
set(NANFSMC_MIMO_REFERENCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../reference")

nanfsmc_add_gtest(test_mimo_linearization test_quadruple_tank_linearization.cpp)
target_compile_definitions(test_mimo_linearization PRIVATE NANFSMC_MIMO_REFERENCE_DIR="${NANFSMC_MIMO_REFERENCE_DIR}")

nanfsmc_add_gtest(test_mimo_controller test_mimo_controller.cpp)

nanfsmc_add_gtest(test_mimo_no_alloc test_mimo_no_alloc.cpp ../common/alloc_counter.cpp)
target_compile_definitions(test_mimo_no_alloc PRIVATE EIGEN_RUNTIME_NO_MALLOC)

nanfsmc_add_gtest(test_plant_controller_suite test_plant_controller_suite.cpp ../common/alloc_counter.cpp)
target_compile_definitions(test_plant_controller_suite PRIVATE EIGEN_RUNTIME_NO_MALLOC)
