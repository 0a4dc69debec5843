find_package(GTest REQUIRED)
add_executable(sedem_delta_tests test_delta_run.cpp test_repose.cpp test_biaxial.cpp test_calibration.cpp
  test_rough_basement.cpp test_checkpoint.cpp)
target_link_libraries(sedem_delta_tests PRIVATE sedem_delta GTest::gtest GTest::gtest_main)
# test_checkpoint.cpp damages checkpoint files with HDF5's C API.
find_package(HDF5 REQUIRED COMPONENTS C)
target_include_directories(sedem_delta_tests PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(sedem_delta_tests PRIVATE ${HDF5_C_LIBRARIES})
target_compile_definitions(sedem_delta_tests PRIVATE SEDEM_SCENES_DIR="${PROJECT_SOURCE_DIR}/examples/scenes")
include(GoogleTest)
gtest_discover_tests(sedem_delta_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
