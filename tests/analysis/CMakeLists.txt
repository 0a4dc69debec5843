# Analysis layer (GoogleTest) against lib/analysis directly: strain of imposed homogeneous
# deformations, flags, neighbour search against brute force; surface profiles; front metrics of
# synthetic wedges; trajectory classes.
find_package(GTest REQUIRED)
add_executable(sedem_analysis_tests test_strain.cpp test_cumulative_strain.cpp test_surface.cpp
  test_front.cpp test_failure.cpp)
target_link_libraries(sedem_analysis_tests PRIVATE sedem_analysis GTest::gtest GTest::gtest_main)
target_compile_options(sedem_analysis_tests PRIVATE -Wall -Wextra)
include(GoogleTest)
gtest_discover_tests(sedem_analysis_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
