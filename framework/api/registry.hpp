#pragma once
// The plug-in registry: every force, domain and integrator a scenario can name
// registers itself here under that name, with its parameter schema. Built-in
// plug-ins register when the core library loads; out-of-tree ones when the
// scenario's `plugins:` libraries are loaded.
#include <any>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/api/kinds.hpp"
#include "framework/api/params.hpp"
#include "framework/api/terms.hpp"

namespace coagulum {

struct PluginInfo {
  std::string name;  // the scenario name
  std::string doc;   // one line
  Schema schema;
  std::vector<std::string> requires_plugins;  // other plug-ins the scene must list
  PluginKind kind = PluginKind::normal;
  std::string origin;  // "built-in" or the library it came from
};

// What the user consented to load. A library runs its code the moment it is
// loaded, so a library is loaded only when this covers it; by default nothing
// does, and a scenario, a trajectory's stored scenario or a sweep file naming
// a library is refused.
struct PluginTrust {
  bool any = false;                    // --allow-plugins: every library
  std::vector<std::string> dirs;       // libraries whose real path lies in or below one of these
  std::vector<std::string> libraries;  // these libraries (`coagulum plugins --load`)
};

// The directories listed in COAGULUM_PLUGIN_DIRS (':'-separated; empty
// entries are skipped, so an empty entry never means the working directory).
std::vector<std::string> plugin_dirs_from_environment();

template <class Base>
using Factory = std::function<std::unique_ptr<Base>(const Params&, const Medium&)>;

class Registry {
 public:
  static Registry& global();

  template <class Base>
  void add(PluginInfo info, Factory<Base> make) {
    info.kind = KindOf<Base>::value;
    insert(std::move(info), std::any(std::move(make)));
  }

  const PluginInfo* find(const std::string& name) const;
  std::vector<const PluginInfo*> all() const;

  template <class Base>
  std::unique_ptr<Base> make(const std::string& name, const Params& p, const Medium& m) const {
    const std::any& f = factory(name, KindOf<Base>::value);
    return std::any_cast<const Factory<Base>&>(f)(p, m);
  }

  // Which libraries load_library may load; paths are taken as real paths now.
  void set_trust(const PluginTrust& trust);

  // Loads an out-of-tree plug-in library from a file: a relative path is
  // relative to the working directory, and the system's library search never
  // applies. Throws an Error naming the library when no such file exists, when
  // the trust does not cover it (then nothing of it runs), when it cannot be
  // loaded, registers nothing, or registers a name already taken. Loading the
  // same library twice is a no-op; loading a rejected one again repeats its
  // error.
  void load_library(const std::string& path);

  // Errors raised while static registrars ran (duplicates); cleared on read.
  std::vector<std::string> take_deferred_errors();
  void defer_error(std::string e) { deferred_.push_back(std::move(e)); }

 private:
  struct Entry {
    PluginInfo info;
    std::any factory;
  };
  void insert(PluginInfo info, std::any factory);
  const std::any& factory(const std::string& name, PluginKind kind) const;

  std::map<std::string, Entry> entries_;
  std::vector<std::string> deferred_;
  std::vector<std::string> loaded_;
  std::map<std::string, std::string> rejected_;  // library -> why, to repeat on a second load
  bool trust_any_ = false;
  std::vector<std::string> trusted_dirs_, trusted_libraries_;  // real paths
  std::string origin_ = "built-in";
};

// Registers a plug-in at static-initialisation time: one line in the plug-in's file.
template <class Base>
struct Registrar {
  Registrar(PluginInfo info, Factory<Base> make) {
    try {
      Registry::global().add<Base>(std::move(info), std::move(make));
    } catch (const std::exception& e) {
      Registry::global().defer_error(e.what());
    }
  }
};

}  // namespace coagulum
