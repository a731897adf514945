# SPDX-License-Identifier: BSD-3-Clause
# A user's project: gets nanfsmc in one of the three ways a CMake user expects and builds a
# controller with it. NANFSMC_CONSUME:
#   find_package     the installed package (CMAKE_PREFIX_PATH = the install prefix)
#   add_subdirectory a source tree (NANFSMC_SOURCE_DIR), e.g. a git submodule
#   fetchcontent     FetchContent with a local SOURCE_DIR (a URL works the same; no network here)
cmake_minimum_required(VERSION 3.16)
project(nanfsmc_consumer LANGUAGES CXX)
set(NANFSMC_CONSUME "find_package" CACHE STRING "find_package, add_subdirectory or fetchcontent")
if(NANFSMC_CONSUME STREQUAL "find_package")
  find_package(nanfsmc 0.2 REQUIRED)
elseif(NANFSMC_CONSUME STREQUAL "add_subdirectory")
  add_subdirectory(${NANFSMC_SOURCE_DIR} nanfsmc)
elseif(NANFSMC_CONSUME STREQUAL "fetchcontent")
  include(FetchContent)
  FetchContent_Declare(nanfsmc SOURCE_DIR ${NANFSMC_SOURCE_DIR})
  FetchContent_MakeAvailable(nanfsmc)
else()
  message(FATAL_ERROR "NANFSMC_CONSUME: ${NANFSMC_CONSUME}")
endif()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE nanfsmc::nanfsmc)
