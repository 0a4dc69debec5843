# Tools of the language bindings (included by the top-level CMakeLists.txt before its options).
# Sets SEDEM_PYTHON_TOOLS_FOUND (SWIG, a Python interpreter with numpy, its headers and SWIG's
# numpy.i) and SEDEM_FORTRAN_TOOLS_FOUND (a working Fortran compiler), and
# SEDEM_PYTHON_TOOLS_MISSING with what is missing.

# Python: the project's environment (.venv, made by scripts/install-deps.sh) unless told otherwise.
# (A pip build, SKBUILD, names the interpreter it builds for.)
if(NOT DEFINED Python3_EXECUTABLE AND NOT SKBUILD AND EXISTS ${PROJECT_SOURCE_DIR}/.venv/bin/python)
  set(Python3_EXECUTABLE ${PROJECT_SOURCE_DIR}/.venv/bin/python CACHE FILEPATH
      "Python interpreter of the Python bindings and their tests")
endif()
find_package(SWIG 4.0 QUIET COMPONENTS python)
find_package(Python3 QUIET COMPONENTS Interpreter Development.Module NumPy)
# numpy.i is not in the numpy wheel; Debian's python3-numpy ships it.
find_file(SEDEM_NUMPY_I numpy.i
  HINTS ${Python3_NumPy_INCLUDE_DIRS}/numpy
  PATHS /usr/lib/python3/dist-packages/numpy/core/include/numpy
        /usr/lib/python3/dist-packages/numpy/_core/include/numpy
        /usr/share/swig4.0/python /usr/share/numpy
  DOC "SWIG's numpy.i (Debian: python3-numpy)"
  NO_DEFAULT_PATH)
set(SEDEM_PYTHON_TOOLS_MISSING "")
if(NOT SWIG_FOUND)
  list(APPEND SEDEM_PYTHON_TOOLS_MISSING "swig (>= 4.0)")
endif()
if(NOT Python3_Interpreter_FOUND OR NOT Python3_Development.Module_FOUND)
  list(APPEND SEDEM_PYTHON_TOOLS_MISSING "Python 3 with its headers (python3-dev)")
endif()
if(NOT Python3_NumPy_FOUND)
  list(APPEND SEDEM_PYTHON_TOOLS_MISSING "numpy in ${Python3_EXECUTABLE}")
endif()
if(NOT SEDEM_NUMPY_I)
  list(APPEND SEDEM_PYTHON_TOOLS_MISSING "numpy.i (python3-numpy, or -DSEDEM_NUMPY_I=path)")
endif()
if(SEDEM_PYTHON_TOOLS_MISSING)
  set(SEDEM_PYTHON_TOOLS_FOUND OFF)
else()
  set(SEDEM_PYTHON_TOOLS_FOUND ON)
endif()

# Fortran: any compiler CMake can use (gfortran on Debian).
include(CheckLanguage)
check_language(Fortran)
if(CMAKE_Fortran_COMPILER)
  set(SEDEM_FORTRAN_TOOLS_FOUND ON)
else()
  set(SEDEM_FORTRAN_TOOLS_FOUND OFF)
endif()
