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
  src/verdict.cpp)
add_library(nanfsmc::studies ALIAS nanfsmc_studies)
set_target_properties(nanfsmc_studies PROPERTIES EXPORT_NAME studies POSITION_INDEPENDENT_CODE ON)
target_include_directories(nanfsmc_studies PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(nanfsmc_studies PUBLIC nanfsmc::nanfsmc Threads::Threads)
target_compile_options(nanfsmc_studies PRIVATE ${NANFSMC_WARNINGS})

if(NANFSMC_INSTALL)
  install(TARGETS nanfsmc_studies EXPORT nanfsmcTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/nanfsmc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
