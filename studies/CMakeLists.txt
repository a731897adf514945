# SPDX-License-Identifier: BSD-3-Clause
# nanfsmc::studies: the compiled study layer (desktop code: threads, files). Run specs -> result
# rows on a thread pool; the paper reproduction and the QTS table, computed and rendered once.
# The header-only nanfsmc::nanfsmc stays free of threads, printing and file I/O.
find_package(Threads REQUIRED)
add_library(nanfsmc_studies STATIC
  src/engine.cpp
  src/io.cpp
  src/paper.cpp
  src/params.cpp
  src/qts.cpp
  src/recording.cpp
  src/verdict.cpp)
add_library(nanfsmc::studies ALIAS nanfsmc_studies)
set_target_properties(nanfsmc_studies PROPERTIES EXPORT_NAME studies POSITION_INDEPENDENT_CODE ON)
target_include_directories(nanfsmc_studies PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(nanfsmc_studies PUBLIC nanfsmc::nanfsmc Threads::Threads)
target_compile_options(nanfsmc_studies PRIVATE ${NANFSMC_WARNINGS})

if(NANFSMC_INSTALL)
  # a package of its own under lib/: the library is architecture-dependent, nanfsmc's config is not.
  # Only in the install component `studies` (EXCLUDE_FROM_ALL): a plain `cmake --install` stays
  # header-only and needs no build; `cmake --install b --component studies` after building it.
  include(CMakePackageConfigHelpers)
  set(_in COMPONENT studies EXCLUDE_FROM_ALL)
  install(TARGETS nanfsmc_studies EXPORT nanfsmc_studiesTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} ${_in})
  install(DIRECTORY include/nanfsmc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} ${_in})
  set(_dir ${CMAKE_INSTALL_LIBDIR}/cmake/nanfsmc_studies)
  install(EXPORT nanfsmc_studiesTargets NAMESPACE nanfsmc:: DESTINATION ${_dir} ${_in})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/nanfsmc_studiesConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/nanfsmc_studiesConfig.cmake INSTALL_DESTINATION ${_dir})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/nanfsmc_studiesConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/nanfsmc_studiesConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/nanfsmc_studiesConfigVersion.cmake DESTINATION ${_dir} ${_in})
endif()
