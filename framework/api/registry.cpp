#include "framework/api/registry.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>

#include "framework/api/error.hpp"

namespace coagulum {

namespace fs = std::filesystem;

namespace {

// The path with every symbolic link resolved, or nothing when it names nothing.
std::optional<fs::path> real_path(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::canonical(p, ec);
  if (ec) return std::nullopt;
  return r;
}

bool within(const fs::path& file, const fs::path& dir) {
  return std::mismatch(dir.begin(), dir.end(), file.begin(), file.end()).first == dir.end();
}

}  // namespace

std::vector<std::string> plugin_dirs_from_environment() {
  std::vector<std::string> dirs;
  const char* e = std::getenv("COAGULUM_PLUGIN_DIRS");
  if (!e) return dirs;
  std::stringstream ss(e);
  for (std::string d; std::getline(ss, d, ':');)
    if (!d.empty()) dirs.push_back(d);
  return dirs;
}

Registry& Registry::global() {
  static Registry r;
  return r;
}

void Registry::insert(PluginInfo info, std::any factory) {
  if (const std::string why = info.schema.problem(); !why.empty())
    throw Error(fmt::format("plug-in '{}' from {} declares an inconsistent schema: {}", info.name,
                            origin_, why));
  auto it = entries_.find(info.name);
  if (it != entries_.end())
    throw Error(fmt::format("plug-in name '{}' from {} is already registered (by {})", info.name,
                            origin_, it->second.info.origin));
  info.origin = origin_;
  const std::string name = info.name;
  entries_.emplace(name, Entry{std::move(info), std::move(factory)});
}

const PluginInfo* Registry::find(const std::string& name) const {
  auto it = entries_.find(name);
  return it == entries_.end() ? nullptr : &it->second.info;
}

std::vector<const PluginInfo*> Registry::all() const {
  std::vector<const PluginInfo*> v;
  for (const auto& [name, e] : entries_) v.push_back(&e.info);
  return v;
}

const std::any& Registry::factory(const std::string& name, PluginKind kind) const {
  auto it = entries_.find(name);
  if (it == entries_.end()) throw Error(fmt::format("no plug-in named '{}' is registered", name));
  if (it->second.info.kind != kind)
    throw Error(fmt::format("plug-in '{}' is a {} plug-in, not a {} one", name,
                            kind_name(it->second.info.kind), kind_name(kind)));
  return it->second.factory;
}

std::vector<std::string> Registry::take_deferred_errors() {
  auto v = std::move(deferred_);
  deferred_.clear();
  return v;
}

void Registry::set_trust(const PluginTrust& trust) {
  trust_any_ = trust.any;
  trusted_dirs_.clear();
  trusted_libraries_.clear();
  std::error_code ec;
  for (const auto& d : trust.dirs)
    if (const auto r = real_path(d); r && fs::is_directory(*r, ec))
      trusted_dirs_.push_back(r->string());
  for (const auto& l : trust.libraries)
    if (const auto r = real_path(l)) trusted_libraries_.push_back(r->string());
}

void Registry::load_library(const std::string& path) {
  std::error_code ec;
  const auto real = real_path(path);
  if (!real || fs::is_directory(*real, ec))
    throw Error(fmt::format("plug-in library '{}' could not be loaded: {}", path,
                            real ? "it is a directory" : "no such file"));
  // The file checked is the file loaded: dlopen gets its real path, which
  // holds a '/', so the system's library search never applies.
  const std::string canonical = real->string();
  const bool trusted = trust_any_ ||
                       std::find(trusted_libraries_.begin(), trusted_libraries_.end(), canonical) !=
                           trusted_libraries_.end() ||
                       std::any_of(trusted_dirs_.begin(), trusted_dirs_.end(),
                                   [&](const std::string& d) { return within(*real, d); });
  if (!trusted) {
    const std::string dir = real->parent_path().string();
    throw Error(fmt::format(
        "plug-in library '{}' is not loaded: loading a library runs its code, and nothing "
        "consents to this one; to consent, give --allow-plugins, or --plugin-dir {}, or list {} "
        "in COAGULUM_PLUGIN_DIRS",
        canonical, dir, dir));
  }
  for (const auto& l : loaded_)
    if (l == canonical) return;
  // A library's registrars run once per process, so a second dlopen of a
  // rejected library would register nothing and hide the first reason.
  if (auto it = rejected_.find(canonical); it != rejected_.end()) throw Error(it->second);
  const std::size_t before = entries_.size();
  origin_ = path;
  deferred_.clear();
  void* handle = dlopen(canonical.c_str(), RTLD_NOW | RTLD_LOCAL);
  origin_ = "built-in";
  if (!handle) {
    const char* why = dlerror();
    throw Error(fmt::format("plug-in library '{}' could not be loaded: {}", path,
                            why ? why : "unknown reason"));
  }
  auto errors = take_deferred_errors();
  if (!errors.empty()) {
    std::string msg = fmt::format("plug-in library '{}' was rejected: ", path);
    for (std::size_t k = 0; k < errors.size(); ++k) msg += (k ? "; " : "") + errors[k];
    rejected_.emplace(canonical, msg);
    throw Error(msg);
  }
  if (entries_.size() == before) {
    const std::string msg =
        fmt::format("plug-in library '{}' loaded but registered no plug-in", path);
    rejected_.emplace(canonical, msg);
    throw Error(msg);
  }
  loaded_.push_back(canonical);
}

}  // namespace coagulum
