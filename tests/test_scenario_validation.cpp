// Scenario loading and validation: every bad file in tests/scenarios/bad gives
// its own message naming file, line, key path and what was expected; --set
// overrides; defaults in the resolved scenario; the `validate` command.
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "framework/api/error.hpp"
#include "tests/cli.hpp"
#include "tests/support.hpp"

using namespace coagulum;

namespace {

using test::Cli;
using test::cli;

std::string bad_path(const std::string& file) {
  return test::source_path("tests/scenarios/bad/" + file);
}

// The message that loading a file throws; empty when it loads.
std::string load_error(const std::string& path, const std::vector<std::string>& sets = {}) {
  try {
    load_scenario(path, sets);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string parse_error(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    parse_scenario(text, "<text>", sets);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// One bad file: the line of the problem (0: the whole file), the key path
// (empty: the whole file) and what the message must say.
struct BadFile {
  std::string file;
  int line;
  std::string path;
  std::vector<std::string> expected;
};

const std::vector<BadFile>& bad_files() {
  static const std::vector<BadFile> v = {
      {"alpha_and_restitution.yaml",
       7,
       "interactions.normal_dissipation",
       {"give alpha_f or restitution, not both"}},
      {"contact_without_jkr.yaml",
       6,
       "interactions.sliding",
       {"'sliding' acts in contact and needs 'jkr_shifted'"}},
      {"domain_too_small.yaml", 3, "domain", {"leaves no room for a particle of radius"}},
      {"duplicate_key.yaml",
       6,
       "interactions.vdw",
       {"duplicate key 'vdw' (first given at line 5)"}},
      {"empty.yaml", 0, "", {"expected a mapping of sections at the top, got nothing"}},
      {"initial_key_of_other_kind.yaml",
       8,
       "initial.doublets",
       {"unknown key 'doublets'; expected one of: frame, min_gap, kind, file, velocities"}},
      {"initial_missing_file.yaml",
       5,
       "initial.file",
       {"no such file 'no_such_start.h5' (looked for ", "bad/no_such_start.h5"}},
      {"initial_no_seeds.yaml", 5, "initial", {"kind seeded asks for no seed aggregates"}},
      {"initial_unknown_kind.yaml", 5, "initial.kind", {"lattice", "random, file, seeded"}},
      {"list_for_number.yaml", 5, "material.E", {"expected a number (Pa), got a list"}},
      {"missing_domain_kind.yaml",
       4,
       "domain.kind",
       {"missing required key 'kind' (one of: ", "free", "shear_cell_2d"}},
      {"missing_library.yaml",
       4,
       "plugins[0]",
       {"plug-in library '", "libno_such_plugin.so", "could not be loaded"}},
      {"missing_name.yaml", 2, "scenario", {"missing required key 'scenario'"}},
      {"negative_radius.yaml",
       4,
       "material.R_p",
       {"-50e-9 is out of range: expected a value in (0, inf) m (particle radius)"}},
      {"non_name_key.yaml", 6, "material", {"expected a key name, got a list"}},
      {"null_domain.yaml", 3, "domain", {"expected a mapping with a 'kind', got nothing"}},
      {"nu_out_of_range.yaml",
       3,
       "material.nu",
       {"0.5 is out of range: expected a value in (-1, 0.5) (Poisson's ratio)"}},
      {"phi_out_of_range.yaml",
       5,
       "domain.phi",
       {"0.75 is out of range: expected a value in [0, 0.6]"}},
      {"psi0_out_of_range.yaml",
       7,
       "interactions.edl.psi0",
       {"-40 is out of range: expected a value in [-1, 1] V (surface potential)"}},
      {"seed_overflow.yaml",
       3,
       "seed",
       {"expected a non-negative integer below 2^64", "'99999999999999999999999'"}},
      {"stop_without_window.yaml",
       7,
       "run.stop",
       {"missing plateau_window (s) or plateau_strain (G t)"}},
      {"strain_end_without_shear.yaml",
       6,
       "run.strain_end",
       {"strain units need a sheared domain", "domain 'free' has shear rate G = 0",
        "give run.t_end in seconds"}},
      {"string_radius.yaml", 3, "material.R_p", {"expected a number (m), got 'abc'"}},
      {"t_end_and_strain_end.yaml",
       7,
       "run.strain_end",
       {"give run.t_end or run.strain_end, not both", "run.t_end = 1e-06 s",
        "run.strain_end / G = 3e-05 s"}},
      {"syntax_error.yaml", 4, "", {"YAML syntax error"}},
      {"top_level_list.yaml", 0, "", {"expected a mapping of sections at the top, got a list"}},
      {"two_documents.yaml", 6, "", {"expected one YAML document, found 2"}},
      {"two_errors.yaml",
       3,
       "material.R_p",
       {"(2 problems)", "0 is out of range", "run.sample_step: unknown key 'sample_step'"}},
      {"unknown_domain_kind.yaml",
       3,
       "domain.kind",
       {"unknown domain 'box'; registered: ", "free"}},
      {"unknown_integrator.yaml",
       6,
       "integrator.kind",
       {"unknown integrator 'euler'; registered: ", "verlet"}},
      {"unknown_key.yaml",
       6,
       "interactions.edl.psi_0",
       {"unknown key 'psi_0'; expected one of: psi0, kappa_inv, h_cut"}},
      {"unknown_plugin.yaml",
       6,
       "interactions.vdv",
       {"unknown interaction plug-in 'vdv'; registered: ", "vdw", "plugins"}},
      {"unknown_section.yaml",
       5,
       "matrial",
       {"unknown section 'matrial'; expected one of: scenario, seed, material"}},
      {"wrong_plugin_kind.yaml",
       6,
       "interactions.verlet",
       {"'verlet' is not an interaction", "name it as integrator.kind"}},
  };
  return v;
}

void check_message(const BadFile& b, const std::string& msg) {
  INFO("file: ", b.file, "\nmessage:\n", msg);
  CHECK(msg.find(b.file) != std::string::npos);
  if (b.line > 0) CHECK(msg.find(fmt::format("{}:{}:", b.file, b.line)) != std::string::npos);
  if (!b.path.empty()) CHECK(msg.find(fmt::format(": {}: ", b.path)) != std::string::npos);
  for (const auto& e : b.expected) CHECK(msg.find(e) != std::string::npos);
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

const char* const good_text = R"(scenario: good
domain: { kind: free }
interactions:
  vdw: { A_H: 2e-20 }
  jkr_shifted: {}
  normal_dissipation: {}
)";

}  // namespace

TEST_CASE("validation: every bad scenario file is listed here with the message it must give") {
  std::set<std::string> on_disk, listed;
  for (const auto& e : std::filesystem::directory_iterator(bad_path("")))
    if (e.path().extension() == ".yaml") on_disk.insert(e.path().filename().string());
  for (const auto& b : bad_files()) listed.insert(b.file);
  CHECK(on_disk == listed);
  CHECK(listed.size() >= 12);
}

TEST_CASE("validation: each bad scenario file gives its specific message") {
  for (const auto& b : bad_files()) {
    SUBCASE(b.file.c_str()) {
      std::string msg;
      try {
        load_scenario(bad_path(b.file));
        FAIL("loaded without an error: ", b.file);
      } catch (const Error& e) {
        msg = e.what();
      }
      check_message(b, msg);
    }
  }
}

TEST_CASE("validation: a file with two problems reports both - each with its line") {
  const std::string msg = load_error(bad_path("two_errors.yaml"));
  CHECK(contains(msg, "the scenario is not valid (2 problems):"));
  CHECK(contains(msg, "two_errors.yaml:3:18: material.R_p: 0 is out of range"));
  CHECK(contains(msg,
                 "two_errors.yaml:6:21: run.sample_step: unknown key 'sample_step'; "
                 "expected one of: t_end, sample_dt"));
}

TEST_CASE("validation: files that cannot be read are named") {
  CHECK(contains(load_error(bad_path("no_such_file.yaml")),
                 "no_such_file.yaml: cannot open the scenario file"));
  CHECK(contains(load_error(bad_path("")), "is a directory, not a scenario file"));
}

TEST_CASE("validation: malformed input is reported - never a crash or a stray exception") {
  const char* const cases[][2] = {
      {"", "got nothing"},
      {"just a scalar", "got a scalar"},
      {"- a\n- b\n", "got a list"},
      {"~", "got nothing"},
      {"scenario: x\nscenario: y\ndomain: {kind: free}\ninteractions: {}\n",
       "scenario: duplicate key 'scenario' (first given at line 1)"},
      {"scenario: x\ndomain: {kind: free}\ninteractions: {}\n? [a, b]\n: 3\n",
       "(top level): expected a key name, got a list"},
      {"scenario: x\ndomain: {kind: free}\ninteractions: {[vdw]: {}}\n",
       "interactions: expected a key name, got a list"},
      {"scenario: x\ndomain: {kind: free}\ninteractions: {}\n~: 1\n",
       "(top level): expected a key name, got nothing"},
      {"scenario: x\ndomain: {kind: free}\ninteractions: {~: {}}\n",
       "interactions: expected a key name, got nothing"},
      {"scenario: x\ndomain: {kind: free}\ninteractions: {}\nmatériel: {}\n",
       "unknown section 'matériel'"},
      {"scenario: x\ndomain: {kind: free}\ninteractions: {}\nmaterial: {R_p: 1e999}\n",
       "material.R_p: expected a number (m), got '1e999'"},
      {"scenario: x\ndomain: {kind: free}\ninteractions: {}\nmaterial: {R_p: .nan}\n",
       "material.R_p: .nan is out of range"},
      {"scenario: x\ndomain: {kind: free}\ninteractions: {}\nmaterial: {R_p: }\n",
       "<text>:4:12: material.R_p: expected a number (m), got nothing"},
      {"scenario: x\nseed: -3\ndomain: {kind: free}\ninteractions: {}\n", "seed: expected"},
      {"scenario: x\nseed: 1.5\ndomain: {kind: free}\ninteractions: {}\n", "seed: expected"},
      {"scenario: x\nseed: [1]\ndomain: {kind: free}\ninteractions: {}\n", "got a list"},
      {"scenario: x\nseed: 18446744073709551616\ndomain: {kind: free}\ninteractions: {}\n",
       "seed: expected a non-negative integer below 2^64"},
      {"scenario:\n  name: x\ndomain: {kind: free}\ninteractions: {}\n",
       "scenario: expected a name, got a mapping"},
      {"scenario: x\ndomain: free\ninteractions: {}\n",
       "domain: expected a mapping with a 'kind', got a scalar"},
      {"scenario: x\ndomain: {kind: [free]}\ninteractions: {}\n",
       "domain.kind: expected a name, got a list"},
      {"scenario: x\ndomain: {kind: vdw}\ninteractions: {}\n",
       "domain.kind: 'vdw' is a pair (non-contact normal) plug-in, not a domain"},
      {"scenario: x\ndomain: {kind: free}\ninteractions: [vdw, edl]\n",
       "interactions: expected a mapping of plug-in names, got a list"},
      {"scenario: x\ndomain: {kind: free}\ninteractions: {vdw: 3}\n",
       "interactions.vdw: expected a mapping of keys, got a scalar"},
      {"scenario: x\ndomain: {kind: free}\ninteractions: {}\nplugins: lib.so\n",
       "plugins: expected a list of library paths, got a scalar"},
      {"scenario: x\ndomain: {kind: free}\ninteractions: {}\nplugins: ['']\n",
       "plugins[0]: expected a library path, got an empty string"},
      {"scenario: x\ndomain: {kind: free}\ninteractions: {}\nplugins: [[a]]\n",
       "plugins[0]: expected a library path, got a list"},
      {"scenario: x\ndomain: {kind: free}\ninteractions: {}\nrun: *nowhere\n", "YAML syntax error"},
      // An alias that refers to its own mapping.
      {"scenario: x\ndomain: {kind: free}\ninteractions: &a {vdw: *a}\n",
       "interactions.vdw.vdw: unknown key 'vdw'"},
      {"scenario: x\ndomain: {kind: free}\ninteractions: {}\nrun: &r [*r]\n",
       "run: expected a mapping of keys, got a list"},
      {"scenario: x\n\tdomain: 1\n", "YAML syntax error"},
      {"scenario: x\ndomain: {kind: free}\ninteractions: {}\n---\n---\n",
       "expected one YAML document, found 3"},
  };
  for (const auto& c : cases) {
    INFO("scenario text:\n", c[0]);
    std::string msg;
    CHECK_THROWS_AS(
        [&] {
          try {
            parse_scenario(c[0], "<text>");
          } catch (const Error& e) {
            msg = e.what();
            throw;
          }
        }(),
        Error);
    INFO("message:\n", msg);
    CHECK(contains(msg, c[1]));
  }
  const std::string deep = "scenario: x\nrun: " + std::string(5000, '[') + std::string(5000, ']');
  CHECK_THROWS_AS(parse_scenario(deep, "<text>"), Error);
}

TEST_CASE("validation: seeds take the whole 64-bit range - and a byte-order mark is accepted") {
  const Scenario sc = parse_scenario(
      "\xEF\xBB\xBFscenario: x\nseed: 18446744073709551615\ndomain: {kind: free}\n"
      "interactions: {}\n",
      "<text>");
  CHECK(sc.seed == std::numeric_limits<std::uint64_t>::max());
  CHECK(YAML::Load(sc.resolved_yaml)["seed"].as<std::uint64_t>() == sc.seed);
}

TEST_CASE("validation: empty sections take their defaults") {
  const Scenario sc = parse_scenario(
      "scenario: x\nmaterial:\nfluid:\ndomain: {kind: free}\ninteractions:\nrun:\n", "<text>");
  CHECK(sc.interactions.empty());
  CHECK(sc.material["R_p"] == 50e-9);
  CHECK(sc.fluid["T"] == 298.15);
  CHECK(sc.run["t_end"] == 1e-6);
}

TEST_CASE("validation: the resolved scenario holds every default") {
  const Scenario sc = parse_scenario(good_text, "<text>");
  const YAML::Node r = YAML::Load(sc.resolved_yaml);
  CHECK(r["scenario"].as<std::string>() == "good");
  CHECK(r["seed"].as<std::uint64_t>() == 1);
  CHECK(r["material"]["R_p"].as<double>() == 50e-9);
  CHECK(r["material"]["nu"].as<double>() == 0.2);
  CHECK(r["fluid"]["eta_F"].as<double>() == 1.0e-3);
  CHECK(r["domain"]["kind"].as<std::string>() == "free");
  CHECK(r["domain"]["h0"].as<double>() == 250e-9);
  CHECK(r["domain"]["Pe"].as<double>() == 10.0);
  CHECK(r["interactions"]["vdw"]["A_H"].as<double>() == 2e-20);    // as given
  CHECK(r["interactions"]["vdw"]["h_cut"].as<double>() == 30e-9);  // default
  CHECK(r["interactions"]["jkr_shifted"].IsMap());
  CHECK(!r["interactions"]["normal_dissipation"]["alpha_f"]);    // optional, no default
  CHECK(r["integrator"]["kind"].as<std::string>() == "verlet");  // default integrator
  CHECK(r["integrator"]["dt"].as<double>() == 1e-10);
  CHECK(r["run"]["t_end"].as<double>() == 1e-6);
  CHECK(r["run"]["sample_dt"].as<double>() == 4e-10);
  // The interactions keep the file's order.
  REQUIRE(sc.interactions.size() == 3);
  CHECK(sc.interactions[0].first == "vdw");
  CHECK(sc.interactions[2].first == "normal_dissipation");
  // And the resolved text loads back to the same scenario.
  const Scenario again = parse_scenario(YAML::Dump(r), "<resolved>");
  CHECK(YAML::Dump(YAML::Load(again.resolved_yaml)) == YAML::Dump(r));
}

TEST_CASE("validation: --set overrides a value - and the resolved scenario shows it") {
  const Scenario sc =
      load_scenario(test::source_path("scenarios/two_particles.yaml"),
                    {"interactions.edl.psi0=-0.03", "seed=11", "integrator.dt=2e-11"});
  CHECK(sc.interaction("edl")["psi0"] == -0.03);
  CHECK(YAML::Load(sc.resolved_yaml)["interactions"]["edl"]["psi0"].as<double>() == -0.03);
  CHECK(sc.seed == 11);
  CHECK(sc.integrator["dt"] == 2e-11);
  // A key the file leaves out, and a whole section it leaves out.
  const Scenario added =
      parse_scenario(good_text, "<text>", {"interactions.edl.psi0=-0.02", "fluid.T=310"});
  CHECK(added.has_interaction("edl"));
  CHECK(added.interaction("edl")["psi0"] == -0.02);
  CHECK(added.interaction("edl")["kappa_inv"] == 1e-9);
  CHECK(added.fluid["T"] == 310);
}

TEST_CASE("validation: a bad --set value is reported as coming from --set") {
  const std::string path = test::source_path("scenarios/two_particles.yaml");
  const std::string msg = load_error(path, {"material.R_p=abc"});
  CHECK(contains(msg, "two_particles.yaml: the scenario is not valid (1 problem)"));
  CHECK(contains(msg, "--set material.R_p: material.R_p: expected a number (m), got 'abc'"));
  CHECK(!contains(msg, "two_particles.yaml:7"));
  CHECK(contains(load_error(path, {"interactions.edl.psi0=[1, 2]"}),
                 "--set interactions.edl.psi0: interactions.edl.psi0: expected a number (V), "
                 "got a list"));
  CHECK(contains(load_error(path, {"domain.kind=box"}),
                 "--set domain.kind: domain.kind: unknown domain 'box'"));
  CHECK(contains(load_error(path, {"material=3"}),
                 "--set material: material: expected a mapping of keys, got a scalar"));
}

TEST_CASE("validation: --set cannot bring in keys or sections the schemas do not know") {
  const std::string path = test::source_path("scenarios/two_particles.yaml");
  CHECK(contains(load_error(path, {"interactions.vdw.A_h=1e-20"}),
                 "--set interactions.vdw.A_h: interactions.vdw.A_h: unknown key 'A_h'; "
                 "expected one of: A_H, h_cut"));
  CHECK(contains(load_error(path, {"matrial.R_p=1e-7"}),
                 "--set matrial.R_p: matrial: unknown section 'matrial'"));
  CHECK(contains(load_error(path, {"interactions.vdv.A_H=1e-20"}),
                 "--set interactions.vdv.A_H: interactions.vdv: unknown interaction plug-in "
                 "'vdv'"));
}

TEST_CASE("validation: malformed --set arguments are named") {
  CHECK(contains(parse_error(good_text, {"material.R_p"}),
                 "--set material.R_p: expected KEY.PATH=VALUE"));
  CHECK(contains(parse_error(good_text, {"=1"}), "--set =1: expected KEY.PATH=VALUE"));
  CHECK(contains(parse_error(good_text, {"material..R_p=1"}), "empty key"));
  CHECK(contains(parse_error(good_text, {"material.R_p=[1"}), "the value is not valid YAML"));
  CHECK(contains(parse_error(good_text, {"scenario.name=x"}),
                 "--set scenario.name=x: 'scenario' is not a mapping in the scenario"));
  CHECK(contains(parse_error(good_text, {"material.R_p="}),
                 "--set material.R_p: material.R_p: expected a number (m), got nothing"));
}

TEST_CASE(
    "validation: coagulum validate exits non-zero and prints the message for every bad file") {
  for (const auto& b : bad_files()) {
    SUBCASE(b.file.c_str()) {
      const Cli r = cli(fmt::format("validate 'tests/scenarios/bad/{}'", b.file));
      INFO(r.out);
      CHECK(r.status == 1);
      check_message(b, r.out);
    }
  }
}

TEST_CASE("validation: coagulum validate accepts the two-particle scenario") {
  const Cli r = cli("validate scenarios/two_particles.yaml");
  INFO(r.out);
  CHECK(r.status == 0);
  CHECK(contains(r.out, "scenarios/two_particles.yaml: valid"));
}

TEST_CASE("validation: coagulum validate reports --set problems") {
  Cli r = cli("validate scenarios/two_particles.yaml --set material.R_p=abc");
  CHECK(r.status == 1);
  CHECK(contains(r.out, "--set material.R_p: material.R_p: expected a number (m), got 'abc'"));
  r = cli("validate scenarios/two_particles.yaml --set material.R_p");
  CHECK(r.status == 1);
  CHECK(contains(r.out, "expected KEY.PATH=VALUE"));
  r = cli("validate scenarios/two_particles.yaml --set interactions.edl.psi0=-0.03");
  CHECK(r.status == 0);
}

TEST_CASE("validation: docs/scenarios.md lists every key of the fixed sections") {
  std::ifstream in(test::source_path("docs/scenarios.md"));
  REQUIRE(in);
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::vector<std::pair<std::string, Schema>> sections = {
      {"material", Medium::material_schema()},
      {"fluid", Medium::fluid_schema()},
      {"run", run_schema()},
      {"analysis", analysis_schema()},
      {"numerics", numerics_schema()}};
  for (const auto& [section, schema] : sections) {
    CHECK(contains(doc, fmt::format("### `{}`", section)));
    for (const auto& p : schema.params) {
      INFO(section, ".", p.name, " is missing from docs/scenarios.md");
      CHECK(contains(doc, fmt::format("| `{}` | {} |", p.name, p.unit)));
    }
  }
}
