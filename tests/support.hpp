#pragma once
// Helpers shared by the tests.
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/scene.hpp"

namespace coagulum::test {

// A scene from scenario text (not placed unless asked).
inline std::unique_ptr<Scene> scene_from(const std::string& yaml, bool place = false) {
  return Scene::build(compose(parse_scenario(yaml, "<test>")), place);
}

inline std::string source_path(const std::string& rel) {
  return std::string(COAGULUM_SOURCE_DIR) + "/" + rel;
}

// Mean and standard error of the mean of independent samples.
struct Mean {
  double sum = 0, sum2 = 0;
  double n = 0;
  void add(double v) {
    sum += v;
    sum2 += v * v;
    n += 1;
  }
  double mean() const { return sum / n; }
  double se() const { return std::sqrt((sum2 / n - mean() * mean()) / (n - 1)); }
};

// A fresh directory, removed again at the end of the test.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& prefix = "coagulum-test") {
    static std::atomic<int> counter{0};
    path = std::filesystem::temp_directory_path() /
           (prefix + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string sub(const std::string& name) const { return (path / name).string(); }
};

}  // namespace coagulum::test
