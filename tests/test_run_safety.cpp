// The output directory of a run: one run at a time in it, nothing of an
// earlier run replaced unless asked, a resume only of the run that wrote the
// files, a scenario name that cannot point elsewhere, particles that leave the
// domain and paths that cannot be used reported as errors.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>

#include "framework/api/error.hpp"
#include "framework/app/run.hpp"
#include "framework/config/scenario.hpp"
#include "framework/io/h5md.hpp"
#include "framework/io/summary.hpp"
#include "tests/run_support.hpp"
#include "tests/support.hpp"

using namespace coagulum;
namespace fs = std::filesystem;

namespace {

using test::kTiny;
using test::options;
using test::run_and_kill;
using test::TempDir;
using test::tiny;

doctest::Contains has(const std::string& s) { return doctest::Contains(s.c_str()); }

std::string tiny_text(bool hydration_wall = true) {
  std::string t = kTiny;
  if (!hydration_wall) {
    const auto at = t.find("  hydration_wall:");
    t.erase(at, t.find('\n', at) + 1 - at);
  }
  return t;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::pair<int, std::string> run_cli(const std::string& args, const std::string& prefix = "") {
  const std::string cmd = prefix + std::string(COAGULUM_EXE) + " " + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> p(::popen(cmd.c_str(), "r"), ::pclose);
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p.get())) out += buf.data();
  const int status = ::pclose(p.release());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// What f throws, from a child process without root's rights (so that
// permissions hold): {0, message} for an Error, {2, what} for any other
// exception, {3, ""} when nothing is thrown.
std::pair<int, std::string> unprivileged(const std::function<void()>& f) {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    ::close(fds[0]);
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(4);
    int code = 3;
    std::string what;
    try {
      f();
    } catch (const Error& e) {
      code = 0;
      what = e.what();
    } catch (const std::exception& e) {
      code = 2;
      what = e.what();
    }
    if (::write(fds[1], what.data(), what.size()) < 0) code = 5;
    ::_exit(code);
  }
  ::close(fds[1]);
  std::string what;
  std::array<char, 4096> buf{};
  for (ssize_t got; (got = ::read(fds[0], buf.data(), buf.size())) > 0;)
    what.append(buf.data(), static_cast<std::size_t>(got));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFEXITED(status));
  return {WEXITSTATUS(status), what};
}

void python(const std::string& code) {
  const std::string cmd = "/usr/bin/python3 -c \"" + code + "\"";
  REQUIRE(std::system(cmd.c_str()) == 0);
}

}  // namespace

TEST_CASE("a second run into a directory in use is refused - the first run's files untouched") {
  TempDir dir;
  const std::string out = dir.sub("out");
  int ready[2], go[2];
  REQUIRE(::pipe(ready) == 0);
  REQUIRE(::pipe(go) == 0);
  // Run A pauses after sample 1, before its first checkpoint.
  const pid_t a = ::fork();
  REQUIRE(a >= 0);
  if (a == 0) {
    RunOptions o = options(out);
    o.after_sample = [&](std::size_t k) {
      char c = 0;
      if (k == 1 && (::write(ready[1], "r", 1) != 1 || ::read(go[0], &c, 1) != 1)) ::_exit(6);
    };
    int code = 1;
    try {
      code = run_scenario(tiny(), o).complete ? 0 : 1;
    } catch (...) {
      code = 2;
    }
    ::_exit(code);
  }
  char c = 0;
  REQUIRE(::read(ready[0], &c, 1) == 1);
  const std::string before = read_text(out + "/trajectory.h5"), log = read_text(out + "/run.log");
  // HDF5's own file lock, which a user may well have turned off to read
  // trajectories while they are written, is not what keeps B out.
  ::setenv("HDF5_USE_FILE_LOCKING", "FALSE", 1);
  CHECK_THROWS_WITH_AS(run_scenario(tiny({"seed=4"}), options(out)),
                       has(fmt::format("the output directory {} is in use by another "
                                       "run of process {}",
                                       out, a)),
                       Error);
  // Even a run told to overwrite, or to resume, stays out.
  CHECK_THROWS_WITH_AS(run_scenario(tiny(), options(out, false, true)),
                       has("is in use by another run"), Error);
  ::unsetenv("HDF5_USE_FILE_LOCKING");
  CHECK(read_text(out + "/trajectory.h5") == before);
  CHECK(read_text(out + "/run.log") == log);
  CHECK_FALSE(fs::exists(out + "/checkpoint.h5"));
  {
    const auto [code, text] = run_cli("run -q --out " + out + " --overwrite");
    INFO(text);
    CHECK(code == 1);
    CHECK(text.find("is in use by another run") != std::string::npos);
  }
  REQUIRE(::write(go[1], "g", 1) == 1);
  int status = 0;
  ::waitpid(a, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  {
    TrajectoryReader r(out + "/trajectory.h5");
    CHECK(r.samples() == 16);
    CHECK(r.frames() == 16);
    CHECK(YAML::Load(r.scenario_yaml())["seed"].as<int>() == 3);
  }
  CHECK(YAML::LoadFile(out + "/summary.yaml")["complete"]["value"].as<bool>());
  // Once A is done, the directory is free again.
  CHECK(run_scenario(tiny(), options(out, false, true)).complete);
}

TEST_CASE("a lock held on the directory refuses a run before it touches anything") {
  TempDir dir;
  const std::string out = dir.sub("out");
  run_and_kill(tiny(), options(out), 9);
  const std::string traj = read_text(out + "/trajectory.h5"),
                    ckpt = read_text(out + "/checkpoint.h5");
  const int fd = ::open((out + "/.lock").c_str(), O_RDWR | O_CREAT, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);
  CHECK_THROWS_WITH_AS(run_scenario(tiny(), options(out, true)), has("is in use by another run"),
                       Error);
  CHECK_THROWS_WITH_AS(run_scenario(tiny(), options(out, false, true)),
                       has("is in use by another run"), Error);
  CHECK(read_text(out + "/trajectory.h5") == traj);
  CHECK(read_text(out + "/checkpoint.h5") == ckpt);
  ::close(fd);
  CHECK(run_scenario(tiny(), options(out, true)).complete);
}

TEST_CASE("a scenario name must be one path component") {
  const std::string rest = tiny_text().substr(tiny_text().find('\n') + 1);
  auto named = [&](const std::string& yaml_name) {
    return parse_scenario("scenario: " + yaml_name + "\n" + rest, "<named>");
  };
  const std::pair<const char*, const char*> bad[] = {
      {"\"../../x\"", "the name contains '/'"},
      {"/abs/dir", "the name contains '/'"},
      {"a/b", "the name contains '/'"},
      {"\"..\"", "'..' is not a name"},
      {"\".\"", "'.' is not a name"},
      {"\"\"", "the name is empty"},
      {"\"x\\nn_p: {value: 0}\"", "the name contains the control character 0x0a"},
      {"\"tab\\there\"", "the name contains the control character 0x09"},
  };
  for (const auto& [name, why] : bad) {
    INFO(std::string(name));
    CHECK_THROWS_WITH_AS(named(name), has(fmt::format("scenario: {}", why)), Error);
    CHECK_THROWS_WITH_AS(named(name), has("one path component"), Error);
  }
  CHECK_THROWS_WITH_AS(named(std::string(256, 'a')),
                       has("scenario: the name is 256 bytes long, at most 255"), Error);
  CHECK(named(std::string(255, 'a')).name == std::string(255, 'a'));
  CHECK(named("quick.start-2 (G=1e6)").name == "quick.start-2 (G=1e6)");
}

TEST_CASE("the program: a scenario name cannot send the output outside out/") {
  TempDir dir;
  fs::create_directories(dir.path / "work" / "here");
  const std::string file = dir.sub("escape.yaml");
  const std::string rest = tiny_text().substr(tiny_text().find('\n') + 1);
  std::ofstream(file) << "scenario: ../../x\n" << rest;
  // From a working directory of its own, where out/../../x is dir/work/x.
  const auto [code, text] =
      run_cli("run -q " + file + " --set run.t_end=2e-9", "cd " + dir.sub("work/here") + " && ");
  INFO(text);
  CHECK(code == 1);
  CHECK(text.find("scenario: the name contains '/'") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.path / "work" / "x"));
  CHECK_FALSE(fs::exists(dir.path / "work" / "here" / "out"));
}

TEST_CASE("summary.yaml carries the scenario name only as a YAML value") {
  TempDir dir;
  run_scenario(tiny(), options(dir.sub("a")));
  const std::string text = read_text(dir.sub("a/summary.yaml"));
  std::size_t comments = 0;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = text.find('\n', at);
    const std::string line = text.substr(at, end - at);
    if (line.rfind("#", 0) == 0) {
      ++comments;
      CHECK(line.find("tiny_shear") == std::string::npos);
    }
    at = end == std::string::npos ? text.size() : end + 1;
  }
  CHECK(comments == 1);
  CHECK(YAML::Load(text)["scenario"]["value"].as<std::string>() == "tiny_shear");
}

TEST_CASE("--resume refuses a trajectory of another run") {
  TempDir dir;
  run_and_kill(tiny(), options(dir.sub("a")), 9);
  run_and_kill(tiny({"seed=4"}), options(dir.sub("b")), 9);
  fs::copy_file(dir.sub("b/trajectory.h5"), dir.sub("a/trajectory.h5"),
                fs::copy_options::overwrite_existing);
  const std::string foreign = read_text(dir.sub("a/trajectory.h5"));
  CHECK_THROWS_WITH_AS(run_scenario(tiny(), options(dir.sub("a"), true)),
                       has("are not of the same run (run id "), Error);
  CHECK(read_text(dir.sub("a/trajectory.h5")) == foreign);
  {
    TrajectoryReader r(dir.sub("a/trajectory.h5"));
    CHECK(YAML::Load(r.scenario_yaml())["seed"].as<int>() == 4);
    CHECK(r.run_id().size() == 32);
    CHECK(r.run_id() != read_checkpoint(dir.sub("a/checkpoint.h5")).run_id);
  }
  // Files of an earlier version (checkpoint format 1) carry no run id: they resume when their
  // scenarios agree, and are refused, naming the key, when they do not.
  auto strip = [&](const std::string& d) {
    // A killed run leaves its trajectory marked as open for writing.
    REQUIRE(std::system(("h5clear -s " + d + "/trajectory.h5").c_str()) == 0);
    python("import h5py; f = h5py.File('" + d +
           "/trajectory.h5', 'r+'); "
           "del f['parameters'].attrs['run_id']; f.close(); "
           "g = h5py.File('" +
           d +
           "/checkpoint.h5', 'r+'); del g.attrs['run_id']; del g.attrs['checksum']; "
           "g.attrs.modify('format_version', 1); g.close()");
  };
  run_and_kill(tiny(), options(dir.sub("old")), 9);
  run_and_kill(tiny(), options(dir.sub("old_mixed")), 9);
  run_and_kill(tiny({"seed=4"}), options(dir.sub("old_b")), 9);
  strip(dir.sub("old"));
  strip(dir.sub("old_mixed"));
  strip(dir.sub("old_b"));
  fs::copy_file(dir.sub("old_b/trajectory.h5"), dir.sub("old_mixed/trajectory.h5"),
                fs::copy_options::overwrite_existing);
  CHECK_THROWS_WITH_AS(run_scenario(tiny(), options(dir.sub("old_mixed"), true)),
                       has("differs from the one in " + dir.sub("old_mixed/checkpoint.h5") +
                           ", at seed = 4 (checkpoint: 3)"),
                       Error);
  CHECK(run_scenario(tiny(), options(dir.sub("old"), true)).complete);
  // An id on one side only is a mismatch too.
  run_and_kill(tiny(), options(dir.sub("half")), 9);
  fs::copy_file(dir.sub("old_b/trajectory.h5"), dir.sub("half/trajectory.h5"),
                fs::copy_options::overwrite_existing);
  CHECK_THROWS_WITH_AS(run_scenario(tiny(), options(dir.sub("half"), true)),
                       has("(run id none and "), Error);
}

TEST_CASE("a fresh run does not replace an earlier run's results unless told to") {
  TempDir dir;
  const std::string a = dir.sub("a");
  run_scenario(tiny(), options(a));
  const std::string traj = read_text(a + "/trajectory.h5"),
                    summary = read_text(a + "/summary.yaml");
  CHECK_THROWS_WITH_AS(
      run_scenario(tiny({"seed=4"}), options(a)),
      has(a + " holds the results of an earlier run (trajectory.h5, checkpoint.h5, "
              "summary.yaml): --overwrite replaces them"),
      Error);
  CHECK(read_text(a + "/trajectory.h5") == traj);
  CHECK(read_text(a + "/summary.yaml") == summary);
  const std::string id_a = TrajectoryReader(a + "/trajectory.h5").run_id();
  CHECK(run_scenario(tiny({"seed=4"}), options(a, false, true)).complete);
  const std::string id_b = TrajectoryReader(a + "/trajectory.h5").run_id();
  CHECK(id_b != id_a);
  CHECK(read_checkpoint(a + "/checkpoint.h5").run_id == id_b);
  // A trajectory alone (a run killed before its first checkpoint) counts too.
  const std::string b = dir.sub("b");
  run_and_kill(tiny(), options(b), 1);
  REQUIRE_FALSE(fs::exists(b + "/checkpoint.h5"));
  CHECK_THROWS_WITH_AS(run_scenario(tiny(), options(b)),
                       has("holds the results of an earlier run (trajectory.h5)"), Error);
  CHECK_THROWS_WITH_AS(run_scenario(tiny(), options(b, true, true)),
                       has("--resume and --overwrite exclude each other"), Error);
  {
    const auto [code, out] = run_cli("run -q --out " + a);
    INFO(out);
    CHECK(code == 1);
    CHECK(out.find("--overwrite replaces them") != std::string::npos);
  }
  {
    const auto [code, out] = run_cli("run -q --out " + a + " --overwrite");
    INFO(out);
    CHECK(code == 0);
    CHECK(out.find("scenario: two_particles") != std::string::npos);
  }
}

TEST_CASE("an unfinished run whose checkpoint cannot be read is neither restarted nor resumed") {
  TempDir dir;
  const std::string a = dir.sub("a");
  run_and_kill(tiny(), options(a), 9);
  std::ofstream(a + "/checkpoint.h5", std::ios::trunc) << "not an HDF5 file";
  const std::string traj = read_text(a + "/trajectory.h5");
  CHECK_THROWS_WITH_AS(
      run_scenario(tiny(), options(a)),
      has(a + " holds a run whose checkpoint cannot be read: " + a + "/checkpoint.h5: "), Error);
  CHECK_THROWS_WITH_AS(run_scenario(tiny(), options(a)), has("--overwrite to start afresh"), Error);
  CHECK_THROWS_WITH_AS(run_scenario(tiny(), options(a, true)),
                       has("--resume: the checkpoint cannot be read: " + a + "/checkpoint.h5: "),
                       Error);
  CHECK(read_text(a + "/trajectory.h5") == traj);
  CHECK(run_scenario(tiny(), options(a, false, true)).complete);
}

TEST_CASE("particles that leave the walled cell stop the run - it is never reported complete") {
  // Without hydration_wall nothing keeps the centres off the walls: at
  // G = 2e6 s^-1 the first one crosses the moving wall near t = 1 us.
  TempDir dir;
  const std::vector<std::string> sets = {"domain.G=2e6", "run.t_end=1.2e-6", "run.sample_dt=1e-7",
                                         "run.checkpoint_every=4"};
  const Scenario open_walls = parse_scenario(tiny_text(false), "<no wall>", sets);
  std::string what;
  try {
    run_scenario(open_walls, options(dir.sub("open")));
  } catch (const Error& e) {
    what = e.what();
  }
  INFO(what);
  CHECK(what.find("the run stops before sample ") != std::string::npos);
  CHECK(what.find(" left the domain by t = ") != std::string::npos);
  CHECK(what.find("its centre (x, y) = (") != std::string::npos);
  CHECK(what.find("beyond the wall at y = ") != std::string::npos);
  CHECK(what.find("`hydration_wall`") != std::string::npos);
  CHECK(what.find(dir.sub("open/trajectory.h5") + " keeps samples 0..") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.sub("open/summary.yaml")));
  {
    // The trajectory holds only samples with every centre inside.
    TrajectoryReader r(dir.sub("open/trajectory.h5"));
    REQUIRE(r.frames() > 0);
    CHECK(r.frames() < 13);
    Eigen::ArrayXd x, y;
    r.positions(r.frames() - 1, x, y);
    CHECK((y >= 0).all());
    CHECK((y <= 0.75e-6).all());
  }
  // With the wall interaction the same run stays inside and completes.
  CHECK(run_scenario(parse_scenario(tiny_text(true), "<wall>", sets), options(dir.sub("walled")))
            .complete);
}

TEST_CASE("--resume refuses a checkpoint whose state no run can be in") {
  TempDir dir;
  const std::string a = dir.sub("a");
  run_and_kill(tiny(), options(a), 9);
  const Checkpoint good = read_checkpoint(a + "/checkpoint.h5");
  auto resume_with = [&](const std::function<void(State&)>& damage) {
    Checkpoint c = good;
    damage(c.state);
    write_checkpoint(a + "/checkpoint.h5", c);
    return [&] { run_scenario(tiny(), options(a, true)); };
  };
  CHECK_THROWS_WITH_AS(resume_with([](State& s) { s.y[5] = -2e-8; })(),
                       has("holds a state no run can be in: particle 5 at (x, y) = "), Error);
  CHECK_THROWS_WITH_AS(resume_with([](State& s) { s.y[5] = -2e-8; })(),
                       has("is outside the domain"), Error);
  CHECK_THROWS_WITH_AS(resume_with([](State& s) { s.vx[7] = NAN; })(),
                       has("particle 7 has a value that is not finite"), Error);
  CHECK_THROWS_WITH_AS(resume_with([](State& s) {
                         s.x[3] = s.x[11] + 1.5e-6 + 1e-9;  // another periodic image
                         s.y[3] = s.y[11] + 2e-8;
                       })(),
                       has("particles 3 and 11 are "), Error);
  CHECK_THROWS_WITH_AS(resume_with([](State& s) { s.t = 4e-8; })(), has("beyond run.t_end"), Error);
  write_checkpoint(a + "/checkpoint.h5", good);
  CHECK(run_scenario(tiny(), options(a, true)).complete);
}

TEST_CASE("output directory paths that cannot be used are errors naming the path") {
  TempDir dir;
  const fs::path loop = dir.path / "loop";
  fs::create_directory_symlink(loop, loop);
  for (const bool resume : {false, true}) {
    INFO(resume);
    CHECK_THROWS_WITH_AS(run_scenario(tiny(), options(loop.string(), resume)), has(loop.string()),
                         Error);
    CHECK_THROWS_WITH_AS(run_scenario(tiny(), options(loop.string(), resume)),
                         has("Too many levels of symbolic links"), Error);
  }
  {
    const auto [code, out] = run_cli("run -q --resume --out " + loop.string());
    INFO(out);
    CHECK(code == 1);
    CHECK(out.find("Too many levels of symbolic links") != std::string::npos);
  }
  // A directory one may not enter above the output directory.
  const fs::path closed = dir.path / "closed";
  fs::create_directories(closed / "inner");
  fs::permissions(closed, fs::perms::none);
  for (const bool resume : {false, true}) {
    INFO(resume);
    const auto [code, what] =
        unprivileged([&] { run_scenario(tiny(), options((closed / "inner").string(), resume)); });
    INFO(what);
    CHECK(code == 0);
    CHECK(what.find((closed / "inner").string()) != std::string::npos);
    CHECK(what.find("Permission denied") != std::string::npos);
  }
  fs::permissions(closed, fs::perms::owner_all);
}

TEST_CASE("a run is complete only when it reaches run.t_end") {
  TempDir dir;
  // A t_end off the sample grid (sample_dt = 2 ns) ends with a sample at t_end.
  const RunResult r = run_scenario(tiny({"run.t_end=5e-9"}), options(dir.sub("short")));
  CHECK(r.complete);
  CHECK(std::get<double>(find_entry(r.summary, "t_reached")->value) == 5e-9);
  CHECK(std::get<std::int64_t>(find_entry(r.summary, "samples")->value) == 4);
  // A finished run resumed with an earlier t_end on the same sample count
  // has gone past it: refused, not reported complete.
  run_scenario(tiny(), options(dir.sub("done")));
  const std::string summary = read_text(dir.sub("done/summary.yaml"));
  CHECK_THROWS_WITH_AS(run_scenario(tiny({"run.t_end=2.9e-8"}), options(dir.sub("done"), true)),
                       has("beyond run.t_end = 2.9e-08 s"), Error);
  CHECK(read_text(dir.sub("done/summary.yaml")) == summary);
}
