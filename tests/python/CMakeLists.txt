# Python binding tests (pytest, the interpreter the bindings were built for) against the build
# tree's package (PYTHONPATH=<build>/bindings/python), one ctest per file; and the installed
# package (cmake --install into a scratch prefix, imported from its site-packages).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
                RESULT_VARIABLE _sedem_py_pytest OUTPUT_QUIET ERROR_QUIET)
if(NOT _sedem_py_pytest EQUAL 0)
  message(STATUS "python: no pytest in ${Python3_EXECUTABLE}; tests/python not registered")
  return()
endif()
# One OpenMP thread: these tests check the bindings, not parallel physics.
set(_env "OMP_NUM_THREADS=1;PYTHONPATH=${PROJECT_BINARY_DIR}/bindings/python;PYTHONDONTWRITEBYTECODE=1;SEDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR};SEDEM_CLI=$<TARGET_FILE:sedem_cli>")
foreach(suite simulation errors scene sync ensemble)
  add_test(NAME python_${suite}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py)
  set_tests_properties(python_${suite} PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 300)
endforeach()
# `pip install .` from the source tree into a fresh venv (pyproject.toml, scikit-build-core from
# PyPI): the package works without this build tree.
add_test(NAME python_wheel
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_wheel.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/wheel_check
                 ${Python3_EXECUTABLE})
set_tests_properties(python_wheel PROPERTIES TIMEOUT 1500 PASS_REGULAR_EXPRESSION "check_wheel: passed")
add_test(NAME python_install
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ${PROJECT_BINARY_DIR} ${Python3_EXECUTABLE}
                 ${SEDEM_PYTHON_INSTALL_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_check)
# The BMI face: its own tests, and the CSDMS conformance suite (bmi-tester) on the demo scene.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import bmipy, bmi_tester"
                RESULT_VARIABLE _sedem_py_bmi OUTPUT_QUIET ERROR_QUIET)
if(_sedem_py_bmi EQUAL 0)
  add_test(NAME python_bmi
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_bmi.py)
  set_tests_properties(python_bmi PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 300)
  add_test(NAME python_bmi_tester COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bmi_tester_check.sh)
  set_tests_properties(python_bmi_tester PROPERTIES ENVIRONMENT "${_env};PYTHON=${Python3_EXECUTABLE}" TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "bmi_tester_check: passed")
  add_test(NAME example_couple_bmi_py COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/couple_bmi.py)
  set_tests_properties(example_couple_bmi_py PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 120
                       PASS_REGULAR_EXPRESSION " 50\\.0 +50\\.00 ")
else()
  message(STATUS "python: no bmipy/bmi-tester in ${Python3_EXECUTABLE}; the BMI tests are not registered")
endif()
# The Landlab component (sedem.landlab): its tests, and the coupling example, when landlab imports.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import landlab"
                RESULT_VARIABLE _sedem_py_landlab OUTPUT_QUIET ERROR_QUIET)
if(_sedem_py_landlab EQUAL 0)
  add_test(NAME python_landlab
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_landlab.py)
  set_tests_properties(python_landlab PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 300)
  add_test(NAME example_couple_landlab
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/couple_landlab.py
                   ${CMAKE_CURRENT_BINARY_DIR}/couple_landlab.png)
  set_tests_properties(example_couple_landlab PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "wrote .*couple_landlab.png")
else()
  message(STATUS "python: no landlab in ${Python3_EXECUTABLE}; test_landlab.py is not registered")
endif()
set_tests_properties(python_install PROPERTIES TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;OMP_NUM_THREADS=1"
                     PASS_REGULAR_EXPRESSION "python install ok")
