# The `sedem` command: `run` and `analyse` on a short demo (the analysis columns, --no-write).
add_test(NAME cli_analyse
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_analyse.sh $<TARGET_FILE:sedem_cli> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/analyse_check)
set_tests_properties(cli_analyse PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "check_analyse: passed")
