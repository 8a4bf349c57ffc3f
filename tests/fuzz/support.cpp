#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "tests/fuzz/fuzz.hpp"

namespace coagulum::fuzz {
namespace {

struct WorkDir {
  std::string path;
  WorkDir() {
    // No HDF5 filter plug-ins: a mutated file may name any filter.
    setenv("HDF5_PLUGIN_PRELOAD", "::", 1);
    const char* tmp = std::getenv("TMPDIR");
    std::string templ = std::string(tmp && *tmp ? tmp : "/tmp") + "/coagulum-fuzz-XXXXXX";
    if (!mkdtemp(templ.data())) throw std::runtime_error("cannot create " + templ);
    path = templ;
  }
  ~WorkDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

// Every node once: aliases make a tree a graph, with cycles (`&a {k: *a}`) and
// shared nodes (each level naming the one before twice).
bool walk(const YAML::Node& n, std::vector<YAML::Node>& seen) {
  for (const auto& m : seen)
    if (m.is(n)) return false;
  seen.push_back(n);
  switch (n.Type()) {
    case YAML::NodeType::Scalar: return n.Scalar().find("plugins") != std::string::npos;
    case YAML::NodeType::Sequence:
      for (const auto& e : n)
        if (walk(e, seen)) return true;
      return false;
    case YAML::NodeType::Map:
      for (const auto& kv : n)
        if (walk(kv.first, seen) || walk(kv.second, seen)) return true;
      return false;
    default: return false;
  }
}

bool walk(const YAML::Node& n) {
  std::vector<YAML::Node> seen;
  return walk(n, seen);
}

}  // namespace

const std::string& work_dir() {
  static const WorkDir dir;
  return dir.path;
}

std::string write_file(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = work_dir() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path);
  return path;
}

bool names_plugins(const std::string& text) {
  if (text.find("plugins") != std::string::npos) return true;
  // The first document, the one both loaders read (the scenario loader
  // rejects a text of several).
  try {
    return walk(YAML::Load(text));
  } catch (const YAML::Exception&) {
    return false;
  }
}

}  // namespace coagulum::fuzz
