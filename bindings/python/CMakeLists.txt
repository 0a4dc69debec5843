# Python bindings: the SWIG module sedem.capi (sedem.i, numpy.i typemaps) and the pure-Python
# package around it (sedem/). The build tree's bindings/python directory is importable
# (PYTHONPATH=<build>/bindings/python); `cmake --install` puts the package in the prefix's
# site-packages (SEDEM_PYTHON_INSTALL_DIR).
if(SEDEM_PYTHON_TOOLS_MISSING)
  string(REPLACE ";" ", " _missing "${SEDEM_PYTHON_TOOLS_MISSING}")
  message(FATAL_ERROR "SEDEM_BUILD_PYTHON is ON but these are missing: ${_missing}. "
                      "Run scripts/install-deps.sh or configure with -DSEDEM_BUILD_PYTHON=OFF.")
endif()
message(STATUS "Python bindings: ${Python3_EXECUTABLE} (${Python3_VERSION}, numpy ${Python3_NumPy_VERSION}), "
               "SWIG ${SWIG_VERSION}, ${SEDEM_NUMPY_I}")

include(UseSWIG)
set(SEDEM_PY_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/sedem)
get_filename_component(_numpy_i_dir ${SEDEM_NUMPY_I} DIRECTORY)

set_property(SOURCE sedem.i PROPERTY SWIG_MODULE_NAME capi)
set_property(SOURCE sedem.i PROPERTY INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/include ${_numpy_i_dir})
# stdint.i maps uint64_t to unsigned long only when told the platform is LP64.
if(CMAKE_SIZEOF_VOID_P EQUAL 8 AND NOT WIN32)
  set_property(SOURCE sedem.i PROPERTY COMPILE_OPTIONS -Wall -DSWIGWORDSIZE64)
else()
  set_property(SOURCE sedem.i PROPERTY COMPILE_OPTIONS -Wall)
endif()
# Regenerate when sedem.h or numpy.i change (swig -MMD with Ninja / Makefiles).
set_property(SOURCE sedem.i PROPERTY USE_SWIG_DEPENDENCIES TRUE)
swig_add_library(sedem_python TYPE MODULE LANGUAGE python
  OUTPUT_DIR ${SEDEM_PY_PACKAGE_DIR}
  OUTFILE_DIR ${CMAKE_CURRENT_BINARY_DIR}/swig
  SOURCES sedem.i)
target_include_directories(sedem_python PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(sedem_python PRIVATE sedem Python3::Module Python3::NumPy)
# The generated wrapper is C99; -Wall -Wextra as the project, minus the two warnings that SWIG's
# own wrapper code (unused self) and numpy.i's size_t dimensions (a -1 check) always raise.
target_compile_options(sedem_python PRIVATE -Wall -Wextra -Wno-unused-parameter -Wno-sign-compare)
# Installed beside its Python files; it finds libsedem in the prefix's library directory.
set(SEDEM_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages" CACHE STRING
    "Directory (relative to the install prefix) for the sedem Python package")
file(RELATIVE_PATH _py_to_lib "/${SEDEM_PYTHON_INSTALL_DIR}/sedem" "/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(sedem_python PROPERTIES
  OUTPUT_NAME capi
  PREFIX "_"
  SUFFIX ".${Python3_SOABI}${CMAKE_SHARED_MODULE_SUFFIX}"
  LIBRARY_OUTPUT_DIRECTORY ${SEDEM_PY_PACKAGE_DIR}
  INSTALL_RPATH "$ORIGIN/${_py_to_lib}")

# The pure-Python package, copied next to the module.
set(SEDEM_PY_SOURCES __init__.py errors.py constants.py _convert.py simulation.py analysis.py calibration.py bmi.py
  landlab.py ensemble.py _cli.py)
set(_copied "")
foreach(f IN LISTS SEDEM_PY_SOURCES)
  add_custom_command(OUTPUT ${SEDEM_PY_PACKAGE_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/sedem/${f} ${SEDEM_PY_PACKAGE_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sedem/${f}
    COMMENT "Copying sedem/${f}")
  list(APPEND _copied ${SEDEM_PY_PACKAGE_DIR}/${f})
endforeach()
add_custom_target(sedem_python_files ALL DEPENDS ${_copied})
add_dependencies(sedem_python sedem_python_files)
# For pip: `pip install <build>/bindings/python` packages this prebuilt directory (docs/python.md).
configure_file(pyproject.toml.in ${CMAKE_CURRENT_BINARY_DIR}/pyproject.toml @ONLY)
configure_file(setup.py.in ${CMAKE_CURRENT_BINARY_DIR}/setup.py COPYONLY)

install(TARGETS sedem_python LIBRARY DESTINATION ${SEDEM_PYTHON_INSTALL_DIR}/sedem)
list(TRANSFORM SEDEM_PY_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/sedem/ OUTPUT_VARIABLE _py_files)
install(FILES ${_py_files} ${SEDEM_PY_PACKAGE_DIR}/capi.py DESTINATION ${SEDEM_PYTHON_INSTALL_DIR}/sedem)

# `sedem ensemble` runs sedem.ensemble with this interpreter and, from the build tree, this package.
target_compile_definitions(sedem_cli PRIVATE SEDEM_PYTHON="${Python3_EXECUTABLE}"
                           SEDEM_PYTHON_PATH="${CMAKE_CURRENT_BINARY_DIR}")
