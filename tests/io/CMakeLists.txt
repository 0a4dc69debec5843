# io tests: HDF5 + XDMF run output (lib/io).
find_package(GTest REQUIRED)
add_executable(sedem_io_tests test_run_output.cpp)
target_link_libraries(sedem_io_tests PRIVATE sedem_io GTest::gtest GTest::gtest_main)
target_compile_options(sedem_io_tests PRIVATE -Wall -Wextra)
include(GoogleTest)
gtest_discover_tests(sedem_io_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)

# Cross-language checks on one small run file written by lib/io: tools/plot_delta.py (pytest,
# in the project's .venv or any Python with numpy, matplotlib, h5py and pytest) and, when
# ParaView's pvpython is installed, every ParaView XDMF reader.
add_executable(compare_runs compare_runs.cpp)
target_link_libraries(compare_runs PRIVATE sedem_io)

add_executable(write_sample_run write_sample_run.cpp)
target_link_libraries(write_sample_run PRIVATE sedem_io)
set(SEDEM_IO_SAMPLE ${CMAKE_CURRENT_BINARY_DIR}/sample_run.h5)
add_test(NAME io_write_sample_run COMMAND write_sample_run ${SEDEM_IO_SAMPLE})
set_tests_properties(io_write_sample_run PROPERTIES FIXTURES_SETUP io_sample TIMEOUT 60)

if(EXISTS ${PROJECT_SOURCE_DIR}/.venv/bin/python)
  set(SEDEM_IO_PYTHON ${PROJECT_SOURCE_DIR}/.venv/bin/python)
else()
  find_package(Python3 COMPONENTS Interpreter)
  set(SEDEM_IO_PYTHON ${Python3_EXECUTABLE})
endif()
if(SEDEM_IO_PYTHON)
  execute_process(COMMAND ${SEDEM_IO_PYTHON} -c "import numpy, matplotlib, h5py, pytest"
                  RESULT_VARIABLE _sedem_io_py_rc OUTPUT_QUIET ERROR_QUIET)
endif()
if(SEDEM_IO_PYTHON AND _sedem_io_py_rc EQUAL 0)
  add_test(NAME io_plot_delta_pytest
           COMMAND ${SEDEM_IO_PYTHON} -m pytest -q -p no:cacheprovider
                   ${PROJECT_SOURCE_DIR}/tools/test_plot_delta.py)
  set_tests_properties(io_plot_delta_pytest PROPERTIES FIXTURES_REQUIRED io_sample TIMEOUT 120
                       ENVIRONMENT "SEDEM_RUN_H5=${SEDEM_IO_SAMPLE};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
  add_test(NAME io_fidelity_pytest
           COMMAND ${SEDEM_IO_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tools/test_fidelity.py)
  set_tests_properties(io_fidelity_pytest PROPERTIES TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
  execute_process(COMMAND ${SEDEM_IO_PYTHON} -c "import meshio" RESULT_VARIABLE _sedem_io_meshio OUTPUT_QUIET ERROR_QUIET)
  if(_sedem_io_meshio EQUAL 0)
    add_test(NAME io_vtk_series_meshio
             COMMAND ${SEDEM_IO_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_vtk_series.py)
    set_tests_properties(io_vtk_series_meshio PROPERTIES FIXTURES_REQUIRED io_sample TIMEOUT 120
                         ENVIRONMENT "SEDEM_RUN_H5=${SEDEM_IO_SAMPLE};PYTHONDONTWRITEBYTECODE=1")
  else()
    message(STATUS "io: no meshio in ${SEDEM_IO_PYTHON}; tests/io/test_vtk_series.py not registered")
  endif()
else()
  message(STATUS "io: no Python with numpy, matplotlib, h5py and pytest; tools/test_plot_delta.py not registered")
endif()

find_program(SEDEM_PVPYTHON pvpython)
if(SEDEM_PVPYTHON)
  # Expected: times 0, 100, 200 ka with 0, 30, 60 discs and 3 segments each (write_sample_run.cpp).
  add_test(NAME io_paraview_reads_xdmf
           COMMAND ${SEDEM_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/paraview_check.py
                   ${CMAKE_CURRENT_BINARY_DIR}/sample_run.xdmf 0,100,200 0,30,60 3,3,3)
  set_tests_properties(io_paraview_reads_xdmf PROPERTIES FIXTURES_REQUIRED io_sample TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "PARAVIEW CHECK PASSED")
endif()
