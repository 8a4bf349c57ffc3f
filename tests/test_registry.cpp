// The plug-in registry: the built-in plug-ins and their schemas, out-of-tree
// libraries loaded by path or through a scenario's `plugins:`, and the ways a
// library load fails. The registry is one per process and a library's
// registrars run once, so every case here holds in any order and when all run
// in one process.
#include <dlfcn.h>
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <link.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "framework/api/error.hpp"
#include "framework/api/registry.hpp"
#include "framework/config/compose.hpp"
#include "tests/cli.hpp"
#include "tests/support.hpp"

using namespace coagulum;

namespace {

using test::Cli;
using test::cli;

const std::string example_lib = COAGULUM_EXAMPLE_PLUGIN;
const std::string duplicate_lib = COAGULUM_DUPLICATE_PLUGIN;

std::string canonical(const std::string& p) {
  return std::filesystem::weakly_canonical(p).string();
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

std::string load_error(const std::string& lib) {
  try {
    Registry::global().load_library(lib);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// Loading a library runs its code, so the tests consent to what they load.
void trust_the_build() {
  PluginTrust t;
  t.dirs = {std::filesystem::path(example_lib).parent_path().string()};
  Registry::global().set_trust(t);
}

void trust_everything() {
  PluginTrust t;
  t.any = true;
  Registry::global().set_trust(t);
}

// The example scenario with the library given the way a user would give it on
// the command line.
Scenario example_scenario() {
  return load_scenario(test::source_path("tests/scenarios/example_plugin.yaml"),
                       {fmt::format("plugins=[{}]", example_lib)});
}

}  // namespace

TEST_CASE("registry: the built-in plug-ins are registered under their scenario names") {
  const std::vector<std::pair<std::string, PluginKind>> builtin = {
      {"vdw", PluginKind::normal},
      {"edl", PluginKind::normal},
      {"jkr_shifted", PluginKind::contact},
      {"normal_dissipation", PluginKind::contact_term},
      {"sliding", PluginKind::contact_term},
      {"rolling", PluginKind::contact_term},
      {"hydration_wall", PluginKind::wall},
      {"stokes_drag", PluginKind::particle},
      {"fluid_torque", PluginKind::particle},
      {"free", PluginKind::domain},
      {"shear_cell_2d", PluginKind::domain},
      {"verlet", PluginKind::integrator},
  };
  for (const auto& [name, kind] : builtin) {
    INFO(name);
    const PluginInfo* p = Registry::global().find(name);
    REQUIRE(p != nullptr);
    CHECK(p->name == name);
    CHECK(p->kind == kind);
    CHECK(p->origin == "built-in");
    CHECK(!p->doc.empty());
  }
  CHECK(Registry::global().find("no_such_plugin") == nullptr);
  CHECK(Registry::global().take_deferred_errors().empty());
}

TEST_CASE("registry: every parameter of every schema has a unit - a doc and a sane default") {
  for (const PluginInfo* p : Registry::global().all()) {
    CHECK(!p->doc.empty());
    for (const ParamSpec& s : p->schema.params) {
      INFO(p->name, ".", s.name);
      CHECK(!s.name.empty());
      CHECK(!s.unit.empty());
      CHECK(!s.doc.empty());
      if (s.default_value) CHECK(s.in_range(*s.default_value));
      CHECK(p->schema.find(s.name) == &s);  // names are unique within a schema
    }
    for (const auto& need : p->requires_plugins) CHECK(Registry::global().find(need) != nullptr);
  }
  for (const Schema& s :
       {Medium::material_schema(), Medium::fluid_schema(), coagulum::run_schema()})
    for (const ParamSpec& q : s.params) {
      INFO(q.name);
      CHECK(!q.unit.empty());
      CHECK(!q.doc.empty());
    }
}

TEST_CASE("registry: loading the example library registers example_exponential") {
  trust_the_build();
  Registry::global().load_library(example_lib);
  const PluginInfo* p = Registry::global().find("example_exponential");
  REQUIRE(p != nullptr);
  CHECK(p->kind == PluginKind::normal);
  CHECK(canonical(p->origin) == canonical(example_lib));
  const std::vector<std::string> params = {"B", "lambda", "h_cut"};
  REQUIRE(p->schema.params.size() == params.size());
  for (std::size_t k = 0; k < params.size(); ++k) CHECK(p->schema.params[k].name == params[k]);
  // A second load, under the same or another spelling of the path, is a no-op.
  const std::size_t n = Registry::global().all().size();
  CHECK_NOTHROW(Registry::global().load_library(example_lib));
  const std::filesystem::path lib(example_lib);
  CHECK_NOTHROW(
      Registry::global().load_library((lib.parent_path() / "." / lib.filename()).string()));
  CHECK(Registry::global().all().size() == n);
}

TEST_CASE("registry: a scenario listing the example library composes its term") {
  trust_the_build();
  const Scenario sc = example_scenario();
  REQUIRE(sc.plugin_libraries.size() == 1);
  CHECK(canonical(sc.plugin_libraries[0]) == canonical(example_lib));
  CHECK(sc.has_interaction("example_exponential"));
  CHECK(sc.interaction("example_exponential")["B"] == 2e-20);
  CHECK(YAML::Load(sc.resolved_yaml)["plugins"][0].as<std::string>() == example_lib);

  // The profile is vdw plus the plug-in's term, force-shifted at its cutoff.
  const auto with = Scene::build(compose(sc), false);
  const auto vdw_only = test::scene_from(
      "scenario: ref\ndomain: {kind: free}\ninteractions:\n  vdw: {A_H: 1.3e-20, h_cut: 30e-9}\n");
  const double B = 2e-20, lambda = 1e-9, h_cut = 20e-9;
  for (double h : {0.5e-9, 1e-9, 3e-9, 10e-9, 19e-9, 25e-9}) {
    INFO("h = ", h);
    const double term =
        h < h_cut ? B / lambda * (std::exp(-h / lambda) - std::exp(-h_cut / lambda)) : 0.0;
    const double diff = with->profile().force(h) - vdw_only->profile().force(h);
    CHECK(diff == doctest::Approx(term).epsilon(1e-9).scale(B / lambda));
  }
  CHECK(with->profile().force(1e-9) > vdw_only->profile().force(1e-9));
}

TEST_CASE("registry: a relative plugins: path is found beside the scenario file") {
  trust_the_build();
  const test::TempDir dir;
  const std::string rel = std::filesystem::relative(example_lib, dir.path).string();
  const std::string file = dir.sub("relative.yaml");
  std::ofstream(file) << fmt::format(
      "scenario: relative\nplugins: [{}]\ndomain: {{kind: free}}\n"
      "interactions: {{example_exponential: {{}}}}\n",
      rel);
  const Scenario sc = load_scenario(file);
  REQUIRE(sc.plugin_libraries.size() == 1);
  CHECK(sc.plugin_libraries[0] == example_lib);
  CHECK(sc.interaction("example_exponential")["lambda"] == 1e-9);
}

TEST_CASE("registry: a library that registers a taken name is refused - naming both") {
  trust_the_build();
  for (int attempt = 0; attempt < 2; ++attempt) {  // the second load repeats the reason
    const std::string msg = load_error(duplicate_lib);
    INFO(msg);
    CHECK(contains(msg, duplicate_lib));
    CHECK(contains(msg, "'vdw'"));
    CHECK(contains(msg, "already registered (by built-in)"));
  }
  const PluginInfo* vdw = Registry::global().find("vdw");
  REQUIRE(vdw != nullptr);
  CHECK(vdw->origin == "built-in");
  CHECK(vdw->kind == PluginKind::normal);
  CHECK(Registry::global().take_deferred_errors().empty());
  // Through a scenario the refusal is a validation error at plugins[0].
  std::string msg;
  try {
    load_scenario(test::source_path("scenarios/two_particles.yaml"),
                  {fmt::format("plugins=[{}]", duplicate_lib)});
  } catch (const Error& e) {
    msg = e.what();
  }
  CHECK(contains(msg, "--set plugins: plugins[0]: plug-in library '" + duplicate_lib));
  CHECK(contains(msg, "'vdw'"));
}

TEST_CASE("registry: a library path that does not exist is named") {
  const std::string missing = test::source_path("no/such/libnothing.so");
  const std::string msg = load_error(missing);
  CHECK(contains(msg, "plug-in library '" + missing + "' could not be loaded"));
}

TEST_CASE("registry: a file that is not a library fails clearly") {
  trust_everything();
  const std::string not_lib = test::source_path("scenarios/two_particles.yaml");
  const std::string msg = load_error(not_lib);
  INFO(msg);
  CHECK(contains(msg, "plug-in library '" + not_lib + "' could not be loaded: "));
  CHECK(msg.size() >
        std::string("plug-in library '' could not be loaded: ").size() + not_lib.size());
  CHECK(contains(load_error(test::source_path("scenarios")), "could not be loaded"));
}

TEST_CASE("registry: a library that registers nothing is refused") {
  // The C math library is a shared library with no registrar in it; by its path,
  // since a bare name is no file.
  void* h = dlopen("libm.so.6", RTLD_NOW | RTLD_NOLOAD);
  REQUIRE(h != nullptr);
  link_map* map = nullptr;
  REQUIRE(dlinfo(h, RTLD_DI_LINKMAP, &map) == 0);
  const std::string libm = map->l_name;
  dlclose(h);
  REQUIRE(libm.find('/') != std::string::npos);
  trust_everything();
  for (int attempt = 0; attempt < 2; ++attempt)
    CHECK(contains(load_error(libm), "'" + libm + "' loaded but registered no plug-in"));
}

TEST_CASE("registry: the program loads - lists and uses the example library") {
  Cli r = cli(fmt::format("plugins --load '{}'", example_lib));
  CHECK(r.status == 0);
  CHECK(contains(r.out,
                 fmt::format("example_exponential  [pair (non-contact normal); {}]", example_lib)));
  r = cli(fmt::format("plugins --markdown --load '{}'", example_lib));
  CHECK(r.status == 0);
  CHECK(contains(r.out, "## `example_exponential`"));
  CHECK(contains(r.out, "| `lambda` | m | 1e-09 | (0, inf) | decay length |"));
  r = cli(fmt::format(
      "validate tests/scenarios/example_plugin.yaml --set 'plugins=[{}]' --allow-plugins",
      example_lib));
  INFO(r.out);
  CHECK(r.status == 0);
  CHECK(contains(r.out, "valid (2 interaction plug-ins"));
  r = cli(fmt::format(
      "force-curve tests/scenarios/example_plugin.yaml --set 'plugins=[{}]' --plugin-dir '{}' "
      "--h-min 1e-9 --h-max 25e-9 --n 2",
      example_lib, std::filesystem::path(example_lib).parent_path().string()));
  CHECK(r.status == 0);
  CHECK(contains(r.out, "h\tU\tF\n"));
  r = cli("validate tests/scenarios/example_plugin.yaml");
  CHECK(r.status == 1);
  CHECK(contains(r.out, "unknown interaction plug-in 'example_exponential'"));
  r = cli(fmt::format("plugins --load '{}'", duplicate_lib));
  CHECK(r.status == 1);
  CHECK(contains(r.out, "'vdw'"));
}

TEST_CASE("registry: docs/plugins.md is what `coagulum plugins --markdown` prints") {
  std::ifstream in(test::source_path("docs/plugins.md"));
  REQUIRE(in);
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const Cli r = cli("plugins --markdown");
  REQUIRE(r.status == 0);
  INFO("regenerate with: ./build/coagulum plugins --markdown > docs/plugins.md");
  CHECK(doc == r.out);
}
