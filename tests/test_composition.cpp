// How a scene is composed: the kind table (framework/api/kinds.hpp), the one
// place that builds plug-ins (framework/config/compose.hpp) and the scene
// built from its result; the plug-in boundary (the curve a contact model
// joins, the particle terms' own loops); the schemas as the only source of
// defaults.
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <iterator>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "framework/analysis/analysis.hpp"
#include "framework/api/error.hpp"
#include "framework/api/registry.hpp"
#include "tests/cli.hpp"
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
static_assert(std::size(kAllPluginKinds) == 8);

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

namespace {

// A per-particle term with only add(): a force along the flow and a torque
// against the spin, so that the default add_block shows what it samples.
class FlowProbe final : public ParticleTerm {
 public:
  void add(const ParticleSample& p, double& fx, double& fy, double& torque) const override {
    fx += 2 * p.ux - p.vx;
    fy += 3 * p.uy - p.vy;
    torque += p.fluid_rotation - 5 * p.omega;
  }
};

// A non-contact curve given in closed form: F = -2 F_C exp(-h/l), which
// reaches -F_C at h = l ln 2.
class ExponentialCurve final : public NoncontactCurve {
 public:
  ExponentialCurve(double F_C, double l) : F_C_(F_C), l_(l) {}
  bool empty() const override { return false; }
  double force(double h) const override { return -2 * F_C_ * std::exp(-h / l_); }
  double energy(double h) const override { return -2 * F_C_ * l_ * std::exp(-h / l_); }
  double range() const override { return 30 * l_; }
  Barrier barrier() const override { return {}; }

 private:
  double F_C_, l_;
};

class EmptyCurve final : public NoncontactCurve {
 public:
  bool empty() const override { return true; }
  double force(double) const override { return 0; }
  double energy(double) const override { return 0; }
  double range() const override { return 0; }
  Barrier barrier() const override { return {}; }
};

}  // namespace

TEST_CASE("boundary: stokes_drag and fluid_torque evaluate the drag of a shear cell themselves") {
  const Scenario sc = parse_scenario(drag_cell, "<drag>");
  auto scene = Scene::build(compose(sc), true);
  State& s = scene->state;
  const std::size_t n = s.size();
  REQUIRE(n > 10);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (std::size_t i = 0; i < n; ++i) {
    s.vx[i] += u(rng);
    s.vy[i] += u(rng);
    s.omega[i] += 1e6 * u(rng);
  }
  Forces f;
  scene->compute(s, nullptr, f, nullptr);
  // The closed forms (eqs 5, 6): F = 6 pi eta_F R_p (u - v) with
  // u = (G (y - R_p), 0), M = pi eta_F (2 R_p)^3 (-G/2 - w).
  const double R = sc.medium.R_p, eta = sc.medium.eta_F, G = sc.domain["G"];
  const double pi = std::acos(-1.0);
  const double cv = 6 * pi * eta * R, cw = pi * eta * 8 * R * R * R;
  for (std::size_t i = 0; i < n; ++i) {
    CAPTURE(i);
    CHECK(f.fx[i] == doctest::Approx(cv * (G * (s.y[i] - R) - s.vx[i])).epsilon(1e-12));
    CHECK(f.fy[i] == doctest::Approx(-cv * s.vy[i]).epsilon(1e-12));
    CHECK(f.torque[i] == doctest::Approx(cw * (-0.5 * G - s.omega[i])).epsilon(1e-12));
  }
  // What the scene computes is exactly the terms' own loops over the particles.
  Forces g;
  g.reset(n);
  for (const auto& t : scene->particle_terms()) t->add_block(s, 0, n, scene->domain(), g);
  CHECK((f.fx == g.fx).all());
  CHECK((f.fy == g.fy).all());
  CHECK((f.torque == g.torque).all());
  // And within round-off what their add() gives.
  const Domain& d = scene->domain();
  for (std::size_t i = 0; i < n; ++i) {
    ParticleSample p{s.vx[i], s.vy[i], s.omega[i], 0, 0, d.fluid_rotation()};
    d.fluid_velocity(s.x[i], s.y[i], p.ux, p.uy);
    double fx = 0, fy = 0, m = 0;
    for (const auto& t : scene->particle_terms()) t->add(p, fx, fy, m);
    CHECK(f.fx[i] == doctest::Approx(fx).epsilon(1e-12));
    CHECK(f.fy[i] == fy);
    CHECK(f.torque[i] == m);
  }
  // Treating the drag exactly, the integrator takes both terms over.
  scene->set_exact_drag(true);
  scene->compute(s, nullptr, f, nullptr);
  CHECK((f.fx == 0).all());
  CHECK((f.fy == 0).all());
  CHECK((f.torque == 0).all());
}

TEST_CASE("boundary: a particle term's default block samples the flow at each particle") {
  const Scenario sc = parse_scenario(drag_cell, "<drag>");
  auto scene = Scene::build(compose(sc), true);
  const State& s = scene->state;
  const Domain& d = scene->domain();
  const std::size_t n = s.size(), lo = n / 3, hi = 2 * n / 3;
  Forces f;
  f.reset(n);
  FlowProbe().add_block(s, lo, hi, d, f);
  for (std::size_t i = 0; i < n; ++i) {
    CAPTURE(i);
    if (i < lo || i >= hi) {
      CHECK(f.fx[i] == 0);
      CHECK(f.torque[i] == 0);
      continue;
    }
    double ux, uy;
    d.fluid_velocity(s.x[i], s.y[i], ux, uy);
    CHECK(f.fx[i] == 2 * ux - s.vx[i]);
    CHECK(f.fy[i] == 3 * uy - s.vy[i]);
    CHECK(f.torque[i] == d.fluid_rotation() - 5 * s.omega[i]);
  }
}

TEST_CASE("boundary: the contact model joins the non-contact curve it is given") {
  const Medium m = default_medium();
  auto jkr = Registry::global().make<ContactModel>("jkr_shifted", {}, m);
  // Unshifted against an empty curve: delta = -h, so h_x = -delta(x_lim).
  jkr->join(EmptyCurve());
  const ContactConstants c = jkr->constants();
  CHECK(c.h_x == -c.delta_lim);
  // Joined where the curve first reaches -F_C.
  const double l = 1e-9;
  jkr->join(ExponentialCurve(c.F_C, l));
  CHECK(jkr->constants().h_x == doctest::Approx(l * std::log(2.0)).epsilon(1e-12));
  CHECK(jkr->constants().h_primary_min < jkr->constants().h_x);
}

namespace {

// Every schema the program declares: the fixed sections' and the plug-ins'.
std::vector<std::pair<std::string, Schema>> all_schemas() {
  std::vector<std::pair<std::string, Schema>> v = {{"material", Medium::material_schema()},
                                                   {"fluid", Medium::fluid_schema()},
                                                   {"run", run_schema()},
                                                   {"analysis", analysis_schema()},
                                                   {"numerics", numerics_schema()},
                                                   {"integrator", integrator_section_schema()}};
  for (const PluginInfo* p : Registry::global().all()) v.emplace_back(p->name, p->schema);
  return v;
}

// The line of `coagulum plugins` that lists a key.
std::string listed(const std::string& out, const std::string& key) {
  const std::string start = "\n    " + key + " ";
  const auto at = out.find(start);
  if (at == std::string::npos) return "";
  return out.substr(at + 1, out.find('\n', at + 1) - at - 1);
}

const std::string with_jkr =
    "scenario: x\ndomain: {kind: free}\ninteractions:\n  vdw: {}\n  jkr_shifted: {}\n";

}  // namespace

TEST_CASE("defaults: every key is required or defaulted or optional - optional only without one") {
  std::set<std::string> optional;
  for (const auto& [where, schema] : all_schemas()) {
    CAPTURE(where);
    CHECK(schema.problem().empty());
    for (const auto& p : schema.params) {
      CAPTURE(p.name);
      CHECK(int(p.required()) + int(p.default_value.has_value()) + int(p.optional) == 1);
      if (p.optional) optional.insert(where + "." + p.name);
    }
    for (const auto& s : schema.strings) {
      CAPTURE(s.name);
      CHECK(int(s.required()) + int(s.default_value.has_value()) + int(s.optional) == 1);
      if (s.optional) optional.insert(where + "." + s.name);
    }
  }
  // h_bond falls back on the contact model's h_x, which no schema can know;
  // restitution replaces alpha_f, which has the default.
  CHECK(optional == std::set<std::string>{"analysis.h_bond", "normal_dissipation.restitution"});
  // No built-in plug-in requires a key: each may be named with {}.
  for (const PluginInfo* p : Registry::global().all()) {
    if (p->origin != "built-in") continue;
    CAPTURE(p->name);
    for (const auto& s : p->schema.params) CHECK_FALSE(s.required());
    for (const auto& s : p->schema.strings) CHECK_FALSE(s.required());
  }
}

TEST_CASE("defaults: coagulum plugins shows every default - names included") {
  const test::Cli r = test::cli("plugins");
  REQUIRE(r.status == 0);
  INFO(r.out);
  const std::string alpha = listed(r.out, "alpha_f"), method = listed(r.out, "method"),
                    drag = listed(r.out, "drag"), restitution = listed(r.out, "restitution");
  CHECK(contains(alpha, " 0.34 "));
  CHECK(contains(alpha, "restitution"));
  CHECK(contains(method, " dopri5 "));
  CHECK(contains(method, "rk4, dopri5"));
  CHECK(contains(drag, " explicit "));
  CHECK(contains(restitution, " optional "));
  // restitution is the only built-in key without a default.
  std::size_t optional = 0;
  for (auto at = r.out.find(" optional "); at != std::string::npos;
       at = r.out.find(" optional ", at + 1))
    ++optional;
  CHECK(optional == 1);
  const test::Cli md = test::cli("plugins --markdown");
  REQUIRE(md.status == 0);
  CHECK(contains(md.out, "| `alpha_f` | - | 0.34 | [0, 1000] |"));
  CHECK(contains(md.out, "| `method` | name | dopri5 | rk4, dopri5 |"));
  CHECK(contains(md.out, "| `drag` | name | explicit | explicit, exact, gjf |"));
}

TEST_CASE("defaults: alpha_f or restitution - not both") {
  const Scenario neither = parse_scenario(with_jkr + "  normal_dissipation: {}\n", "<t>");
  CHECK(neither.interaction("normal_dissipation")["alpha_f"] == 0.34);
  CHECK_FALSE(neither.interaction("normal_dissipation").has("restitution"));
  // The default is not written into the resolved scenario, which so still
  // takes a restitution.
  const YAML::Node resolved = YAML::Load(neither.resolved_yaml);
  CHECK_FALSE(resolved["interactions"]["normal_dissipation"]["alpha_f"]);
  CHECK_NOTHROW(parse_scenario(neither.resolved_yaml, "<resolved>",
                               {"interactions.normal_dissipation.restitution=0.5"}));
  const Scenario rest =
      parse_scenario(with_jkr + "  normal_dissipation: {restitution: 0.5}\n", "<t>");
  CHECK_FALSE(rest.interaction("normal_dissipation").has("alpha_f"));
  CHECK(rest.interaction("normal_dissipation")["restitution"] == 0.5);
  // Both: refused at the plug-in's line, from the file or from --set.
  auto error_of = [](const std::string& text, const std::vector<std::string>& sets) {
    try {
      parse_scenario(text, "<t>", sets);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(
      contains(error_of(with_jkr + "  normal_dissipation: {alpha_f: 0.3, restitution: 0.5}\n", {}),
               "<t>:6:3: interactions.normal_dissipation: give alpha_f or restitution, not both"));
  CHECK(contains(error_of(with_jkr + "  normal_dissipation: {alpha_f: 0.3}\n",
                          {"interactions.normal_dissipation.restitution=0.5"}),
                 "interactions.normal_dissipation: give alpha_f or restitution, not both"));
}

TEST_CASE("defaults: a schema that contradicts itself is refused when it registers") {
  auto with = [](ParamSpec p) {
    Schema s;
    s.params = {p};
    return s;
  };
  ParamSpec a = ranged("a", "-", 1.0, 0, 2, "doc");
  a.alternative = "b";
  CHECK(contains(with(a).problem(), "'b'"));
  ParamSpec o = optional_ranged("o", "-", 0, 1, "doc");
  o.default_value = 0.5;
  CHECK(contains(with(o).problem(), "optional and has a default"));
  CHECK(contains(with(ranged("r", "-", 3.0, 0, 2, "doc")).problem(), "outside [0, 2]"));
  Schema names;
  names.strings = {{"m", {"x", "y"}, "z", "doc"}};
  CHECK(contains(names.problem(), "'z'"));
  Schema twice;
  twice.params = {positive("k", "-", 1.0, "doc")};
  twice.strings = {{"k", {}, "x", "doc"}};
  CHECK(contains(twice.problem(), "declared twice"));
  CHECK_THROWS_WITH_AS(
      Registry::global().add<NormalTerm>(
          PluginInfo{"inconsistent_schema_term", "doc", with(a)},
          [](const Params&, const Medium&) -> std::unique_ptr<NormalTerm> { return nullptr; }),
      doctest::Contains("inconsistent schema"), Error);
  CHECK(Registry::global().find("inconsistent_schema_term") == nullptr);
}

TEST_CASE("defaults: names take their defaults from the schema - the scenario's integrator too") {
  const std::string text = "scenario: x\ndomain: {kind: free}\ninteractions: {}\n";
  const Scenario sc = parse_scenario(text, "<t>");
  CHECK(sc.integrator_kind == *integrator_section_schema().find_string("kind")->default_value);
  CHECK(sc.integrator_kind == "verlet");
  CHECK(sc.integrator.str("drag") == "explicit");
  CHECK(sc.integrator["max_dt_omega"] == 1.0);
  const Scenario rk = parse_scenario(text, "<t>", {"integrator.kind=rk"});
  CHECK(rk.integrator.str("method") == "dopri5");
  // As before, a name the file leaves out is not written into the resolved
  // scenario.
  CHECK_FALSE(YAML::Load(rk.resolved_yaml)["integrator"]["method"]);
  CHECK(Params::defaults(Registry::global().find("rk")->schema).str("method") == "dopri5");
}

TEST_CASE("defaults: the kinetic analysis takes its parameters from the analysis schema") {
  const Params d = Params::defaults(analysis_schema());
  const KineticsParams k;
  CHECK(k.lag_fraction == d["lag_fraction"]);
  CHECK(k.growth_lo == d["growth_lo"]);
  CHECK(k.growth_hi == d["growth_hi"]);
  CHECK(k.smooth_window == d["smooth_window"]);
  CHECK(k.plateau_slope_fraction == d["plateau_slope_fraction"]);
  const Scenario sc = parse_scenario(
      "scenario: x\ndomain: {kind: free}\ninteractions: {}\nanalysis: {growth_hi: 0.7}\n", "<t>");
  const KineticsParams g(sc.analysis);
  CHECK(g.growth_hi == 0.7);
  CHECK(g.growth_lo == d["growth_lo"]);
}
