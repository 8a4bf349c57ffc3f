// `coagulum sweep`: the plan a sweep file expands to, its validation, the
// per-point statistics of results.csv, and the program end to end: a serial
// sweep and the same sweep under `mpirun -np 2` give the same results.csv, a
// sweep killed midway and launched again finishes without redoing what was
// finished, and a failing run is recorded while the rest complete.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "framework/api/error.hpp"
#include "framework/app/sweep.hpp"
#include "tests/support.hpp"

using namespace coagulum;
namespace fs = std::filesystem;
using test::TempDir;

namespace {

std::string tiny_scenario() { return test::source_path("tests/scenarios/sweep_tiny.yaml"); }

// A sweep of the tiny scenario: 2 x 2 grid + a list of 2 (one of which does
// not validate), 2 seeds: 12 runs of 400 steps.
std::string tiny_sweep(const std::string& t_end = "4e-8") {
  return fmt::format(R"(sweep: tiny
scenario: {}
set: {{ run.t_end: {} }}
seeds: 2
points:
  - grid:
      domain.phi: [0.3, 0.4]
      domain.G: [5e5, 1e6]
  - list:
      - {{ interactions.edl.psi0: -0.02 }}
      - {{ integrator.dt: -1 }}
)",
                     tiny_scenario(), t_end);
}

std::string write(const TempDir& d, const std::string& name, const std::string& text) {
  const std::string p = d.sub(name);
  std::ofstream(p) << text;
  return p;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs a shell command; its exit status and what it printed (stdout and stderr).
std::pair<int, std::string> shell(const std::string& cmd) {
  std::unique_ptr<FILE, int (*)(FILE*)> p(::popen((cmd + " 2>&1").c_str(), "r"), ::pclose);
  REQUIRE(p);
  std::string out;
  char buf[4096];
  while (const std::size_t n = std::fread(buf, 1, sizeof buf, p.get())) out.append(buf, n);
  const int status = ::pclose(p.release());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::string exe() { return fmt::format("'{}'", COAGULUM_EXE); }

// One thread per process, so that every run is bit for bit the same whoever runs it.
const char* kEnv = "OMP_NUM_THREADS=1";

std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> f(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        f.back() += '"', ++i;
      else if (c == '"')
        quoted = false;
      else
        f.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      f.emplace_back();
    } else {
      f.back() += c;
    }
  }
  return f;
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t col(const std::string& name) const {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return k;
    FAIL("no column " << name);
    return 0;
  }
  const std::vector<std::string>& row(const std::string& kind, const std::string& point,
                                      const std::string& seed) const {
    for (const auto& r : rows)
      if (r[0] == kind && r[1] == point && r[2] == seed) return r;
    FAIL("no row " << kind << " " << point << " " << seed);
    return rows.front();
  }
};

Csv read_csv(const fs::path& p) {
  Csv c;
  std::ifstream in(p);
  REQUIRE(in);
  std::string line;
  std::getline(in, line);
  c.header = csv_fields(line);
  while (std::getline(in, line)) {
    c.rows.push_back(csv_fields(line));
    REQUIRE(c.rows.back().size() == c.header.size());
  }
  return c;
}

// The file without its wall_time column.
std::vector<std::vector<std::string>> without_wall_time(const Csv& c) {
  const std::size_t w = c.col("wall_time");
  std::vector<std::vector<std::string>> out;
  auto strip = [&](std::vector<std::string> r) {
    r.erase(r.begin() + static_cast<std::ptrdiff_t>(w));
    return r;
  };
  out.push_back(strip(c.header));
  for (const auto& r : c.rows) out.push_back(strip(r));
  return out;
}

std::size_t count_status(const Csv& c, const std::string& status) {
  std::size_t n = 0;
  for (const auto& r : c.rows) n += r[0] == "run" && r[c.col("status")] == status;
  return n;
}

}  // namespace

TEST_CASE("a sweep file expands to points x seeds in file order with stable directories") {
  const SweepPlan p = parse_sweep(tiny_sweep(), tiny_scenario() + ".sweep");
  CHECK(p.name == "tiny");
  REQUIRE(p.points.size() == 6);
  REQUIRE(p.runs.size() == 12);
  CHECK(p.keys == std::vector<std::string>{"domain.phi", "domain.G", "interactions.edl.psi0",
                                           "integrator.dt"});
  // The base values, normalised: 0.40 -> 0.4, 1.0e6 -> 1000000.
  CHECK(p.base_values == std::vector<std::string>{"0.4", "1000000", "-0.01", "1e-10"});
  CHECK(p.points[0].name == "phi=0.3_G=500000");
  CHECK(p.points[1].name == "phi=0.3_G=1000000");
  CHECK(p.points[3].name == "phi=0.4_G=1000000");
  CHECK(p.points[4].name == "psi0=-0.02");
  // Seeds: the base scenario's seed (3) and the next.
  CHECK(p.runs[0].seed == 3);
  CHECK(p.runs[1].seed == 4);
  CHECK(p.runs[0].dir == "runs/phi=0.3_G=500000/seed=3");
  CHECK(p.sets(1) ==
        std::vector<std::string>{"run.t_end=4e-8", "domain.phi=0.3", "domain.G=5e5", "seed=4"});
  // A key a point does not set takes the base's value.
  CHECK(p.value(8, 0) == "0.4");
  CHECK(p.value(8, 2) == "-0.02");

  // --set after the file's `set`; explicit seeds; a block's own `set`.
  const SweepPlan q = parse_sweep(fmt::format(R"(scenario: {}
seeds: [7, 1]
points:
  - grid: {{ domain.G: [1e6] }}
    set: {{ run.t_end: 2e-8 }}
)",
                                              tiny_scenario()),
                                  "/tmp/q.yaml", {"domain.L=1.4e-6"});
  CHECK(q.name == "q");
  REQUIRE(q.runs.size() == 2);
  CHECK(q.runs[0].seed == 7);
  CHECK(q.runs[1].seed == 1);
  CHECK(q.points[0].name == "t_end=2e-08_G=1000000");
  CHECK(q.sets(0) ==
        std::vector<std::string>{"domain.L=1.4e-6", "run.t_end=2e-8", "domain.G=1e6", "seed=7"});
}

TEST_CASE("sweep file errors name the file and line and key and reason") {
  auto message = [](const std::string& text) {
    try {
      parse_sweep(text, "bad.yaml");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    FAIL("no error for:\n" << text);
    return std::string();
  };
  const std::string sc = tiny_scenario();
  std::string m = message(fmt::format(
      "scenario: {}\nseeds: 0\nsweeps: 3\npoints:\n  - grid:\n      domain.G: 5e5\n  - list: []\n",
      sc));
  CHECK(m.find("bad.yaml:2:8: seeds: expected a count of at least 1") != std::string::npos);
  CHECK(m.find("bad.yaml:3:1: sweeps: unknown key 'sweeps'") != std::string::npos);
  CHECK(m.find("bad.yaml:6:17: points[0].grid.domain.G: expected a non-empty list of values") !=
        std::string::npos);
  CHECK(m.find("bad.yaml:7:11: points[1].list: expected a non-empty list") != std::string::npos);

  m = message("seeds: 2\n");
  CHECK(m.find("scenario: missing required key 'scenario'") != std::string::npos);
  m = message("scenario: nowhere.yaml\n");
  CHECK(m.find("bad.yaml:1:11: scenario: there is no scenario file nowhere.yaml") !=
        std::string::npos);
  m = message(fmt::format("scenario: {}\npoints:\n  - grid: {{ seed: [1, 2] }}\n", sc));
  CHECK(m.find("points[0].grid: the seed is not a point key") != std::string::npos);
  m = message(fmt::format("scenario: {}\npoints:\n  - grid: {{ domain.G: [1e6, 1.0e6] }}\n", sc));
  CHECK(m.find("point 1 (G=1000000) repeats point 0") != std::string::npos);
  // The common overrides must leave a valid base scenario.
  m = message(fmt::format("scenario: {}\nset: {{ domain.phi: 2 }}\n", sc));
  CHECK(m.find("the base scenario with the sweep's `set` does not load") != std::string::npos);
  CHECK(m.find("domain.phi") != std::string::npos);
}

TEST_CASE("a run record round-trips exactly") {
  SweepRecord r;
  r.status = SweepStatus::not_reached;
  r.error = "the run ends before n_p levels off: \"no plateau\"\nsecond line";
  r.wall_s = 1.0 / 3.0;
  r.values[2] = 6.347110000000001e-17;
  r.values[5] = std::nullopt;
  r.values[7] = 114.47829;
  r.sets = {"domain.G=4e5", "seed=11"};
  const SweepRecord s = parse_record(record_yaml(r));
  CHECK(s.status == r.status);
  CHECK(s.error == r.error);
  CHECK(s.wall_s == r.wall_s);
  CHECK(s.values == r.values);
  CHECK(s.sets == r.sets);
}

TEST_CASE("results csv gives each run and the mean and standard error per point") {
  const SweepPlan p = parse_sweep(tiny_sweep(), "tiny.yaml");
  std::vector<SweepRecord> recs(p.runs.size());
  auto set = [&](std::size_t i, SweepStatus s, std::optional<double> tc, double k11) {
    recs[i].status = s;
    recs[i].values[5] = tc;
    recs[i].values[2] = k11;
    recs[i].wall_s = 2;
  };
  set(0, SweepStatus::ok, 1e-5, 1e-17);
  set(1, SweepStatus::ok, 3e-5, 3e-17);
  set(2, SweepStatus::ok, 2e-5, 2e-17);
  set(3, SweepStatus::not_reached, std::nullopt, 4e-17);
  recs[10].status = SweepStatus::failed;
  recs[10].error = "it broke, badly";
  TempDir d;
  const std::string path = write(d, "r.csv", results_csv(p, recs));
  const Csv c = read_csv(path);
  REQUIRE(c.rows.size() == 12 + 6);
  const auto& a = c.row("point", "phi=0.3_G=500000", "");
  CHECK(a[c.col("status")] == "ok");
  CHECK(a[c.col("n_runs")] == "2");
  CHECK(std::stod(a[c.col("t_c")]) == doctest::Approx(2e-5));
  CHECK(std::stod(a[c.col("t_c_se")]) == doctest::Approx(1e-5));  // sd sqrt(2) 1e-5 / sqrt(2)
  CHECK(std::stod(a[c.col("wall_time")]) == 4);
  const auto& b = c.row("point", "phi=0.3_G=1000000", "");
  CHECK(b[c.col("status")] == "partial");
  CHECK(b[c.col("n_runs")] == "2");
  CHECK(b[c.col("n_t_c")] == "1");
  CHECK(std::stod(b[c.col("t_c")]) == doctest::Approx(2e-5));  // one value
  CHECK(b[c.col("t_c_se")].empty());
  CHECK(std::stod(b[c.col("k11")]) == doctest::Approx(3e-17));
  CHECK(c.row("point", "phi=0.4_G=500000", "")[c.col("status")] == "pending");
  const auto& f = c.row("run", "dt=-1", "3");
  CHECK(f[c.col("status")] == "failed");
  CHECK(f[c.col("error")] == "it broke, badly");
  CHECK(f[c.col("domain.phi")] == "0.4");
  CHECK(f[c.col("integrator.dt")] == "-1");
  CHECK(c.row("run", "dt=-1", "4")[c.col("status")] == "pending");
}

TEST_CASE("a serial sweep records a failing run and completes the rest") {
  TempDir d;
  const std::string file = write(d, "tiny.yaml", tiny_sweep());
  const auto [rc, out] =
      shell(fmt::format("{} {} sweep '{}' --out '{}'", kEnv, exe(), file, d.sub("out")));
  INFO(out);
  CHECK(rc == 3);  // finished, with failures
  const Csv c = read_csv(d.path / "out" / "results.csv");
  CHECK(count_status(c, "failed") == 2);
  CHECK(count_status(c, "ok") + count_status(c, "t_c_not_reached") == 10);
  CHECK(count_status(c, "pending") == 0);
  const auto& f = c.row("run", "dt=-1", "3");
  CHECK(f[c.col("error")].find("integrator.dt: -1 is out of range") != std::string::npos);
  // The loader's message on one line.
  CHECK(f[c.col("error")].find("(1 problem): | --set integrator.dt") != std::string::npos);
  CHECK(out.find("run 11 of 12 (dt=-1 seed=3) failed") != std::string::npos);
  CHECK(fs::exists(d.path / "out" / "runs" / "phi=0.4_G=1000000" / "seed=4" / "summary.yaml"));
  // Every finished run holds a number for what results.csv reports.
  const auto& r = c.row("run", "phi=0.4_G=1000000", "4");
  CHECK(r[c.col("N")] == "57");
  CHECK(!r[c.col("k11")].empty());
  CHECK(!r[c.col("Pe")].empty());

  // Launched again it runs nothing; --retry-failed does the failed ones again.
  const auto [rc2, out2] =
      shell(fmt::format("{} {} sweep '{}' --out '{}'", kEnv, exe(), file, d.sub("out")));
  CHECK(rc2 == 3);
  CHECK(out2.find("12 finished earlier (2 failed: --retry-failed runs them again), 0 to run") !=
        std::string::npos);
  const auto [rc3, out3] = shell(
      fmt::format("{} {} sweep '{}' --out '{}' --retry-failed", kEnv, exe(), file, d.sub("out")));
  CHECK(rc3 == 3);
  CHECK(out3.find("10 finished earlier, 2 to run") != std::string::npos);
}

TEST_CASE("a sweep under mpirun -np 2 gives the same results csv as the serial sweep") {
  TempDir d;
  const std::string file = write(d, "tiny.yaml", tiny_sweep());
  const auto [rc_s, out_s] =
      shell(fmt::format("{} {} sweep '{}' --out '{}'", kEnv, exe(), file, d.sub("serial")));
  INFO(out_s);
  REQUIRE(rc_s == 3);
  const auto [rc_m, out_m] = shell(fmt::format(
      "{} OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -np 2 --oversubscribe "
      "--bind-to none {} sweep '{}' --out '{}' < /dev/null",
      kEnv, exe(), file, d.sub("mpi")));
  INFO(out_m);
  CHECK(rc_m != 0);  // the sweep's exit code 3 (failures), which mpirun passes on
  // Both ranks ran runs, and the distribution is logged per rank.
  CHECK(out_m.find("[r1] [info] rank 1 of 2") != std::string::npos);
  CHECK(out_m.find(", rank 1); ETA") != std::string::npos);
  CHECK(out_m.find(", rank 0); ETA") != std::string::npos);
  const Csv s = read_csv(d.path / "serial" / "results.csv");
  const Csv m = read_csv(d.path / "mpi" / "results.csv");
  CHECK(count_status(m, "failed") == 2);
  CHECK(count_status(m, "pending") == 0);
  CHECK(without_wall_time(s) == without_wall_time(m));
}

TEST_CASE("a sweep killed midway and launched again finishes without redoing finished runs") {
  TempDir d;
  // Longer runs (2000 steps each), so that the kill lands midway.
  const std::string file = write(d, "tiny.yaml", tiny_sweep("2e-7"));
  const fs::path out = d.path / "out";
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    ::setenv("OMP_NUM_THREADS", "1", 1);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(COAGULUM_EXE, COAGULUM_EXE, "sweep", file.c_str(), "--out", out.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it (SIGKILL: no clean-up) once three runs are finished.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  std::size_t finished = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!fs::exists(out / "results.csv")) continue;
    const Csv c = read_csv(out / "results.csv");
    finished = c.rows.size() - count_status(c, "pending") - 6;
    if (finished >= 3) break;
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  REQUIRE(finished >= 3);
  const Csv before = read_csv(out / "results.csv");
  const std::size_t done = before.rows.size() - 6 - count_status(before, "pending");
  REQUIRE(done < 12);

  // The records of the finished runs, and when they were written.
  std::map<std::string, std::pair<std::string, fs::file_time_type>> records;
  for (const auto& r : before.rows)
    if (r[0] == "run" && r[before.col("status")] != "pending") {
      const fs::path p = out / r[before.col("dir")] / "sweep-run.yaml";
      records[p.string()] = {read(p), fs::last_write_time(p)};
    }
  REQUIRE(records.size() == done);

  const auto [rc, log] =
      shell(fmt::format("{} {} sweep '{}' --out '{}'", kEnv, exe(), file, out.string()));
  INFO(log);
  CHECK(rc == 3);
  CHECK(log.find(fmt::format("{} finished earlier", done)) != std::string::npos);
  CHECK(log.find(fmt::format("{} to run", 12 - done)) != std::string::npos);
  for (const auto& [p, rec] : records) {
    CHECK(read(p) == rec.first);
    CHECK(fs::last_write_time(p) == rec.second);
  }
  const Csv after = read_csv(out / "results.csv");
  CHECK(count_status(after, "pending") == 0);
  CHECK(count_status(after, "failed") == 2);
  // What was finished before the kill is reported as it was.
  for (const auto& r : before.rows)
    if (r[0] == "run" && r[before.col("status")] != "pending")
      CHECK(after.row("run", r[1], r[2]) == r);

  // The relaunched sweep gives what an uninterrupted one gives.
  const auto [rc2, log2] =
      shell(fmt::format("{} {} sweep '{}' --out '{}'", kEnv, exe(), file, d.sub("whole")));
  CHECK(rc2 == 3);
  CHECK(without_wall_time(read_csv(d.path / "whole" / "results.csv")) == without_wall_time(after));
}
