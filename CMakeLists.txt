# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)
project(nanfsmc VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Adaptive neural fuzzy sliding-mode control (header-only C++17)")

if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(NANFSMC_TOP_LEVEL ON)
else()
  set(NANFSMC_TOP_LEVEL OFF)
endif()

# The tests are on by default only when top-level *and* GoogleTest is found, so that configuring
# for a header-only install needs nothing beyond Eigen (-DNANFSMC_BUILD_TESTS=ON requires GTest).
set(_nanfsmc_tests_default OFF)
if(NANFSMC_TOP_LEVEL AND NOT DEFINED NANFSMC_BUILD_TESTS)
  find_package(GTest QUIET)
  if(GTest_FOUND)
    set(_nanfsmc_tests_default ON)
  else()
    message(STATUS "nanfsmc: tests off (GoogleTest not found); -DNANFSMC_BUILD_TESTS=ON to require it")
  endif()
endif()
option(NANFSMC_BUILD_TESTS "Build the GoogleTest suite" ${_nanfsmc_tests_default})
option(NANFSMC_BUILD_EXAMPLES "Build the example programs" ${NANFSMC_TOP_LEVEL})
option(NANFSMC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${NANFSMC_TOP_LEVEL})
# FMI 2.0 and 3.0 co-simulation FMUs of the controllers and plants (fmu/, cmake/nanfsmc_fmu.cmake); they need the
# study layer's field tables, so they follow NANFSMC_BUILD_STUDIES.
option(NANFSMC_BUILD_FMUS "Build the FMI 2.0 and 3.0 co-simulation FMUs of the controllers and plants" ${NANFSMC_TOP_LEVEL})
# The Python module is on by default only when top-level *and* the interpreter (NANFSMC_PYTHON, or
# the python3 on PATH) has pybind11 and its C headers: a plain C++ build never fails for lack of
# them. pip install . (scikit-build-core) turns it on explicitly.
set(_nanfsmc_python_default OFF)
if(NANFSMC_TOP_LEVEL AND NOT DEFINED NANFSMC_BUILD_PYTHON)
  if(NANFSMC_PYTHON)
    set(_nanfsmc_probe_python "${NANFSMC_PYTHON}")
  else()
    find_program(_nanfsmc_found_python NAMES python3 python)
    set(_nanfsmc_probe_python "${_nanfsmc_found_python}")
  endif()
  if(_nanfsmc_probe_python)
    execute_process(COMMAND "${_nanfsmc_probe_python}" -c
                    "import os, sysconfig, pybind11; assert os.path.isfile(os.path.join(sysconfig.get_paths()['include'], 'Python.h'))"
                    RESULT_VARIABLE _nanfsmc_pybind11_rc OUTPUT_QUIET ERROR_QUIET)
    if(_nanfsmc_pybind11_rc EQUAL 0)
      set(_nanfsmc_python_default ON)
    else()
      message(STATUS "nanfsmc: Python module off (${_nanfsmc_probe_python} lacks pybind11 or Python.h); -DNANFSMC_BUILD_PYTHON=ON to force")
    endif()
  endif()
endif()
option(NANFSMC_BUILD_PYTHON "Build the pybind11 module" ${_nanfsmc_python_default})
# install: headers + the package config of the header-only nanfsmc::nanfsmc under share/ (one
# config for every architecture). A plain install is that alone and needs no build:
#   cmake -S . -B b && cmake --install b --prefix P
# The compiled study layer nanfsmc::studies (a static library, the separate package nanfsmc_studies
# under lib/, architecture-dependent) is the opt-in install component `studies`, added after the
# plain install and a build of it:
#   cmake --build b --target nanfsmc_studies && cmake --install b --component studies --prefix P
option(NANFSMC_INSTALL "Generate the install target" ${NANFSMC_TOP_LEVEL})
# Default on only when top-level: a project that adds nanfsmc as a subdirectory or with
# FetchContent gets the header-only library and compiles nothing of it.
option(NANFSMC_BUILD_STUDIES "Build the compiled study layer nanfsmc::studies (threads, files)" ${NANFSMC_TOP_LEVEL})

if(NANFSMC_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(nanfsmc INTERFACE)
add_library(nanfsmc::nanfsmc ALIAS nanfsmc)
target_include_directories(nanfsmc INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(nanfsmc INTERFACE cxx_std_17)
target_link_libraries(nanfsmc INTERFACE Eigen3::Eigen)

if(NANFSMC_BUILD_STUDIES)
  add_subdirectory(studies)
  # nanfsmc_add_fmu() / nanfsmc_add_plant_fmu(): CMake functions are global, so a project that adds
  # nanfsmc (with NANFSMC_BUILD_STUDIES=ON) can call them for its own presets.
  include(cmake/nanfsmc_fmu.cmake)
endif()

if(NANFSMC_INSTALL)
  include(CMakePackageConfigHelpers)
  install(TARGETS nanfsmc EXPORT nanfsmcTargets)
  install(DIRECTORY include/nanfsmc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/nanfsmc)
  install(EXPORT nanfsmcTargets NAMESPACE nanfsmc:: DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/nanfsmc)
  configure_package_config_file(cmake/nanfsmcConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/nanfsmcConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/nanfsmc)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/nanfsmcConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/nanfsmcConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/nanfsmcConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/nanfsmc)
endif()

if(NANFSMC_TOP_LEVEL)
  set(NANFSMC_WARNINGS -Wall -Wextra -Wpedantic)
endif()

if((NANFSMC_BUILD_EXAMPLES OR NANFSMC_BUILD_TESTS OR NANFSMC_BUILD_PYTHON) AND NOT NANFSMC_BUILD_STUDIES)
  message(FATAL_ERROR "nanfsmc: the examples, tests and Python module need NANFSMC_BUILD_STUDIES=ON")
endif()
if(NANFSMC_BUILD_FMUS AND NANFSMC_BUILD_STUDIES)
  add_subdirectory(fmu)
endif()
if(NANFSMC_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(NANFSMC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(NANFSMC_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(NANFSMC_BUILD_PYTHON)
  add_subdirectory(src)
endif()
