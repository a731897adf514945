# MIMO quadruple tank and plants beyond tanks (issue 4).
nanfsmc_add_example(03_quadruple_tank 03_quadruple_tank.cpp)
nanfsmc_add_example(04_custom_plant 04_custom_plant.cpp)
