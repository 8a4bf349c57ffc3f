// Who may run code: a scenario's `plugins:` libraries are loaded only with the
// user's consent (--allow-plugins, --plugin-dir, COAGULUM_PLUGIN_DIRS, or
// `plugins --load`). Without it, validate, analyze and sweep --dry-run refuse
// and nothing of the library runs: the test library creates the file that
// COAGULUM_TEST_LOAD_MARKER names the moment it is loaded. Names resolve to
// files only, never through the system's library search.
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "framework/api/error.hpp"
#include "framework/api/registry.hpp"
#include "tests/support.hpp"

using namespace coagulum;
namespace fs = std::filesystem;
using test::TempDir;

namespace {

const std::string marker_lib = fs::canonical(COAGULUM_MARKER_PLUGIN).string();

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// The program, run in `cwd` with COAGULUM_PLUGIN_DIRS unset unless `env` sets it.
struct Cli {
  int status = -1;
  std::string out;
};

Cli cli(const std::string& args, const fs::path& marker, const fs::path& cwd,
        const std::string& env = "") {
  const std::string cmd = fmt::format(
      "cd '{}' && env -u COAGULUM_PLUGIN_DIRS OMP_NUM_THREADS=1 COAGULUM_TEST_LOAD_MARKER='{}' "
      "{} '{}' {} < /dev/null 2>&1",
      cwd.string(), marker.string(), env, COAGULUM_EXE, args);
  Cli r;
  std::unique_ptr<FILE, int (*)(FILE*)> p(::popen(cmd.c_str(), "r"), ::pclose);
  REQUIRE(p);
  char buf[4096];
  while (const std::size_t n = std::fread(buf, 1, sizeof buf, p.get())) r.out.append(buf, n);
  const int st = ::pclose(p.release());
  if (WIFEXITED(st)) r.status = WEXITSTATUS(st);
  return r;
}

// A short two-particle scenario that names `lib` under plugins.
std::string scenario_text(const std::string& lib) {
  return fmt::format(
      "scenario: trust\nplugins: [{}]\ndomain: {{kind: free, h0: 250e-9, Pe: 10}}\n"
      "interactions: {{vdw: {{}}}}\nintegrator: {{kind: verlet, dt: 1e-11}}\n"
      "run: {{t_end: 1e-8, sample_dt: 1e-9}}\n",
      lib);
}

std::string write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p.string();
}

// A copy of the test library at `p`.
std::string copy_lib(const fs::path& p) {
  fs::create_directories(p.parent_path());
  fs::copy_file(marker_lib, p);
  return p.string();
}

// Takes the marker away; true when it was there, i.e. the library was loaded.
bool loaded(const fs::path& marker) { return fs::remove(marker); }

struct Fixture {
  TempDir d;
  fs::path marker = d.path / "loaded";
  std::string scenario = write(d.path / "s.yaml", scenario_text(marker_lib));
  Cli run(const std::string& args, const std::string& env = "") {
    return cli(args, marker, d.path, env);
  }
};

}  // namespace

TEST_CASE("trust: validate without consent refuses - naming plugins[0] and how to consent") {
  Fixture f;
  Cli r = f.run(fmt::format("validate '{}'", f.scenario));
  INFO(r.out);
  CHECK(r.status == 1);
  CHECK(contains(r.out, "s.yaml:2:11: plugins[0]: plug-in library '" + marker_lib +
                            "' is not loaded: loading a library runs its code"));
  CHECK(contains(r.out, "--allow-plugins"));
  CHECK(contains(r.out, "--plugin-dir " + fs::path(marker_lib).parent_path().string()));
  CHECK(contains(r.out, "COAGULUM_PLUGIN_DIRS"));
  CHECK(!loaded(f.marker));
  // A --set on the command line names data like the file does: no consent.
  r = f.run(fmt::format("validate '{}' --set 'plugins=[{}]'",
                        test::source_path("scenarios/two_particles.yaml"), marker_lib));
  CHECK(r.status == 1);
  CHECK(contains(r.out, "--set plugins: plugins[0]: plug-in library '" + marker_lib));
  CHECK(!loaded(f.marker));

  // In the process itself: refused, nothing registered, the constructor never ran.
  ::setenv("COAGULUM_TEST_LOAD_MARKER", f.marker.c_str(), 1);
  Registry::global().set_trust({});
  const std::size_t before = Registry::global().all().size();
  CHECK_THROWS_WITH_AS(load_scenario(f.scenario), doctest::Contains("is not loaded"), Error);
  CHECK_THROWS_WITH_AS(Registry::global().load_library(marker_lib),
                       doctest::Contains("is not loaded"), Error);
  CHECK(Registry::global().find("load_marker") == nullptr);
  CHECK(Registry::global().all().size() == before);
  CHECK(!loaded(f.marker));
  ::unsetenv("COAGULUM_TEST_LOAD_MARKER");
}

TEST_CASE("trust: analyze of a trajectory whose scenario names a library refuses without consent") {
  Fixture f;
  const std::string out = f.d.sub("out");
  Cli r = f.run(fmt::format("-q run '{}' --out '{}' --allow-plugins", f.scenario, out));
  INFO(r.out);
  REQUIRE(r.status == 0);
  CHECK(loaded(f.marker));
  const std::string traj = out + "/trajectory.h5";
  r = f.run(fmt::format("analyze '{}'", traj));
  CHECK(r.status == 1);
  CHECK(contains(r.out, traj + ":/parameters/scenario_yaml: the scenario is not valid"));
  CHECK(contains(r.out, "plugins[0]: plug-in library '" + marker_lib + "' is not loaded"));
  CHECK(!loaded(f.marker));
  r = f.run(fmt::format("analyze '{}' --allow-plugins", traj));
  CHECK(r.status == 0);
  CHECK(contains(r.out, "scenario: trust"));
  CHECK(loaded(f.marker));
}

TEST_CASE("trust: sweep --dry-run loads nothing without consent - and consent reaches the runs") {
  Fixture f;
  std::ifstream in(test::source_path("tests/scenarios/sweep_tiny.yaml"));
  std::string base((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  base += fmt::format("plugins: [{}]\n", marker_lib);
  const std::string scenario = write(f.d.path / "base.yaml", base);
  const std::string sweep =
      write(f.d.path / "sweep.yaml",
            fmt::format("sweep: trust\nscenario: {}\nset: {{ run.t_end: 4e-9 }}\nseeds: 2\n"
                        "points:\n  - list:\n      - {{ domain.G: 1e6 }}\n",
                        scenario));
  Cli r = f.run(fmt::format("sweep '{}' --dry-run", sweep));
  INFO(r.out);
  CHECK(r.status == 1);
  CHECK(contains(r.out, "plugins[0]: plug-in library '" + marker_lib + "' is not loaded"));
  CHECK(!loaded(f.marker));
  r = f.run(fmt::format("sweep '{}' --dry-run --allow-plugins", sweep));
  CHECK(r.status == 0);
  CHECK(contains(r.out, "1 runs/G=1000000/seed=3 --set run.t_end=4e-9"));
  CHECK(loaded(f.marker));

  const std::string lib_dir = fs::path(marker_lib).parent_path().string();
  r = f.run(
      fmt::format("-q sweep '{}' --out '{}' --plugin-dir '{}'", sweep, f.d.sub("serial"), lib_dir));
  CHECK(r.status == 0);
  CHECK(fs::exists(f.d.path / "serial/results.csv"));
  CHECK(loaded(f.marker));
  // Under mpirun every rank parses the same command line, so every rank has the consent.
  // (Open MPI's own allocations outlive MPI_Finalize: no leak check in a sanitizer build.)
  const std::string mpirun =
      "ASAN_OPTIONS=detect_leaks=0 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
      "mpirun -np 2 --oversubscribe "
      "--bind-to none";
  r = f.run(fmt::format("-q sweep '{}' --out '{}'", sweep, f.d.sub("mpi_refused")), mpirun);
  CHECK(r.status != 0);
  CHECK(contains(r.out, "is not loaded"));
  CHECK(!loaded(f.marker));
  r = f.run(
      fmt::format("-q sweep '{}' --out '{}' --plugin-dir '{}'", sweep, f.d.sub("mpi"), lib_dir),
      mpirun);
  CHECK(r.status == 0);
  CHECK(fs::exists(f.d.path / "mpi/results.csv"));
  CHECK(loaded(f.marker));
}

TEST_CASE("trust: a bare library name is not looked up through the system's library search") {
  Fixture f;
  const std::string scenario = write(f.d.path / "libm.yaml", scenario_text("libm.so.6"));
  fs::create_directories(f.d.path / "work");
  const Cli r =
      cli(fmt::format("validate '{}' --allow-plugins", scenario), f.marker, f.d.path / "work");
  INFO(r.out);
  CHECK(r.status == 1);
  CHECK(contains(r.out, fmt::format("plugins[0]: plug-in library 'libm.so.6' could not be loaded: "
                                    "no such file (looked for {}, {})",
                                    (f.d.path / "libm.so.6").string(),
                                    (f.d.path / "work/libm.so.6").string())));
  PluginTrust all;
  all.any = true;
  Registry::global().set_trust(all);
  CHECK_THROWS_WITH_AS(Registry::global().load_library("libm.so.6"),
                       "plug-in library 'libm.so.6' could not be loaded: no such file", Error);
}

TEST_CASE("trust: a relative name is found beside the scenario file - then in the working dir") {
  Fixture f;
  const fs::path work = f.d.path / "work";
  const std::string beside = copy_lib(f.d.path / "sub/lib/libload_marker.so");
  const std::string in_work = copy_lib(work / "lib/libload_marker.so");
  const std::string sub = write(f.d.path / "sub/s.yaml", scenario_text("lib/libload_marker.so"));
  const std::string other =
      write(f.d.path / "other/s.yaml", scenario_text("lib/libload_marker.so"));
  // The refusal names the file the name resolved to, without loading it.
  Cli r = cli(fmt::format("validate '{}'", sub), f.marker, work);
  INFO(r.out);
  CHECK(contains(r.out, "plug-in library '" + beside + "' is not loaded"));
  r = cli(fmt::format("validate '{}'", other), f.marker, work);
  CHECK(contains(r.out, "plug-in library '" + in_work + "' is not loaded"));
  CHECK(!loaded(f.marker));
  r = cli(fmt::format("validate '{}' --allow-plugins", sub), f.marker, work);
  CHECK(r.status == 0);
  CHECK(loaded(f.marker));
  r = cli(fmt::format("validate '{}' --allow-plugins", other), f.marker, f.d.path);
  CHECK(r.status == 1);
  CHECK(contains(r.out, fmt::format("no such file (looked for {}, {})",
                                    (f.d.path / "other/lib/libload_marker.so").string(),
                                    (f.d.path / "lib/libload_marker.so").string())));

  // The resolved scenario keeps the absolute path.
  PluginTrust all;
  all.any = true;
  Registry::global().set_trust(all);
  const Scenario sc = load_scenario(sub);
  REQUIRE(sc.plugin_libraries.size() == 1);
  CHECK(sc.plugin_libraries[0] == beside);
  CHECK(YAML::Load(sc.resolved_yaml)["plugins"][0].as<std::string>() == beside);
}

TEST_CASE("trust: consent by --allow-plugins - by --plugin-dir - by COAGULUM_PLUGIN_DIRS") {
  Fixture f;
  const fs::path trusted = f.d.path / "trusted", untrusted = f.d.path / "untrusted";
  const std::string lib = copy_lib(trusted / "libload_marker.so");
  const std::string scenario = write(f.d.path / "t.yaml", scenario_text(lib));
  fs::create_directories(untrusted);
  auto validate = [&](const std::string& consent, const std::string& env = "") {
    const Cli r = f.run(fmt::format("validate '{}' {}", scenario, consent), env);
    INFO(consent, " ", env, ": ", r.out);
    CHECK(r.status == (loaded(f.marker) ? 0 : 1));
    return r.status == 0;
  };
  CHECK(!validate(""));
  CHECK(validate("--allow-plugins"));
  CHECK(validate(fmt::format("--plugin-dir '{}'", trusted.string())));
  CHECK(validate(fmt::format("--plugin-dir '{}'", f.d.path.string())));  // below it
  CHECK(!validate(fmt::format("--plugin-dir '{}'", untrusted.string())));
  CHECK(validate(
      fmt::format("--plugin-dir '{}' --plugin-dir '{}'", untrusted.string(), trusted.string())));
  CHECK(validate(
      "", fmt::format("COAGULUM_PLUGIN_DIRS='{}:{}'", untrusted.string(), trusted.string())));
  CHECK(!validate("", fmt::format("COAGULUM_PLUGIN_DIRS='{}'", untrusted.string())));
  CHECK(f.run(fmt::format("plugins --load '{}'", lib)).status == 0);
  CHECK(loaded(f.marker));

  // Trust goes to where the library really lies, not to a link or an empty entry.
  fs::create_symlink(lib, untrusted / "link.so");
  const std::string via_link =
      write(f.d.path / "link.yaml", scenario_text((untrusted / "link.so").string()));
  Cli r = f.run(fmt::format("validate '{}' --plugin-dir '{}'", via_link, untrusted.string()));
  CHECK(r.status == 1);
  CHECK(contains(r.out, "plug-in library '" + lib + "' is not loaded"));
  CHECK(!loaded(f.marker));
  const std::string relative =
      write(f.d.path / "rel.yaml", scenario_text("trusted/libload_marker.so"));
  r = cli(fmt::format("validate '{}'", relative), f.marker, trusted, "COAGULUM_PLUGIN_DIRS=':'");
  CHECK(r.status == 1);
  CHECK(!loaded(f.marker));
}
