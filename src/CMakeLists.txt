# SPDX-License-Identifier: BSD-3-Clause
# nanfsmc._core, the pybind11 module (NANFSMC_BUILD_PYTHON=ON; pyproject.toml sets it for pip).
# pybind11 comes from PyPI (the build environment of scikit-build-core, or `pip install pybind11`
# in the interpreter given by NANFSMC_PYTHON / Python_EXECUTABLE); nothing is downloaded here.
if(NOT DEFINED Python_EXECUTABLE AND DEFINED NANFSMC_PYTHON AND NOT NANFSMC_PYTHON STREQUAL "")
  set(Python_EXECUTABLE "${NANFSMC_PYTHON}")
endif()
find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)

if(NOT DEFINED pybind11_DIR AND NOT SKBUILD)
  execute_process(COMMAND "${Python_EXECUTABLE}" -m pybind11 --cmakedir
                  OUTPUT_VARIABLE _nanfsmc_pybind11_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(_nanfsmc_pybind11_dir)
    set(pybind11_DIR "${_nanfsmc_pybind11_dir}" CACHE PATH "pybind11 CMake package (from `python -m pybind11 --cmakedir`)")
  endif()
endif()
find_package(pybind11 2.12 CONFIG REQUIRED)  # 2.12: py::typing (typed lists in the stubs)

pybind11_add_module(_core MODULE module.cpp bind_plants.cpp bind_controllers.cpp bind_sim.cpp bind_python_plant.cpp
                    bind_metrics.cpp bind_study.cpp bind_mimo.cpp bind_guards.cpp bind_recording.cpp)
target_link_libraries(_core PRIVATE nanfsmc::nanfsmc nanfsmc::studies)
target_compile_options(_core PRIVATE ${NANFSMC_WARNINGS})
target_compile_definitions(_core PRIVATE NANFSMC_VERSION="${PROJECT_VERSION}")

if(SKBUILD)
  # scikit-build-core: the module goes next to python/nanfsmc/*.py in the wheel.
  install(TARGETS _core LIBRARY DESTINATION nanfsmc)
endif()
