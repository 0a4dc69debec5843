// Helpers shared by the scene tests.
#pragma once
#include <string>

#include "scene/scene_yaml.hpp"

namespace sedem::scene::test {

// The first field in which two specs differ ("" if equal), ignoring source_path/text/name.
std::string first_difference(const SceneSpec &a, const SceneSpec &b);

// Path of an example scene file.
std::string example(const std::string &file);

}  // namespace sedem::scene::test
