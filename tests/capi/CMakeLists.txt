# C API contract tests (CMocka, C99) against the shared library only: every function's success
# path, and for each kind of bad input the status, the message and that nothing changed.
find_package(cmocka REQUIRED)
find_package(Threads REQUIRED)

add_executable(sedem_capi_tests
  test_capi_main.c
  capi_test_util.c
  test_capi_basics.c
  test_capi_setup.c
  test_capi_discs.c
  test_capi_time.c
  test_capi_diagnostics.c
  test_capi_contact_state.c
  test_capi_scene.c
  test_capi_guard.c
  test_capi_analysis.c
  test_capi_calibration.c
  test_capi_bonds.c
  test_capi_checkpoint.c)
set_target_properties(sedem_capi_tests PROPERTIES
  C_STANDARD 99
  C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF)
# POSIX (pthread, for the per-thread sedem_last_error(NULL) test) in strict C99 mode.
target_compile_definitions(sedem_capi_tests PRIVATE _POSIX_C_SOURCE=200809L)
target_compile_options(sedem_capi_tests PRIVATE -Wall -Wextra -pedantic)
if(TARGET cmocka::cmocka)
  set(SEDEM_CMOCKA_LIB cmocka::cmocka)
else()
  set(SEDEM_CMOCKA_LIB ${CMOCKA_LIBRARIES})
  target_include_directories(sedem_capi_tests PRIVATE ${CMOCKA_INCLUDE_DIR})
endif()
# Only the shared library (never sedem_core): the tests see exactly what an installed caller sees.
target_link_libraries(sedem_capi_tests PRIVATE sedem ${SEDEM_CMOCKA_LIB} Threads::Threads m)

add_test(NAME capi COMMAND sedem_capi_tests)
set_tests_properties(capi PROPERTIES TIMEOUT 300)

