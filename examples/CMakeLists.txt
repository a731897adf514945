# Numbered examples; each is one program.
function(nanfsmc_add_example name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE nanfsmc::nanfsmc)
  target_compile_options(${name} PRIVATE ${NANFSMC_WARNINGS})
endfunction()

nanfsmc_add_example(01_single_step 01_single_step.cpp)
nanfsmc_add_example(02_paper_reproduction 02_paper_reproduction.cpp)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mimo/CMakeLists.txt)
  add_subdirectory(mimo)
endif()
