# SPDX-License-Identifier: BSD-3-Clause
# MIMO quadruple tank and plants beyond tanks.
nanfsmc_add_example(03_quadruple_tank 03_quadruple_tank.cpp)
target_link_libraries(03_quadruple_tank PRIVATE nanfsmc::studies)
nanfsmc_add_example(04_custom_plant 04_custom_plant.cpp)
