# sedem_scene: YAML scene files -> SceneSpec (lib/scene/scene_yaml.hpp), and the checks every
# SceneSpec passes before a run (lib/scene/scene_check.hpp). Schema: docs/scene-format.md.
find_package(yaml-cpp REQUIRED)
if(TARGET yaml-cpp::yaml-cpp)
  set(SEDEM_YAML_CPP_TARGET yaml-cpp::yaml-cpp)
else()
  set(SEDEM_YAML_CPP_TARGET yaml-cpp)  # Debian 12's yaml-cpp 0.7 exports the plain name
endif()

# The built-in demo scene: examples/scenes/demo.yaml embedded as a string (re-generated when the
# file changes).
set(SEDEM_DEMO_SCENE ${PROJECT_SOURCE_DIR}/examples/scenes/demo.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SEDEM_DEMO_SCENE})
file(READ ${SEDEM_DEMO_SCENE} SEDEM_DEMO_SCENE_TEXT)
configure_file(demo_scene.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/demo_scene.cpp @ONLY)

add_library(sedem_scene STATIC
  scene_check.cpp
  scene_yaml.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/demo_scene.cpp)
target_link_libraries(sedem_scene PUBLIC sedem_core ${SEDEM_YAML_CPP_TARGET})
set_target_properties(sedem_scene PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(sedem_scene PRIVATE -Wall -Wextra)
