# Numbered examples; each is one program.
function(nanfsmc_add_example name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE nanfsmc::nanfsmc)
  target_compile_options(${name} PRIVATE ${NANFSMC_WARNINGS})
endfunction()

nanfsmc_add_example(01_single_step 01_single_step.cpp)
nanfsmc_add_example(03_warm_start 03_warm_start.cpp)
# The reproduction's command line uses CLI11 (Debian: libcli11-dev; scripts/setup.sh installs it).
find_package(CLI11 CONFIG QUIET)
if(CLI11_FOUND)
  nanfsmc_add_example(02_paper_reproduction 02_paper_reproduction.cpp)
  target_link_libraries(02_paper_reproduction PRIVATE nanfsmc::studies CLI11::CLI11)
else()
  message(STATUS "nanfsmc: CLI11 not found (apt-get install libcli11-dev): 02_paper_reproduction is not built")
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mimo/CMakeLists.txt)
  add_subdirectory(mimo)
endif()
