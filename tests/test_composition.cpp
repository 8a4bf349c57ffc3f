// How a scene is composed: the kind table (framework/api/kinds.hpp), the one
// place that builds plug-ins (framework/config/compose.hpp) and the scene
// built from its result.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cmath>
#include <iterator>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "framework/api/error.hpp"
#include "framework/api/registry.hpp"
#include "tests/support.hpp"

using namespace coagulum;

namespace {

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

Medium default_medium() {
  return Medium::from(Params::defaults(Medium::material_schema()),
                      Params::defaults(Medium::fluid_schema()));
}

const char* const drag_cell = R"(scenario: drag
seed: 5
domain: { kind: shear_cell_2d, L: 3e-6, phi: 0.2, G: 6.4e4 }
interactions:
  stokes_drag: {}
  fluid_torque: {}
)";

}  // namespace

// The base classes and their kinds, as the table pairs them.
#define COAGULUM_TEST_KIND_OF(Base, kind_, name_, noun_, section_, count_, slot_) \
  static_assert(KindOf<Base>::value == PluginKind::kind_);                        \
  static_assert(KindOf<Base>::count == KindCount::count_);
COAGULUM_PLUGIN_KINDS(COAGULUM_TEST_KIND_OF)
#undef COAGULUM_TEST_KIND_OF
static_assert(std::size(kAllPluginKinds) == 7);

TEST_CASE("kinds: every kind has a name and a noun and a place in the scenario of its own") {
  std::set<std::string> names, nouns;
  for (const PluginKind k : kAllPluginKinds) {
    const KindInfo info = kind_info(k);
    CAPTURE(info.name);
    CHECK(info.kind == k);
    CHECK(std::string(info.name) != "?");
    CHECK(std::string(kind_name(k)) == info.name);
    names.insert(info.name);
    nouns.insert(info.noun);
    // A plug-in named as a section's kind is the one of its kind.
    if (!is_interaction(k)) CHECK(info.count == KindCount::one);
  }
  CHECK(names.size() == std::size(kAllPluginKinds));
  CHECK(nouns.size() == std::size(kAllPluginKinds));
  // The names messages and `coagulum plugins` show.
  CHECK(std::string(kind_name(PluginKind::normal)) == "pair (non-contact normal)");
  CHECK(std::string(kind_name(PluginKind::contact)) == "pair (contact model)");
  CHECK(std::string(kind_name(PluginKind::contact_term)) == "pair (contact sub-model)");
  CHECK(std::string(kind_name(PluginKind::wall)) == "wall");
  CHECK(std::string(kind_name(PluginKind::particle)) == "particle (fluid)");
  CHECK(std::string(kind_name(PluginKind::domain)) == "domain");
  CHECK(std::string(kind_name(PluginKind::integrator)) == "integrator");
  CHECK(std::string(kind_info(PluginKind::domain).section) == "domain");
  CHECK(std::string(kind_info(PluginKind::integrator).section) == "integrator");
}

TEST_CASE("kinds: every registered plug-in is built into the member of its own kind") {
  const Medium m = default_medium();
  std::set<PluginKind> seen;
  for (const PluginInfo* info : Registry::global().all()) {
    CAPTURE(info->name);
    Composition c;
    c.medium = m;
    c.add(info->name, Params::defaults(info->schema));
    for (const PluginKind k : kAllPluginKinds) CHECK(c.size(k) == (k == info->kind ? 1u : 0u));
    seen.insert(info->kind);
    // Asked for as another kind, the registry refuses it and says why.
    if (info->kind != PluginKind::domain) {
      const std::string why =
          fmt::format("is a {} plug-in, not a domain one", kind_name(info->kind));
      CHECK_THROWS_WITH_AS(
          (void)Registry::global().make<Domain>(info->name, Params::defaults(info->schema), m),
          doctest::Contains(why.c_str()), Error);
    }
  }
  // The built-in plug-ins cover every kind.
  CHECK(seen.size() == std::size(kAllPluginKinds));
}

TEST_CASE("compose: the plug-ins of a scenario - each built once in the scenario's order") {
  const Scenario sc = load_scenario(test::source_path("scenarios/quickstart.yaml"));
  const Composition c = compose(sc);
  CHECK(c.source == sc.source);
  CHECK(c.seed == 11);
  CHECK(c.pair_table == 256);
  CHECK(c.medium.R_p == sc.medium.R_p);
  CHECK(c.normal_terms.size() == 2);
  CHECK(c.contact_model != nullptr);
  CHECK(c.contact_terms.size() == 3);
  CHECK(c.wall_terms.size() == 1);
  REQUIRE(c.particle_terms.size() == 2);
  // stokes_drag, then fluid_torque, as the file lists them.
  CHECK(c.particle_terms[0]->translational_coefficient() > 0);
  CHECK(c.particle_terms[1]->rotational_coefficient() > 0);
  CHECK(c.domain != nullptr);
  CHECK(c.integrator != nullptr);
  CHECK(c.domain->periodic_x());
}

TEST_CASE("compose: a plug-in that fails to build is reported with its place in the scenario") {
  Scenario sc = parse_scenario(drag_cell, "<drag>");
  sc.domain.set("L", 1e-9);  // no room for a particle
  CHECK_THROWS_WITH_AS(compose(sc), doctest::Contains("<drag>: domain: L = 1e-09 m leaves no room"),
                       Error);
  // The reporting form goes on and builds the others.
  std::vector<std::string> failed;
  const Composition c =
      compose(sc, [&](const std::string& path, std::size_t k, const std::exception& e) {
        failed.push_back(path);
        CHECK(k == kNotAnInteraction);
        CHECK(contains(e.what(), "leaves no room"));
      });
  CHECK(failed == std::vector<std::string>{"domain"});
  CHECK(c.domain == nullptr);
  CHECK(c.particle_terms.size() == 2);
  CHECK(c.integrator != nullptr);
  // Validation composes too, and reports the same problem at the file's line.
  try {
    parse_scenario(std::string(drag_cell) + "material: { R_p: 2e-6 }\n", "<drag>");
    FAIL("validated");
  } catch (const Error& e) {
    CHECK(contains(e.what(), "<drag>:3:"));
    CHECK(contains(e.what(), ": domain: L = 3e-06 m leaves no room"));
  }
}

TEST_CASE("compose: two compositions of one scenario make scenes with the same forces") {
  const Scenario sc = load_scenario(test::source_path("scenarios/quickstart.yaml"));
  auto a = Scene::build(compose(sc), true);
  auto b = Scene::build(compose(sc), true);
  REQUIRE(a->state.size() == b->state.size());
  Forces fa, fb;
  a->compute(a->state, a->history.data(), fa, nullptr);
  b->compute(b->state, b->history.data(), fb, nullptr);
  CHECK((fa.fx == fb.fx).all());
  CHECK((fa.fy == fb.fy).all());
  CHECK((fa.torque == fb.torque).all());
}
