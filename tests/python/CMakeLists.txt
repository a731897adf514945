# SPDX-License-Identifier: BSD-3-Clause
# pytest suite of the Python package, registered with ctest (one ctest test per test file).
# It imports the *installed* package: first `pip install .` into the interpreter's environment,
# then `cmake -DNANFSMC_PYTHON=/path/to/venv/bin/python ...` and `ctest -R python`.
# The parity test runs the built C++ example 02_paper_reproduction (passed as NANFSMC_CPP_EXAMPLE)
# and is skipped only when the example is not built (NANFSMC_BUILD_EXAMPLES=OFF); test_fmu.py gets
# this build's FMUs (NANFSMC_FMU_DIR) and is skipped when they are not built.
if(NOT NANFSMC_PYTHON)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_FOUND)
    set(_nanfsmc_default_python "${Python3_EXECUTABLE}")
  endif()
endif()
set(NANFSMC_PYTHON "${_nanfsmc_default_python}" CACHE FILEPATH
    "Python interpreter whose environment has nanfsmc installed (pip install .) and pytest")
if(NOT NANFSMC_PYTHON)
  message(STATUS "nanfsmc: no Python interpreter (set NANFSMC_PYTHON); the pytest suite is not registered")
  return()
endif()
execute_process(COMMAND "${NANFSMC_PYTHON}" -c "import nanfsmc, pytest"
                RESULT_VARIABLE _nanfsmc_py_rc OUTPUT_QUIET ERROR_QUIET)
if(NOT _nanfsmc_py_rc EQUAL 0)
  message(STATUS "nanfsmc: the pytest suite is not registered: ${NANFSMC_PYTHON} cannot import nanfsmc and pytest "
                 "(pip install . pytest into it, or set NANFSMC_PYTHON, then re-run cmake)")
  return()
endif()

set(_env "MPLBACKEND=Agg" "PYTHONDONTWRITEBYTECODE=1")
if(TARGET 02_paper_reproduction)
  list(APPEND _env "NANFSMC_CPP_EXAMPLE=$<TARGET_FILE:02_paper_reproduction>")
endif()
if(TARGET nanfsmc_fmus)  # the FMUs of this build (test_fmu.py)
  list(APPEND _env "NANFSMC_FMU_DIR=${CMAKE_BINARY_DIR}/fmu")
endif()

file(GLOB _nanfsmc_py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(_file IN LISTS _nanfsmc_py_tests)
  get_filename_component(_name ${_file} NAME_WE)
  add_test(NAME python_${_name}
           COMMAND ${NANFSMC_PYTHON} -m pytest -q -p no:cacheprovider --rootdir=${CMAKE_CURRENT_SOURCE_DIR} ${_file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${_name} PROPERTIES ENVIRONMENT "${_env}" LABELS python TIMEOUT 600)
endforeach()
