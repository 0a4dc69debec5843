# C++ physics and numerics tests (GoogleTest) against the internal core, and the C API contract
# tests (CMocka) against the installed shared library.
add_subdirectory(unit)
add_subdirectory(capi)
add_subdirectory(abi)
add_subdirectory(scene)
add_subdirectory(io)
add_subdirectory(delta)
add_subdirectory(analysis)
# The `sedem` command.
add_subdirectory(cli)
# The C BMI face (issue 5).
add_subdirectory(bmi)
# Language bindings (issue 5).
if(SEDEM_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(SEDEM_BUILD_FORTRAN)
  add_subdirectory(fortran)
endif()
