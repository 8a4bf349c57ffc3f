#pragma once
// Helpers shared by the tests.
#include <memory>
#include <string>

#include "framework/scenario.hpp"
#include "framework/scene.hpp"

namespace coagulum::test {

// A scene from scenario text (not placed unless asked).
inline std::unique_ptr<Scene> scene_from(const std::string& yaml, bool place = false) {
  return Scene::build(parse_scenario(yaml, "<test>"), place);
}

inline std::string source_path(const std::string& rel) {
  return std::string(COAGULUM_SOURCE_DIR) + "/" + rel;
}

}  // namespace coagulum::test
