# The `sedem` command-line tool (CLI11 from Debian's libcli11-dev, header only).
find_package(CLI11 CONFIG REQUIRED)
add_executable(sedem_cli sedem_cli.cpp)
set_target_properties(sedem_cli PROPERTIES OUTPUT_NAME sedem)
target_link_libraries(sedem_cli PRIVATE sedem_delta sedem_scene CLI11::CLI11)
install(TARGETS sedem_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
