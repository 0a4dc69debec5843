# Scene file tests (GoogleTest): the example scenes parse to their values and round-trip, defaults,
# and every class of error gives its message with the right file, line, column and key path.
find_package(GTest REQUIRED)
add_executable(sedem_scene_tests
  scene_test_util.cpp
  test_scene_examples.cpp
  test_scene_defaults.cpp
  test_scene_errors.cpp)
target_link_libraries(sedem_scene_tests PRIVATE sedem_scene GTest::gtest GTest::gtest_main)
target_compile_definitions(sedem_scene_tests PRIVATE
  SEDEM_SCENES_DIR="${PROJECT_SOURCE_DIR}/examples/scenes"
  SEDEM_SCENE_FORMAT_DOC="${PROJECT_SOURCE_DIR}/docs/scene-format.md")
target_compile_options(sedem_scene_tests PRIVATE -Wall -Wextra)
include(GoogleTest)
gtest_discover_tests(sedem_scene_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
