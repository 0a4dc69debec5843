add_executable(settle_pile c/settle_pile.c)
target_link_libraries(settle_pile PRIVATE sedem m)
