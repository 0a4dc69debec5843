# The `sedem` command: `run` and `analyse` on a short demo (the analysis columns, --no-write).
add_test(NAME cli_analyse
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_analyse.sh $<TARGET_FILE:sedem_cli> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/analyse_check)
set_tests_properties(cli_analyse PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "check_analyse: passed")
# Environment errors end in a message and a documented exit code, SIGTERM in a clean stop.
add_test(NAME cli_errors
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_errors.sh $<TARGET_FILE:sedem_cli> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/errors_check)
set_tests_properties(cli_errors PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "check_errors: passed")
# A run stopped (--until, Ctrl-C) and resumed in a new process ends bitwise as one that never stopped.
add_test(NAME cli_resume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_resume.sh $<TARGET_FILE:sedem_cli> $<TARGET_FILE:compare_runs>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/resume_check)
set_tests_properties(cli_resume PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION "check_resume: passed")
# The time left printed halfway through the demo is within a factor of two of the truth.
add_test(NAME cli_eta COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_eta.sh $<TARGET_FILE:sedem_cli>
                              ${CMAKE_CURRENT_BINARY_DIR}/eta_check)
set_tests_properties(cli_eta PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE PASS_REGULAR_EXPRESSION "check_eta: passed")
