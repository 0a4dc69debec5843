# ABI contract: only sedem_* exported, versioned SONAME; the installed package works for consumers.
add_test(NAME abi_exports COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.sh $<TARGET_FILE:sedem>
         libsedem.so.${SEDEM_SOVERSION})
add_test(NAME abi_install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ${CMAKE_BINARY_DIR}
         ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_check)
