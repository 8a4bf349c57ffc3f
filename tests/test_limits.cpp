// Inputs that pass the declared ranges but would overflow, exhaust memory or
// do nothing: refused with a message that names the keys, before anything runs.
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "framework/api/error.hpp"
#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/app/sweep.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/neighbors.hpp"
#include "framework/engine/scene.hpp"
#include "tests/cli.hpp"
#include "tests/support.hpp"

using namespace coagulum;
namespace fs = std::filesystem;
using test::TempDir;

namespace {

using test::Cli;
using test::cli;

std::string quickstart() { return test::source_path("scenarios/quickstart.yaml"); }

// The message load_scenario throws for the quickstart with these overrides.
std::string refusal(const std::vector<std::string>& sets) {
  try {
    (void)load_scenario(quickstart(), sets);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

std::string write(const TempDir& d, const std::string& name, const std::string& text) {
  const std::string p = d.sub(name);
  std::ofstream(p) << text;
  return p;
}

std::string sweep_refusal(const std::string& text) {
  try {
    (void)parse_sweep(text, "s.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

std::string sweep_on_quickstart(const std::string& rest) {
  return fmt::format("scenario: {}\n{}", quickstart(), rest);
}

}  // namespace

TEST_CASE("limits: a shear cell with more particles than can be indexed is refused at validation") {
  for (const std::string set :
       {"domain.L=1e308", "domain.L=1e10", "domain.L=1", "material.R_p=5e-324"}) {
    const std::string msg = refusal({set});
    INFO(set, "\n", msg);
    CHECK(contains(msg, ": domain: "));
    CHECK(contains(msg, "domain.L = "));
    CHECK(contains(msg, "domain.phi = 0.4"));
    CHECK(contains(msg, "material.R_p = "));
    CHECK(contains(msg, "the program can index"));
  }
}

TEST_CASE("limits: a shear cell whose particles need more memory than the machine has is refused") {
  // 4e9 particles: within 32-bit indices, far beyond any machine's memory.
  const std::string msg = refusal({"domain.L=1.25e-2"});
  INFO(msg);
  CHECK(contains(msg, "domain.L = 0.0125 m, domain.phi = 0.4 and material.R_p = 5e-08 m make"));
  CHECK(contains(msg, "of memory (about 2 KiB each), more than this machine's"));
}

TEST_CASE("limits: a shear cell with no particle is refused naming domain.phi") {
  for (const std::string set : {"domain.phi=0", "domain.phi=1e-9"}) {
    const std::string msg = refusal({set});
    INFO(msg);
    CHECK(contains(msg, "domain.phi = "));
    CHECK(contains(msg, "rounds to none; raise domain.phi or domain.L"));
  }
}

TEST_CASE("limits: a dilute shear cell places its particles and lists their pairs") {
  // 64 particles in 1 cm: a cell grid of particle diameters would hold 5e9 cells.
  const Scenario sc = load_scenario(quickstart(), {"domain.L=1e-2", "domain.phi=1e-8"});
  auto scene = Scene::build(compose(sc), true);
  const State& s = scene->state;
  REQUIRE(s.size() == 64);
  const double R = sc.medium.R_p;
  for (std::size_t i = 0; i < s.size(); ++i) {
    CHECK(s.x[i] >= 0);
    CHECK(s.x[i] <= 1e-2);
    CHECK(s.y[i] >= R);
    CHECK(s.y[i] <= 0.5e-2 - R);
  }
  NeighborList<2> nl;
  nl.configure(3 * R, 0.5 * R, Box2{}.with_period(0, 1e-2));
  nl.build(s);
  CHECK(nl.rows() == 64);
}

TEST_CASE("limits: the neighbour list bins sparse particles on O(N) cells and finds every pair") {
  // Pairs 1 um apart, 1 m between pairs: cells of r_list would number 3e13.
  State s;
  s.resize(200);
  for (std::size_t i = 0; i < 200; ++i) {
    s.x[i] = static_cast<double>(i / 2 % 10) + (i % 2 ? 1e-6 : 0.0);
    s.y[i] = static_cast<double>(i / 20);
  }
  NeighborList<2> nl;
  nl.configure(1.5e-6, 1e-7, Box2{});
  nl.build(s);
  REQUIRE(nl.pairs() == 100);
  for (std::size_t i = 0; i < 200; i += 2) {
    REQUIRE(nl.end(i) - nl.begin(i) == 1);
    CHECK(*nl.begin(i) == i + 1);
  }
}

TEST_CASE("limits: the neighbour list refuses particles that flew off or became non-finite") {
  // 20000 particles in a 30 um square and one 1 km away: an unstable integration.
  State s;
  s.resize(20001);
  for (std::size_t i = 0; i < 20000; ++i) {
    s.x[i] = 2.2e-7 * static_cast<double>(i % 141);
    s.y[i] = 2.2e-7 * static_cast<double>(i / 141);
  }
  s.x[20000] = 1e3;
  s.y[20000] = -1e3;
  NeighborList<2> nl;
  nl.configure(1.2e-7, 1e-8, Box2{});
  try {
    nl.build(s);
    FAIL("no error");
  } catch (const Error& e) {
    INFO(e.what());
    CHECK(contains(e.what(), "the 20001 particles spread over 1e+03 m x 1e+03 m"));
    CHECK(contains(e.what(), "the integration has become unstable"));
  }
  s.x[20000] = std::nan("");
  try {
    nl.build(s);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(contains(e.what(), "not finite"));
  }
}

TEST_CASE("limits: a run of no sample or of too many samples or steps is refused at validation") {
  std::string msg = refusal({"run.sample_dt=1e-3"});
  INFO(msg);
  CHECK(contains(msg, "--set run.sample_dt: run.sample_dt: 0.001 s exceeds run.t_end = 4e-05 s"));
  msg = refusal({"run.t_end=1e300", "run.sample_dt=1e-300"});
  CHECK(contains(msg,
                 "run.sample_dt: run.t_end / run.sample_dt = 1e+300 / 1e-300 = inf samples, "
                 "more than the 1e+08"));
  msg = refusal({"run.t_end=1", "run.sample_dt=1e-9"});
  CHECK(contains(msg, "= 1e+09 samples, more than the 1e+08"));
  msg = refusal({"integrator.dt=1e-308"});
  CHECK(contains(msg,
                 "--set integrator.dt: integrator.dt: run.t_end / integrator.dt = 4e-05 / "
                 "1e-308 = 4e+303 steps, more than the 1e+12"));
  CHECK(!contains(msg, "stability"));
  msg = refusal({"integrator={kind: rk, dt_max: 1e-300}"});
  CHECK(contains(msg, "integrator.dt_max: run.t_end / integrator.dt_max"));
  // At the limits, valid.
  CHECK_NOTHROW(load_scenario(quickstart(), {"run.sample_dt=4e-5"}));
}

TEST_CASE("limits: scenario and sweep files are read up to 4 MiB") {
  TempDir d;
  std::string big = "scenario: big\nx: [";
  while (big.size() <= kMaxInputFileBytes) big += "1, 2, 3, 4, 5, 6, 7, 8, 9, 10, ";
  big += "0]\n";
  const std::string file = write(d, "big.yaml", big);
  for (const std::string& f : {file, std::string("/dev/zero")}) {
    try {
      (void)load_scenario(f);
      FAIL("no error");
    } catch (const Error& e) {
      CHECK(std::string(e.what()) ==
            f + ": the scenario file is larger than 4 MiB, the most a scenario file may hold");
    }
    try {
      (void)load_sweep(f);
      FAIL("no error");
    } catch (const Error& e) {
      CHECK(std::string(e.what()) ==
            f + ": the sweep file is larger than 4 MiB, the most a sweep file may hold");
    }
  }
  const Cli r = cli("validate /dev/zero");
  CHECK(r.status == 1);
  CHECK(contains(r.out, "/dev/zero: the scenario file is larger than 4 MiB"));
}

TEST_CASE("limits: --set with an empty key component is refused") {
  for (const std::string set : {"material.R_p.=1", ".material.R_p=1", "material..R_p=1"}) {
    const std::string msg = refusal({set});
    INFO(msg);
    CHECK(contains(msg,
                   fmt::format("--set {}: empty key in '{}'", set, set.substr(0, set.find('=')))));
  }
}

TEST_CASE("limits: a sweep of too many runs is refused naming the key") {
  std::string msg = sweep_refusal(sweep_on_quickstart("seeds: 100000000\n"));
  INFO(msg);
  CHECK(contains(msg,
                 "s.yaml:2:8: seeds: 1 points x 1e+08 seeds = 1e+08 runs, more than the "
                 "100000 a sweep may have"));
  std::string grid = "points:\n  - grid:\n";
  for (int k = 0; k < 6; ++k)
    grid += fmt::format("      interactions.vdw.A_H{}: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n", k);
  msg = sweep_refusal(sweep_on_quickstart(grid));
  CHECK(contains(msg,
                 "points[0].grid.interactions.vdw.A_H5: the points so far make 1e+06 points, "
                 "more than the 100000 runs"));
}

TEST_CASE("limits: a sweep file with a key given twice is refused with both lines") {
  const std::string msg = sweep_refusal(sweep_on_quickstart(
      "seeds: 2\nseeds: 3\npoints:\n  - grid: { domain.G: [1], domain.G: [2] }\n"));
  INFO(msg);
  CHECK(contains(msg, "s.yaml:3:1: seeds: duplicate key 'seeds' (first given at line 2)"));
  CHECK(contains(msg,
                 "s.yaml:5:28: points[0].grid.domain.G: duplicate key 'domain.G' (first "
                 "given at line 5)"));
}

TEST_CASE("limits: sweep and point names must each be one directory name") {
  for (const std::string name : {".", ".."}) {
    const std::string msg = sweep_refusal(sweep_on_quickstart("sweep: '" + name + "'\n"));
    INFO(msg);
    CHECK(contains(msg, "s.yaml:2:8: sweep: cannot name a directory under out/sweeps/: '" + name +
                            "' names no directory of its own"));
  }
  TempDir d;
  try {
    (void)load_sweep(write(d, "..yaml", sweep_on_quickstart("")));
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(contains(e.what(),
                   ": sweep: the file's stem '.' cannot name a directory under "
                   "out/sweeps/: '.' names no directory of its own; give `sweep:`"));
  }
  const std::string msg = sweep_refusal(sweep_on_quickstart(
      "points:\n  - list:\n      - { scenario: '" + std::string(300, 'a') + "' }\n"));
  INFO(msg);
  CHECK(contains(msg, "s.yaml: points[0].list: point 0 (scenario="));
  CHECK(contains(msg, "cannot be a directory's name: 309 bytes, more than the 255"));
}

TEST_CASE("limits: a sweep directory that cannot be read is an error naming the path") {
  TempDir d;
  const std::string file = write(d, "s.yaml", sweep_on_quickstart(""));
  const std::string out = d.sub("out");
  fs::create_directories(out);
  fs::create_symlink("runs", fs::path(out) / "runs");  // a loop: every look-up fails
  Sweep sweep(load_sweep(file), SweepOptions{out, false, false}, nullptr);
  try {
    sweep.scan();
    FAIL("no error");
  } catch (const Error& e) {
    INFO(e.what());
    CHECK(contains(e.what(), out + "/runs/base/seed=11/sweep-run.yaml: cannot access: "));
  }
}

TEST_CASE("limits: force-curve refuses non-finite or reversed separations and absurd --n") {
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           {"--h-max inf", "force-curve: --h-max inf: must be finite"},
           {"--h-min nan", "force-curve: --h-min nan: must be finite"},
           {"--h-min 1e-9 --h-max 1e-9", "force-curve: --h-max 1e-09 must exceed --h-min 1e-09"},
           {"--n 1", "force-curve: --n 1: must be at least 2"},
           {"--n 2000000000",
            "force-curve: --n 2000000000: more than the 1000000 points a table may have"}}) {
    const Cli r = cli("force-curve " + c.args);
    INFO(c.args, "\n", r.out);
    CHECK(r.status == 1);
    CHECK(contains(r.out, c.message));
    CHECK(!contains(r.out, "nan\t"));
  }
}

TEST_CASE("limits: every usage error exits with status 64") {
  for (const std::string args :
       {"", "bogus", "validate", "run --no-such-option", "force-curve --n x", "analyze"}) {
    const Cli r = cli(args);
    INFO(args, "\n", r.out);
    CHECK(r.status == 64);
  }
  CHECK(cli("--help").status == 0);
  CHECK(cli("--version").status == 0);
}

TEST_CASE("limits: the fixed-step integrators refuse an interval of more than 1e15 steps") {
  const Scenario sc = load_scenario(test::source_path("scenarios/two_particles.yaml"));
  for (const std::string kind : {"verlet", "rk"}) {
    auto scene = Scene::build(compose(sc), true);
    Params p = Params::defaults(Registry::global().find(kind)->schema);
    p.set("dt", 1e-308);
    if (kind == "rk") p.set_str("method", "rk4");
    auto integrator = Registry::global().make<Integrator>(kind, p, sc.medium);
    try {
      integrator->advance_to(*scene, 1e-8);
      FAIL("no error");
    } catch (const Error& e) {
      INFO(e.what());
      CHECK(contains(e.what(),
                     "reaching t = 1.000000e-08 s from t = 0.000000e+00 s takes 1e+300 "
                     "steps of dt = 1e-308 s, more than the 1e15 a run can take"));
    }
    CHECK(scene->state.t == 0);
  }
}
