// The run loop: a run is reproducible, a killed run resumed from its checkpoint
// ends exactly where the uninterrupted one does (bit for bit with the
// fixed-step verlet), and output that cannot be written stops the run with a
// clear message while what was written stays readable.
#include <doctest/doctest.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "framework/api/error.hpp"
#include "framework/app/analyze.hpp"
#include "framework/app/run.hpp"
#include "framework/config/scenario.hpp"
#include "framework/io/h5md.hpp"
#include "framework/io/summary.hpp"
#include "tests/run_support.hpp"
#include "tests/support.hpp"

using namespace coagulum;
namespace fs = std::filesystem;

namespace {

using test::options;
using test::run_and_kill;
using test::TempDir;
using test::tiny;

// Every series of two trajectories, bit for bit.
void check_same_trajectory(const std::string& a_path, const std::string& b_path) {
  TrajectoryReader a(a_path), b(b_path);
  REQUIRE(a.frames() == b.frames());
  REQUIRE(a.samples() == b.samples());
  CHECK(a.scenario_yaml() == b.scenario_yaml());
  CHECK(a.frame_steps() == b.frame_steps());
  CHECK(a.frame_times() == b.frame_times());
  CHECK(a.observable_steps() == b.observable_steps());
  for (const char* o : {"n_p", "n_p2", "n_aggregates", "largest_aggregate"})
    CHECK(a.observable(o) == b.observable(o));
  Eigen::ArrayXd ax, ay, bx, by;
  std::size_t differing = 0;
  for (std::size_t k = 0; k < a.frames(); ++k) {
    a.positions(k, ax, ay);
    b.positions(k, bx, by);
    differing += (ax != bx).count() + (ay != by).count();
    a.velocities(k, ax, ay);
    b.velocities(k, bx, by);
    differing += (ax != bx).count() + (ay != by).count();
    differing += a.aggregates(k) != b.aggregates(k);
  }
  CHECK(differing == 0);
}

// Equal in every entry but the timings.
void check_same_summary(const Summary& a, const Summary& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    INFO(a[k].key);
    CHECK(a[k].key == b[k].key);
    if (a[k].key == "wall_time" || a[k].key == "output_time" || a[k].key == "sim_rate" ||
        a[k].key == "steps_per_s")
      continue;
    CHECK(a[k].value == b[k].value);
  }
}

void check_same_final_state(const std::string& a_dir, const std::string& b_dir) {
  const Checkpoint a = read_checkpoint(a_dir + "/checkpoint.h5");
  const Checkpoint b = read_checkpoint(b_dir + "/checkpoint.h5");
  CHECK(a.samples == b.samples);
  CHECK(a.steps == b.steps);
  CHECK(a.rhs_evaluations == b.rhs_evaluations);
  CHECK(a.state.t == b.state.t);
  CHECK((a.state.x == b.state.x).all());
  CHECK((a.state.y == b.state.y).all());
  CHECK((a.state.vx == b.state.vx).all());
  CHECK((a.state.vy == b.state.vy).all());
  CHECK((a.state.omega == b.state.omega).all());
  CHECK(a.history == b.history);
  CHECK(a.integrator_state == b.integrator_state);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs the program; returns its exit status and stdout.
std::pair<int, std::string> run_cli(const std::string& args) {
  const std::string cmd = std::string(COAGULUM_EXE) + " " + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> p(::popen(cmd.c_str(), "r"), ::pclose);
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p.get())) out += buf.data();
  const int status = ::pclose(p.release());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace

TEST_CASE("the same scenario and seed give the same run - bit for bit") {
  TempDir dir;
  const Scenario sc = tiny();
  const RunResult a = run_scenario(sc, options(dir.sub("a")));
  const RunResult b = run_scenario(sc, options(dir.sub("b")));
  CHECK(a.complete);
  check_same_trajectory(dir.sub("a/trajectory.h5"), dir.sub("b/trajectory.h5"));
  check_same_summary(a.summary, b.summary);
  check_same_final_state(dir.sub("a"), dir.sub("b"));
  REQUIRE(find_entry(a.summary, "samples"));
  CHECK(std::get<std::int64_t>(find_entry(a.summary, "samples")->value) == 16);
  CHECK(std::get<std::int64_t>(find_entry(a.summary, "steps")->value) == 300);
  CHECK(std::get<bool>(find_entry(a.summary, "kinetics_applicable")->value));
  CHECK(find_entry(a.summary, "k11"));
  CHECK(find_entry(a.summary, "t_c_reached"));
  // What the run wrote besides the trajectory.
  CHECK(fs::exists(dir.sub("a/run.log")));
  CHECK(read_text(dir.sub("a/run.log")).find("tiny_shear: 57 particles") != std::string::npos);
  const YAML::Node s = YAML::LoadFile(dir.sub("a/summary.yaml"));
  CHECK(s["k11"]["unit"].as<std::string>() == "m^3 s^-1");
  CHECK(s["N"]["value"].as<int>() == 57);
  CHECK(s["steps"]["value"].as<int>() == 300);
  // A different seed gives a different run.
  const RunResult c = run_scenario(tiny({"seed=4"}), options(dir.sub("c")));
  TrajectoryReader ra(dir.sub("a/trajectory.h5")), rc(dir.sub("c/trajectory.h5"));
  Eigen::ArrayXd ax, ay, cx, cy;
  ra.positions(0, ax, ay);
  rc.positions(0, cx, cy);
  CHECK((ax != cx).any());
}

TEST_CASE("a killed run resumed from its checkpoint ends bit for bit where the whole run does") {
  TempDir dir;
  const Scenario sc = tiny();
  const RunResult whole = run_scenario(sc, options(dir.sub("whole")));

  // Killed after sample 9: the last checkpoint holds samples 0..7, the
  // trajectory two samples more, which the resumed run cuts off and redoes.
  run_and_kill(sc, options(dir.sub("cut")), 9);
  {
    const Checkpoint c = read_checkpoint(dir.sub("cut/checkpoint.h5"));
    CHECK(c.samples == 8);
    CHECK_FALSE(c.contacts.empty());  // contact history is part of what is restored
    CHECK_FALSE(c.history.empty());
    TrajectoryReader r(dir.sub("cut/trajectory.h5"));
    CHECK(r.samples() == 10);
  }
  CHECK_FALSE(fs::exists(dir.sub("cut/summary.yaml")));
  const RunResult resumed = run_scenario(sc, options(dir.sub("cut"), true));
  CHECK(resumed.complete);
  check_same_trajectory(dir.sub("whole/trajectory.h5"), dir.sub("cut/trajectory.h5"));
  check_same_summary(whole.summary, resumed.summary);
  check_same_final_state(dir.sub("whole"), dir.sub("cut"));
  CHECK(read_text(dir.sub("cut/run.log")).find("resuming at t = ") != std::string::npos);

  // Killed twice, once before the first checkpoint is replaced.
  run_and_kill(sc, options(dir.sub("twice")), 5);
  run_and_kill(sc, options(dir.sub("twice"), true), 13);
  run_scenario(sc, options(dir.sub("twice"), true));
  check_same_trajectory(dir.sub("whole/trajectory.h5"), dir.sub("twice/trajectory.h5"));
  check_same_final_state(dir.sub("whole"), dir.sub("twice"));
}

TEST_CASE("a finished run resumed with a later t_end continues as one longer run") {
  TempDir dir;
  const auto longer = std::vector<std::string>{"run.t_end=4e-8"};
  run_scenario(tiny(longer), options(dir.sub("long")));
  run_scenario(tiny(), options(dir.sub("ext")));
  const RunResult r = run_scenario(tiny(longer), options(dir.sub("ext"), true));
  CHECK(std::get<std::int64_t>(find_entry(r.summary, "samples")->value) == 21);
  check_same_trajectory(dir.sub("long/trajectory.h5"), dir.sub("ext/trajectory.h5"));
  check_same_final_state(dir.sub("long"), dir.sub("ext"));
}

TEST_CASE("--resume refuses a changed scenario and a missing checkpoint") {
  TempDir dir;
  run_and_kill(tiny(), options(dir.sub("a")), 9);
  CHECK_THROWS_WITH_AS(run_scenario(tiny({"domain.G=2e6"}), options(dir.sub("a"), true)),
                       doctest::Contains("domain.G"), Error);
  CHECK_THROWS_WITH_AS(run_scenario(tiny(), options(dir.sub("none"), true)),
                       doctest::Contains("no checkpoint"), Error);
  // A fresh run would throw the unfinished one away: refused too.
  CHECK_THROWS_WITH_AS(run_scenario(tiny(), options(dir.sub("a"))),
                       doctest::Contains("holds an unfinished run"), Error);
  // The refused attempts left the run resumable; once finished, a fresh run
  // replaces it when told to.
  CHECK(run_scenario(tiny(), options(dir.sub("a"), true)).complete);
  RunOptions replace = options(dir.sub("a"));
  replace.overwrite = true;
  CHECK(run_scenario(tiny(), replace).complete);
}

TEST_CASE("an output directory that cannot be written stops the run before it starts") {
  TempDir dir;
  const std::string blocker = dir.sub("a_file");
  std::ofstream(blocker) << "not a directory";
  CHECK_THROWS_WITH_AS(run_scenario(tiny(), options(blocker + "/out")),
                       doctest::Contains("cannot create the output directory"), Error);
  CHECK_THROWS_WITH_AS(run_scenario(tiny(), options(blocker)),
                       doctest::Contains("exists and is not a directory"), Error);
  if (::geteuid() != 0) {  // root writes anywhere
    const fs::path ro = dir.path / "read_only";
    fs::create_directory(ro);
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
    CHECK_THROWS_WITH_AS(run_scenario(tiny(), options(ro.string())),
                         doctest::Contains("cannot write to the output directory"), Error);
    fs::permissions(ro, fs::perms::owner_all);
  }
}

TEST_CASE("a disk that fills up stops the run - and the trajectory stays readable and resumable") {
  // A sample every step (300 samples); the child may write files of at most
  // 1 MiB (RLIMIT_FSIZE), which fails the trajectory part way, as a full disk
  // would.
  TempDir dir;
  const Scenario sc = tiny({"run.sample_dt=1e-10", "run.checkpoint_every=50"});
  run_scenario(sc, options(dir.sub("whole")));
  const std::string message = dir.sub("message.txt");
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    rlimit lim{1024 * 1024, 1024 * 1024};
    if (::setrlimit(RLIMIT_FSIZE, &lim) != 0) ::_exit(4);
    int code = 1;
    std::string what;
    try {
      run_scenario(sc, options(dir.sub("full")));
    } catch (const Error& e) {
      what = e.what();
      code = 0;
    }
    std::ofstream(message) << what;
    ::_exit(code);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);  // the run stopped with an Error
  const std::string what = read_text(message);
  INFO(what);
  CHECK(what.find("the run stops") != std::string::npos);
  CHECK(what.find("File too large") != std::string::npos);
  CHECK(what.find("stays readable") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.sub("full/summary.yaml")));
  {
    TrajectoryReader r(dir.sub("full/trajectory.h5"));
    CHECK(r.samples() >= 50);
    CHECK(r.samples() < 301);
    TrajectoryReader w(dir.sub("whole/trajectory.h5"));
    Eigen::ArrayXd ax, ay, bx, by;
    for (std::size_t k = 0; k < r.frames(); k += 7) {
      r.positions(k, ax, ay);
      w.positions(k, bx, by);
      CHECK((ax == bx).all());
    }
  }
  // With room again, the run continues from its last checkpoint to the end.
  run_scenario(sc, options(dir.sub("full"), true));
  check_same_trajectory(dir.sub("whole/trajectory.h5"), dir.sub("full/trajectory.h5"));
}

TEST_CASE("the program: run with the built-in scenario - analyze a saved trajectory") {
  TempDir dir;
  {
    const auto [code, out] = run_cli("run -q --out " + dir.sub("pair"));
    INFO(out);
    CHECK(code == 0);
    CHECK(out.find("scenario: two_particles") != std::string::npos);
    CHECK(out.find("bonded: ") != std::string::npos);
    CHECK(out.find("final_gap: ") != std::string::npos);
    CHECK(out.find("kinetics_applicable: false") != std::string::npos);
    CHECK(out.find("\nk11:") == std::string::npos);  // no kinetics for a free pair
    CHECK(out.find("\nt_c:") == std::string::npos);
    CHECK(fs::exists(dir.sub("pair/summary.yaml")));
  }
  {
    const auto [code, out] = run_cli("analyze " + dir.sub("pair/trajectory.h5"));
    INFO(out);
    CHECK(code == 0);
    CHECK(out.find("frames: 101") != std::string::npos);
  }
  run_scenario(tiny(), options(dir.sub("tiny")));
  {
    const auto [code, out] =
        run_cli("analyze " + dir.sub("tiny/trajectory.h5") + " --bond-threshold 5e-9");
    INFO(out);
    CHECK(code == 0);
    CHECK(out.find("h_bond: 5e-09 m") != std::string::npos);
    CHECK(out.find("k11: ") != std::string::npos);
    CHECK(out.find("t_c_reached: ") != std::string::npos);
  }
  {
    // The default analysis of the saved trajectory is the run's own.
    const Summary a = analyze_trajectory(dir.sub("tiny/trajectory.h5"));
    const YAML::Node s = YAML::LoadFile(dir.sub("tiny/summary.yaml"));
    for (const char* key : {"n_p", "n_p2", "largest_aggregate"})
      CHECK(std::get<std::int64_t>(find_entry(a, key)->value) == s[key]["value"].as<long long>());
    CHECK(std::get<double>(find_entry(a, "r11_max")->value) == s["r11_max"]["value"].as<double>());
  }
  {
    const auto [code, out] = run_cli("run --resume --out " + dir.sub("nothing"));
    INFO(out);
    CHECK(code == 1);
    CHECK(out.find("no checkpoint") != std::string::npos);
  }
  {
    const auto [code, out] = run_cli("analyze " + dir.sub("absent.h5"));
    CHECK(code == 1);
    CHECK(out.find("no such file") != std::string::npos);
  }
}
