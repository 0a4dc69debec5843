// Scene files: YAML text <-> SceneSpec (schema in docs/scene-format.md).
//
// Parsing checks the whole file before returning anything: YAML syntax, unknown keys (with the
// closest valid key suggested), types, required keys, then every value and cross-reference
// (check_scene). A problem throws SceneError (a sedem::Error) whose message reads
//     FILE:LINE:COLUMN: KEY.PATH: DETAIL
// e.g. "exp1.yaml:23:5: fault.slip_rate[1].from_ka: must be >= 0 (got -5)". The status is
// SEDEM_ERR_UNKNOWN_ID for a name that refers to no material or body, otherwise
// SEDEM_ERR_INVALID_ARGUMENT.
#pragma once
#include <string>

#include "scene/scene_check.hpp"
#include "scene/scene_spec.hpp"

namespace sedem::scene {

// Reads and parses a scene file. source_path = source_name = path (as given), source_text = its
// text. A file that cannot be read throws SceneError (SEDEM_ERR_INVALID_ARGUMENT).
SceneSpec parse_scene_file(const std::string &path);

// Parses scene text; `name` stands for the file in error messages (source_name = name,
// source_path = "", source_text = text).
SceneSpec parse_scene_text(const std::string &text, const std::string &name);

// Writes a spec as scene YAML in the schema's key order, with every value explicit (defaults
// included) and numbers in the shortest form that reads back exactly: parse_scene_text(
// scene_to_yaml(s), ...) gives a spec equal to s except for the source_* fields. The tilt is
// written as rate_deg_per_ka. Does not validate.
std::string scene_to_yaml(const SceneSpec &spec);

// The built-in demo scene (the text of examples/scenes/demo.yaml, embedded at build time), for
// `sedem run` without a scene file.
const std::string &demo_scene_text();
SceneSpec demo_scene();  // parse_scene_text(demo_scene_text(), "demo.yaml (built in)")

}  // namespace sedem::scene
