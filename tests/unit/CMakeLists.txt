find_package(GTest REQUIRED)
add_executable(sedem_unit_tests
  test_analytic.cpp
  test_collision.cpp
  test_incline.cpp
  test_stability.cpp
  test_neighbours.cpp
  test_boundaries.cpp
  test_pour.cpp
  test_deposition.cpp
  test_hard_cases.cpp
  test_force_pass.cpp
  test_elements.cpp
  test_rolling.cpp
  test_bonds.cpp)
target_link_libraries(sedem_unit_tests PRIVATE sedem_core GTest::gtest GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(sedem_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
