# The Python module naobox (docs/python.md): the C++ extension _naobox
# (pybind11) beside the pure-Python package, both in <build>/python/naobox so
# that PYTHONPATH=<build>/python python3 -c "import naobox" works.
# The interpreter: -DPython3_EXECUTABLE=..., else the first of python3 on PATH
# and Debian's /usr/bin/python3 that has what the sweeps and the tests import
# (scripts/setup installs them for Debian's; a pyenv or virtualenv python3
# first on PATH may lack them), else python3 on PATH.
set(_naobox_python_needs "import numpy, pandas, yaml, dask.distributed, pytest")
if(NOT Python3_EXECUTABLE)
  find_program(NAOBOX_PATH_PYTHON3 NAMES python3 NO_CACHE)
  foreach(candidate ${NAOBOX_PATH_PYTHON3} /usr/bin/python3)
    if(EXISTS ${candidate})
      execute_process(COMMAND ${candidate} -c "${_naobox_python_needs}"
                      RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
      if(_rc EQUAL 0)
        set(Python3_EXECUTABLE ${candidate} CACHE FILEPATH "The Python the module is built for")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
execute_process(COMMAND ${Python3_EXECUTABLE} -c "${_naobox_python_needs}"
                RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
if(NOT _rc EQUAL 0)
  message(WARNING "${Python3_EXECUTABLE} cannot import numpy, pandas, yaml, dask.distributed or pytest: "
                  "naobox.sweep and the python tests need them (scripts/setup installs them)")
endif()
message(STATUS "naobox Python module for ${Python3_EXECUTABLE}")
find_package(pybind11 CONFIG REQUIRED)

set(NAOBOX_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)

# NO_EXTRAS: no link-time optimisation (a slow serial link, and a warning) and no stripping.
pybind11_add_module(_naobox NO_EXTRAS src/module.cc)
target_compile_options(_naobox PRIVATE ${NAOBOX_WARNINGS})
target_link_libraries(_naobox PRIVATE naobox::scenarios naobox::input)
set_target_properties(_naobox PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${NAOBOX_PYTHON_DIR}/naobox)

# The package's .py files, copied at build time (and again when they change).
set(_py_sources naobox/__init__.py naobox/sweep.py naobox/__main__.py)
set(_py_outputs)
foreach(src ${_py_sources})
  set(out ${NAOBOX_PYTHON_DIR}/${src})
  add_custom_command(OUTPUT ${out}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${src} ${out}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${src}
                     COMMENT "python: ${src}")
  list(APPEND _py_outputs ${out})
endforeach()
add_custom_target(naobox_python_package ALL DEPENDS ${_py_outputs})
add_dependencies(_naobox naobox_python_package)

# Installed as <prefix>/lib/python3/dist-packages/naobox (Debian's layout:
# on sys.path for the prefix /usr; else PYTHONPATH=<prefix>/lib/python3/dist-packages).
set(NAOBOX_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/naobox)
install(TARGETS _naobox LIBRARY DESTINATION ${NAOBOX_PYTHON_INSTALL_DIR})
install(FILES ${_py_sources} DESTINATION ${NAOBOX_PYTHON_INSTALL_DIR})

if(NAOBOX_BUILD_TESTS)
  add_test(NAME python_tests
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${NAOBOX_SOURCE_DIR})
  set_tests_properties(python_tests PROPERTIES
    LABELS python
    TIMEOUT 300
    # The sweep test starts a 2-process LocalCluster: give it both cores.
    PROCESSORS 2
    ENVIRONMENT "PYTHONPATH=${NAOBOX_PYTHON_DIR};NAOBOX_BINARY=$<TARGET_FILE:naobox>;PYTHONDONTWRITEBYTECODE=1")
endif()
