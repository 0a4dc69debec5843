# ABI contract: only sedem_* exported, versioned SONAME; the installed package works for consumers.
add_test(NAME abi_exports COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.sh $<TARGET_FILE:sedem>
         libsedem.so.${SEDEM_SOVERSION})
add_test(NAME abi_install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ${CMAKE_BINARY_DIR}
         ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_check)
# Effects that are off cost nothing: each combination's loop is the same code as in a build
# that compiles only it (lib/core/stepper_effects.cpp.in). Needs objdump (binutils).
find_program(SEDEM_OBJDUMP objdump)
if(SEDEM_OBJDUMP)
  add_test(NAME effects_compiled_out_same_code
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_effects_compiled_out.sh ${CMAKE_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/effects_check "${CMAKE_GENERATOR}" ${CMAKE_CXX_COMPILER} ${CMAKE_BUILD_TYPE}
                   ${SEDEM_NATIVE} "${CMAKE_CXX_FLAGS}" $<TARGET_OBJECTS:sedem_core>)
  set_tests_properties(effects_compiled_out_same_code PROPERTIES TIMEOUT 600)
endif()
