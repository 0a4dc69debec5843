# Fortran 2008 bindings: module `sedem` (bind(C) interfaces to the whole C API and the
# object-oriented type(sedem_simulation)) in the shared library sedem_fortran, linked to sedem.
# Installed: lib/libsedem_fortran.so, include/sedem/fortran/sedem.mod (the compiler's module
# format: use the same compiler family and major version), lib/pkgconfig/sedem-fortran.pc.
add_library(sedem_fortran SHARED sedem.f90)
set(SEDEM_FORTRAN_MODULE_DIR ${CMAKE_CURRENT_BINARY_DIR}/mod)
set_target_properties(sedem_fortran PROPERTIES
  Fortran_MODULE_DIRECTORY ${SEDEM_FORTRAN_MODULE_DIR}
  VERSION ${PROJECT_VERSION} SOVERSION ${SEDEM_SOVERSION}
  # Installed next to libsedem: finds it there wherever the prefix is.
  INSTALL_RPATH "$ORIGIN"
  # The module's procedures are its API (no visibility preset for Fortran).
  Fortran_VISIBILITY_PRESET default)
target_include_directories(sedem_fortran PUBLIC
  $<BUILD_INTERFACE:${SEDEM_FORTRAN_MODULE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sedem/fortran>)
target_link_libraries(sedem_fortran PUBLIC sedem)
if(CMAKE_Fortran_COMPILER_ID STREQUAL "GNU")
  target_compile_options(sedem_fortran PRIVATE -std=f2008 -Wall -Wextra -pedantic -fimplicit-none)
endif()
add_library(sedem::sedem_fortran ALIAS sedem_fortran)

# Exported with sedem's CMake package: find_package(sedem) gives sedem::sedem_fortran.
install(TARGETS sedem_fortran EXPORT sedemTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${SEDEM_FORTRAN_MODULE_DIR}/sedem.mod DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sedem/fortran)
configure_file(sedem-fortran.pc.in ${CMAKE_CURRENT_BINARY_DIR}/sedem-fortran.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sedem-fortran.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The Fortran face of BMI 2.0: module bmif_2_0 (the abstract type bmi, written from the public
# specification) and module sedem_bmi (type(bmi_sedem), on the C BMI of libsedem_bmi), in the shared
# library sedem_bmi_fortran. Installed: lib/libsedem_bmi_fortran.so and
# include/sedem/fortran/{bmif_2_0,sedem_bmi}.mod next to sedem.mod (docs/bmi.md "Fortran").
add_library(sedem_bmi_fortran SHARED bmif_2_0.f90 sedem_bmi.f90)
set_target_properties(sedem_bmi_fortran PROPERTIES
  Fortran_MODULE_DIRECTORY ${SEDEM_FORTRAN_MODULE_DIR}
  VERSION ${PROJECT_VERSION} SOVERSION ${SEDEM_SOVERSION}
  INSTALL_RPATH "$ORIGIN"
  Fortran_VISIBILITY_PRESET default)
target_include_directories(sedem_bmi_fortran PUBLIC
  $<BUILD_INTERFACE:${SEDEM_FORTRAN_MODULE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sedem/fortran>)
target_link_libraries(sedem_bmi_fortran PUBLIC sedem_bmi)
if(CMAKE_Fortran_COMPILER_ID STREQUAL "GNU")
  target_compile_options(sedem_bmi_fortran PRIVATE -std=f2008 -Wall -Wextra -pedantic -fimplicit-none)
endif()
add_library(sedem::sedem_bmi_fortran ALIAS sedem_bmi_fortran)
install(TARGETS sedem_bmi_fortran EXPORT sedemTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${SEDEM_FORTRAN_MODULE_DIR}/bmif_2_0.mod ${SEDEM_FORTRAN_MODULE_DIR}/sedem_bmi.mod
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sedem/fortran)
configure_file(sedem-bmi-fortran.pc.in ${CMAKE_CURRENT_BINARY_DIR}/sedem-bmi-fortran.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sedem-bmi-fortran.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
