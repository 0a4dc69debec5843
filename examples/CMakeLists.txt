add_executable(settle_pile c/settle_pile.c)
target_link_libraries(settle_pile PRIVATE sedem m)
if(SEDEM_BUILD_TESTS)
  # The example must run to completion and write its snapshot.
  add_test(NAME example_settle_pile COMMAND settle_pile ${CMAKE_CURRENT_BINARY_DIR}/pile.csv 300)
endif()
