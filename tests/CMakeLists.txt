find_package(GTest REQUIRED)
include(GoogleTest)
set(NANFSMC_TEST_COMMON_DIR ${CMAKE_CURRENT_SOURCE_DIR}/common)  # shared test helpers (alloc_counter)

# nanfsmc_add_gtest(<name> <source>...): one test executable, registered with ctest.
function(nanfsmc_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE nanfsmc::nanfsmc GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${NANFSMC_WARNINGS})
  target_include_directories(${name} PRIVATE ${NANFSMC_TEST_COMMON_DIR})
  target_compile_definitions(${name} PRIVATE NANFSMC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

nanfsmc_add_gtest(test_core
  core/test_rbf_network.cpp
  core/test_ts_gain_table.cpp
  core/test_surface_and_law.cpp
  core/test_controllers.cpp
  core/test_config_errors.cpp)
nanfsmc_add_gtest(test_plant_sim
  sim/test_coupled_tank.cpp
  sim/test_rig.cpp
  sim/test_metrics.cpp)
nanfsmc_add_gtest(test_closed_loop sim/test_closed_loop.cpp)
nanfsmc_add_gtest(test_studies studies/test_engine.cpp)
target_link_libraries(test_studies PRIVATE nanfsmc::studies)
nanfsmc_add_gtest(test_fast_paths core/test_fast_paths.cpp)
nanfsmc_add_gtest(test_no_alloc core/test_no_alloc.cpp common/alloc_counter.cpp)
target_compile_definitions(test_no_alloc PRIVATE EIGEN_RUNTIME_NO_MALLOC)

# The Cortex-M4F image (firmware/): builds at -Os and -O2, runs under QEMU, reports flash, RAM and
# instructions per step. Skips itself (passes with a message) when the ARM toolchain is absent.
add_test(NAME firmware_size
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/firmware_size.sh --check --out ${CMAKE_BINARY_DIR}/firmware)
set_tests_properties(firmware_size PROPERTIES TIMEOUT 900 LABELS firmware)

# Consumer project built against the installed package (find_package(nanfsmc)).
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600 LABELS install)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mimo/CMakeLists.txt)
  add_subdirectory(mimo)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
