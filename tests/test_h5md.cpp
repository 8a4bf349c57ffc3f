// The H5MD trajectory and the checkpoint file: what is written reads back
// exactly, a writer killed at any moment or stopped by a full disk leaves a
// file that reads up to its last complete sample, and a place that cannot be
// written is reported as such.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "framework/api/error.hpp"
#include "framework/io/h5md.hpp"
#include "tests/support.hpp"

using namespace coagulum;
namespace fs = std::filesystem;

namespace {

using test::TempDir;

constexpr double kL = 1.5e-6;

// Sample k of a synthetic run of n particles: positions that cross the
// periodic boundary, velocities and labels that encode k and i.
State synthetic_state(std::size_t n, std::size_t k) {
  State s;
  s.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto j = static_cast<Eigen::Index>(i);
    s.x[j] = (static_cast<double>(i) - 2.0) * 0.4 * kL + 1e-9 * static_cast<double>(k);
    s.y[j] = 1e-7 * static_cast<double>(i + 1) + 1e-10 * static_cast<double>(k);
    s.vx[j] = 1e-3 * static_cast<double>(k) + static_cast<double>(i);
    s.vy[j] = -1e-3 * static_cast<double>(k * i);
  }
  s.t = 1e-9 * static_cast<double>(k);
  return s;
}
std::vector<int> synthetic_labels(std::size_t n, std::size_t k) {
  std::vector<int> l(n);
  for (std::size_t i = 0; i < n; ++i) l[i] = static_cast<int>((i + k) % 3);
  return l;
}
ClusterStats synthetic_stats(std::size_t k) {
  ClusterStats c;
  c.n_p = 2 * k;
  c.n_p2 = k;
  c.n_aggregates = k / 2;
  c.largest = k + 1;
  return c;
}
double wrapped(double x) {
  x -= kL * std::floor(x / kL);
  return x >= kL ? x - kL : x;
}

void write_sample(TrajectoryWriter& w, std::size_t n, std::size_t k) {
  const State s = synthetic_state(n, k);
  w.append_frame(static_cast<std::int64_t>(10 * k), s.t, s, synthetic_labels(n, k));
  w.append_observables(static_cast<std::int64_t>(10 * k), s.t, synthetic_stats(k));
  w.commit();
}

TrajectoryHeader header(std::size_t n) {
  TrajectoryHeader h;
  h.particles = n;
  h.periodic_x = true;
  h.Lx = kL;
  h.Ly = kL / 2;
  h.scenario_yaml = "scenario: synthetic\nrun: {t_end: 1}\n";
  h.author = "test";
  return h;
}

// Every readable sample holds exactly what was written.
void check_samples(const TrajectoryReader& r, std::size_t n) {
  const auto steps = r.frame_steps();
  const auto times = r.frame_times();
  REQUIRE(steps.size() == r.frames());
  Eigen::ArrayXd x, y, vx, vy;
  for (std::size_t k = 0; k < r.frames(); ++k) {
    const State s = synthetic_state(n, k);
    CHECK(steps[k] == static_cast<std::int64_t>(10 * k));
    CHECK(times[k] == s.t);
    r.positions(k, x, y);
    r.velocities(k, vx, vy);
    const auto labels = r.aggregates(k);
    for (std::size_t i = 0; i < n; ++i) {
      const auto j = static_cast<Eigen::Index>(i);
      CHECK(x[j] == wrapped(s.x[j]));
      CHECK(y[j] == s.y[j]);
      CHECK(vx[j] == s.vx[j]);
      CHECK(vy[j] == s.vy[j]);
      CHECK(labels[i] == synthetic_labels(n, k)[i]);
    }
  }
  const auto n_p = r.observable("n_p"), n_p2 = r.observable("n_p2");
  const auto n_agg = r.observable("n_aggregates"), largest = r.observable("largest_aggregate");
  const auto osteps = r.observable_steps();
  REQUIRE(n_p.size() == r.samples());
  for (std::size_t k = 0; k < r.samples(); ++k) {
    const ClusterStats c = synthetic_stats(k);
    CHECK(n_p[k] == static_cast<std::int64_t>(c.n_p));
    CHECK(n_p2[k] == static_cast<std::int64_t>(c.n_p2));
    CHECK(n_agg[k] == static_cast<std::int64_t>(c.n_aggregates));
    CHECK(largest[k] == static_cast<std::int64_t>(c.largest));
    CHECK(osteps[k] == static_cast<std::int64_t>(10 * k));
  }
}

bool have_h5py() { return std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") == 0; }

// Runs f in a child process whose files may grow to `file_limit` bytes
// (RLIMIT_FSIZE: writes past it fail with EFBIG, as on a full disk with
// ENOSPC). The child ends through exit(), so that the exit handlers of the
// libraries run as in the program; f returns its exit status and fills in
// a message. Returns the wait status and the message.
template <class F>
std::pair<int, std::string> in_child(rlim_t file_limit, F&& f) {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  std::fflush(nullptr);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    ::close(fds[0]);
    ::signal(SIGXFSZ, SIG_IGN);
    rlimit lim{file_limit, file_limit};
    if (::setrlimit(RLIMIT_FSIZE, &lim) != 0) ::_exit(4);
    std::string message;
    const int code = f(message);
    if (::write(fds[1], message.data(), message.size()) < 0) ::_exit(5);
    ::close(fds[1]);
    std::exit(code);
  }
  ::close(fds[1]);
  std::string message;
  std::array<char, 4096> buf{};
  for (ssize_t got; (got = ::read(fds[0], buf.data(), buf.size())) > 0;)
    message.append(buf.data(), static_cast<std::size_t>(got));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  return {status, message};
}

Checkpoint sample_checkpoint(std::size_t n) {
  Checkpoint c;
  c.scenario_yaml = "scenario: checksummed\nrun: {t_end: 2}\n";
  c.integrator_kind = "verlet";
  c.samples = 3;
  c.frames = 3;
  c.steps = 77;
  c.state = synthetic_state(n, 5);
  c.state.t = 1.2345678901234567e-7;
  for (std::size_t i = 0; i < n; ++i) c.state.omega[static_cast<Eigen::Index>(i)] = 0.5 + 1e-3 * i;
  c.contacts = {{0, 1, 0}};
  c.history = {0.25, -0.5};
  c.integrator_state = {3, 1, 4, 1, 5};
  for (std::size_t k = 0; k < 3; ++k)
    c.series.push_back({1e-9 * static_cast<double>(k), synthetic_stats(k)});
  return c;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Changes one byte of the first occurrence of `pattern` in the file.
void damage(const std::string& path, const std::string& pattern, std::size_t at) {
  std::string bytes = read_bytes(path);
  const auto p = bytes.find(pattern);
  REQUIRE(p != std::string::npos);
  REQUIRE(bytes.find(pattern, p + 1) == std::string::npos);
  bytes[p + at] = static_cast<char>(bytes[p + at] ^ 0x5a);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}
std::string bytes_of(double v) {
  char b[sizeof v];
  std::memcpy(b, &v, sizeof v);
  return std::string(b, sizeof v);
}

}  // namespace

TEST_CASE("a trajectory reads back exactly what was written - x wrapped into the box") {
  TempDir dir;
  const std::string path = dir.sub("trajectory.h5");
  const std::size_t n = 7;
  {
    TrajectoryWriter w(path, header(n));
    for (std::size_t k = 0; k < 5; ++k) write_sample(w, n, k);
    CHECK(w.samples() == 5);
    CHECK(w.frames() == 5);
    w.close();
  }
  TrajectoryReader r(path);
  CHECK(r.particles() == n);
  CHECK(r.frames() == 5);
  CHECK(r.samples() == 5);
  CHECK(r.periodic_x());
  CHECK(r.Lx() == kL);
  CHECK(r.Ly() == kL / 2);
  CHECK(r.scenario_yaml() == header(n).scenario_yaml);
  CHECK(r.version() == COAGULUM_VERSION);
  CHECK(r.creator_version() == COAGULUM_VERSION);
  check_samples(r, n);
  Eigen::ArrayXd x, y;
  CHECK_THROWS_AS(r.positions(5, x, y), Error);
  CHECK_THROWS_AS(r.observable("nonsense"), Error);
}

TEST_CASE("h5py reads the layout that scripts rely on") {
  // Debian's python3 with h5py (TOOLCHAIN.md); skipped where it is missing.
  if (std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") != 0) {
    MESSAGE("no /usr/bin/python3 with h5py: skipped");
    return;
  }
  TempDir dir;
  const std::string path = dir.sub("trajectory.h5");
  const std::size_t n = 7;
  {
    TrajectoryWriter w(path, header(n));
    for (std::size_t k = 0; k < 3; ++k) write_sample(w, n, k);
  }
  const std::string script = dir.sub("check.py");
  std::ofstream(script) << R"(import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], 'r')
assert list(f['h5md'].attrs['version']) == [1, 1]
assert f['h5md/creator'].attrs['name'] == 'coagulum'
assert f['h5md/author'].attrs['name'] == 'test'
box = f['particles/all/box']
assert box.attrs['dimension'] == 3
assert list(box.attrs['boundary']) == ['periodic', 'none', 'none']
assert (box['edges/value'][:, :2, :2] == np.diag([1.5e-6, 0.75e-6])).all()
pos = f['particles/all/position']
assert pos['value'].shape == (3, 7, 3) and pos['value'].dtype == np.float64
assert pos['step'].dtype == np.int64 and list(pos['step'][()]) == [0, 10, 20]
assert pos['time'][2] == 2e-9
assert (pos['value'][:, :, 0] >= 0).all() and (pos['value'][:, :, 0] < 1.5e-6).all()
assert f['particles/all/velocity/value'][1, 3, 0] == 1e-3 + 3
agg = f['particles/all/aggregate/value']
assert agg.shape == (3, 7) and agg.dtype == np.int32 and agg[2, 0] == 2
for o in ['n_p', 'n_p2', 'n_aggregates', 'largest_aggregate']:
    assert f['observables/' + o + '/value'].shape == (3,)
assert list(f['observables/n_p/value'][()]) == [0, 2, 4]
assert f['parameters/scenario_yaml'].asstr()[()].startswith('scenario: synthetic')
assert 'samples' not in f['parameters'].attrs
assert list(f['parameters/committed'][()]) == [3, 3]
assert pos['value'].fletcher32 and f['particles/all/aggregate/value'].fletcher32
print('ok')
)";
  CHECK(std::system(("/usr/bin/python3 " + script + " " + path).c_str()) == 0);
}

TEST_CASE("a free-space trajectory has no box edges and unwrapped x") {
  TempDir dir;
  const std::string path = dir.sub("free.h5");
  TrajectoryHeader h;
  h.particles = 2;
  {
    TrajectoryWriter w(path, h);
    State s;
    s.resize(2);
    s.x << -3e-6, 5e-6;
    w.append_frame(0, 0.0, s, {0, 1});
    w.append_observables(0, 0.0, ClusterStats{});
    w.commit();
  }
  TrajectoryReader r(path);
  CHECK_FALSE(r.periodic_x());
  CHECK(r.Lx() == 0);
  Eigen::ArrayXd x, y;
  r.positions(0, x, y);
  CHECK(x[0] == -3e-6);
  CHECK(x[1] == 5e-6);
}

TEST_CASE("reopening cuts every series back and appends after the kept samples") {
  TempDir dir;
  const std::string path = dir.sub("trajectory.h5");
  const std::size_t n = 5;
  {
    TrajectoryWriter w(path, header(n));
    for (std::size_t k = 0; k < 6; ++k) write_sample(w, n, k);
  }
  {
    auto w = TrajectoryWriter::reopen(path, 3, 3);
    CHECK(w->samples() == 3);
    write_sample(*w, n, 3);
    w->close();
  }
  {
    TrajectoryReader r(path);
    CHECK(r.frames() == 4);
    CHECK(r.samples() == 4);
    check_samples(r, n);
  }
  CHECK_THROWS_WITH_AS(TrajectoryWriter::reopen(path, 9, 9), doctest::Contains("fewer"), Error);
}

TEST_CASE("a writer killed at any moment leaves a file readable up to its last sample") {
  // Kill the writer at several moments, each a few samples after it reported
  // the one before: mid-write, mid-flush or in between.
  for (int trial = 0; trial < 4; ++trial) {
    TempDir dir;
    const std::string path = dir.sub("trajectory.h5");
    const std::size_t n = 40;
    int pipe_fd[2];
    REQUIRE(::pipe(pipe_fd) == 0);
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      ::close(pipe_fd[0]);
      try {
        TrajectoryWriter w(path, header(n));
        for (std::size_t k = 0;; ++k) {
          write_sample(w, n, k);
          const std::uint32_t done = static_cast<std::uint32_t>(k + 1);
          if (::write(pipe_fd[1], &done, sizeof done) != sizeof done) ::_exit(3);
        }
      } catch (...) {
        ::_exit(2);
      }
    }
    ::close(pipe_fd[1]);
    std::uint32_t reported = 0;
    const std::uint32_t wanted = 20 + 7 * static_cast<std::uint32_t>(trial);
    while (reported < wanted) REQUIRE(::read(pipe_fd[0], &reported, sizeof reported) > 0);
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ::close(pipe_fd[0]);
    REQUIRE(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == SIGKILL);

    TrajectoryReader r(path);
    CHECK(r.samples() >= reported);
    CHECK(r.frames() >= reported);
    check_samples(r, n);
    if (trial == 0 && std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") == 0) {
      const std::string cmd =
          "/usr/bin/python3 -c \"import sys, h5py; "
          "f = h5py.File(sys.argv[1], 'r', libver='latest', swmr=True); "
          "v = f['particles/all/position/value'][:]; "
          "sys.exit(0 if v.shape[0] >= int(sys.argv[2]) else 1)\" " +
          path + " " + std::to_string(reported);
      CHECK(std::system(cmd.c_str()) == 0);
    }
  }
}

TEST_CASE("a full disk stops the writer with a clear error and the file stays readable") {
  // The child may write files of at most 1 MiB (RLIMIT_FSIZE): writes past
  // that fail with EFBIG, as they would on a full disk with ENOSPC.
  TempDir dir;
  const std::string path = dir.sub("trajectory.h5");
  const std::string message = dir.sub("message.txt");
  const std::size_t n = 200;
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    rlimit lim{1024 * 1024, 1024 * 1024};
    if (::setrlimit(RLIMIT_FSIZE, &lim) != 0) ::_exit(4);
    int code = 1;
    std::string what;
    try {
      TrajectoryWriter w(path, header(n));
      for (std::size_t k = 0; k < 100000; ++k) write_sample(w, n, k);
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
  REQUIRE(WEXITSTATUS(status) == 0);
  std::ifstream in(message);
  const std::string what((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  INFO(what);
  CHECK(what.find(path) != std::string::npos);
  CHECK(what.find("File too large") != std::string::npos);

  TrajectoryReader r(path);
  CHECK(r.samples() >= 5);
  check_samples(r, n);
}

TEST_CASE("a trajectory that cannot be created says where and why") {
  TempDir dir;
  const std::string blocker = dir.sub("a_file");
  std::ofstream(blocker) << "not a directory";
  const std::string path = blocker + "/trajectory.h5";
  CHECK_THROWS_WITH_AS(TrajectoryWriter(path, header(3)), doctest::Contains(path.c_str()), Error);
  CHECK_THROWS_WITH_AS(TrajectoryWriter(path, header(3)), doctest::Contains("Not a directory"),
                       Error);
  CHECK_THROWS_WITH_AS(TrajectoryWriter(dir.sub("missing/trajectory.h5"), header(3)),
                       doctest::Contains("No such file or directory"), Error);
  if (::geteuid() != 0) {  // root writes anywhere
    const fs::path ro = dir.path / "read_only";
    fs::create_directory(ro);
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
    CHECK_THROWS_WITH_AS(TrajectoryWriter((ro / "t.h5").string(), header(3)),
                         doctest::Contains("Permission denied"), Error);
    fs::permissions(ro, fs::perms::owner_all);
  }
  CHECK_THROWS_WITH_AS(TrajectoryReader(dir.sub("absent.h5")), doctest::Contains("no such file"),
                       Error);
  CHECK_THROWS_WITH_AS(TrajectoryReader{blocker}, doctest::Contains(blocker.c_str()), Error);
}

TEST_CASE("a checkpoint reads back bit for bit and replaces the old one whole") {
  TempDir dir;
  const std::string path = dir.sub("checkpoint.h5");
  Checkpoint c;
  c.scenario_yaml = "scenario: x\n";
  c.integrator_kind = "verlet";
  c.threads = 3;
  c.samples = 12;
  c.frames = 4;
  c.steps = 123456789012ULL;
  c.rhs_evaluations = 987654321098ULL;
  c.wall_s = 1.25;
  c.state = synthetic_state(6, 3);
  c.state.omega << 1, -2, 3.5, 1e-300, -0.0, 7;
  c.contacts = {{0, 1, 0}, {2, 5, 3}};
  c.history = {0.1, 0.2, 0.3, 1e-12, -4, 5};
  c.integrator_state = {1, 2, 3, std::nextafter(1.0, 2.0)};
  for (std::size_t k = 0; k < 12; ++k)
    c.series.push_back({1e-9 * static_cast<double>(k), synthetic_stats(k)});
  write_checkpoint(path, c);
  CHECK_FALSE(fs::exists(path + ".tmp"));
  c.samples = 13;  // a second checkpoint replaces the first
  write_checkpoint(path, c);
  const Checkpoint d = read_checkpoint(path);
  CHECK(d.scenario_yaml == c.scenario_yaml);
  CHECK(d.integrator_kind == "verlet");
  CHECK(d.threads == 3);
  CHECK(d.samples == 13);
  CHECK(d.frames == 4);
  CHECK(d.steps == c.steps);
  CHECK(d.rhs_evaluations == c.rhs_evaluations);
  CHECK(d.wall_s == c.wall_s);
  CHECK(d.state.t == c.state.t);
  CHECK((d.state.x == c.state.x).all());
  CHECK((d.state.y == c.state.y).all());
  CHECK((d.state.vx == c.state.vx).all());
  CHECK((d.state.vy == c.state.vy).all());
  CHECK((d.state.omega == c.state.omega).all());
  REQUIRE(d.contacts.size() == 2);
  CHECK(d.contacts[1].i == 2);
  CHECK(d.contacts[1].j == 5);
  CHECK(d.contacts[1].offset == 3);
  CHECK(d.history == c.history);
  CHECK(d.integrator_state == c.integrator_state);
  REQUIRE(d.series.size() == 12);
  CHECK(d.series[7].t == c.series[7].t);
  CHECK(d.series[7].s.n_p == 14);
  CHECK(d.series[7].s.largest == 8);

  Checkpoint empty;
  empty.state.resize(0);
  write_checkpoint(path, empty);
  CHECK(read_checkpoint(path).contacts.empty());
  CHECK_THROWS_WITH_AS(read_checkpoint(dir.sub("none.h5")), doctest::Contains("no such file"),
                       Error);
  CHECK_THROWS_WITH_AS(write_checkpoint(dir.sub("missing/checkpoint.h5"), c),
                       doctest::Contains("checkpoint"), Error);
}

TEST_CASE("a full disk while the trajectory is created ends in an error - not a crash at exit") {
  // Limits that stop the file at its creation, amid its groups and datasets,
  // and at the reservation for the first samples.
  for (const rlim_t limit : {rlim_t{600}, rlim_t{1500}, rlim_t{6000}, rlim_t{60000}}) {
    TempDir dir;
    const std::string path = dir.sub("trajectory.h5");
    const auto [status, what] = in_child(limit, [&](std::string& message) {
      try {
        TrajectoryWriter w(path, header(2000));
        message = "created";
        return 0;
      } catch (const Error& e) {
        message = e.what();
        return 1;
      }
    });
    INFO("limit ", limit, ": ", what);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 1);
    CHECK(what.find(path) != std::string::npos);
    CHECK(what.find("File too large") != std::string::npos);
    CHECK_FALSE(fs::exists(path));  // nothing half-made is left behind
  }
}

TEST_CASE("a full disk while a checkpoint is written ends in an error - the old one stays") {
  TempDir dir;
  const std::string path = dir.sub("checkpoint.h5");
  write_checkpoint(path, sample_checkpoint(5));
  for (const rlim_t limit : {rlim_t{0}, rlim_t{700}, rlim_t{5000}, rlim_t{100000}}) {
    const auto [status, what] = in_child(limit, [&](std::string& message) {
      try {
        write_checkpoint(path, sample_checkpoint(4000));
        message = "written";
        return 0;
      } catch (const Error& e) {
        message = e.what();
        return 1;
      }
    });
    INFO("limit ", limit, ": ", what);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 1);
    CHECK(what.find(path) != std::string::npos);
    CHECK(what.find("File too large") != std::string::npos);
    CHECK_FALSE(fs::exists(path + ".tmp"));
    CHECK(read_checkpoint(path).state.size() == 5);
  }
}

TEST_CASE("the program stops on a full disk with status 1 and a message - not a signal") {
  // The shell ignores SIGXFSZ and limits the file size (ulimit -f, in blocks
  // of 512 bytes) for the program it runs.
  for (const int blocks : {1, 8, 64}) {
    TempDir dir;
    const std::string cmd = "trap '' XFSZ; ulimit -f " + std::to_string(blocks) + "; exec " +
                            COAGULUM_EXE + " run -q --out " + dir.sub("pair") + " 2>&1";
    std::unique_ptr<FILE, int (*)(FILE*)> p(::popen(cmd.c_str(), "r"), ::pclose);
    std::string out;
    std::array<char, 4096> buf{};
    while (std::fgets(buf.data(), buf.size(), p.get())) out += buf.data();
    const int status = ::pclose(p.release());
    INFO(blocks, " blocks: ", out);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 1);
    CHECK(out.find("File too large") != std::string::npos);
  }
}

TEST_CASE("a damaged checkpoint is refused - positions - scenario - attributes") {
  TempDir dir;
  const std::string path = dir.sub("checkpoint.h5");
  const Checkpoint c = sample_checkpoint(7);
  struct Damage {
    const char* where;
    std::string pattern;
  };
  const Damage cases[] = {{"a position", bytes_of(c.state.x[3])},
                          {"a spin", bytes_of(c.state.omega[6])},
                          {"the scenario", "checksummed"},
                          {"the time", bytes_of(c.state.t)}};
  for (const auto& d : cases) {
    INFO(d.where);
    write_checkpoint(path, c);
    REQUIRE(read_checkpoint(path).state.x[3] == c.state.x[3]);
    damage(path, d.pattern, 2);
    CHECK_THROWS_WITH_AS(read_checkpoint(path), doctest::Contains(path.c_str()), Error);
    CHECK_THROWS_WITH_AS(read_checkpoint(path), doctest::Contains("damaged"), Error);
  }
}

TEST_CASE("a trajectory being written reads back its committed samples - TrajectoryReader - h5py") {
  // The writer commits samples in step with the reader first, then as fast
  // as it can while the reader opens the file again and again.
  TempDir dir;
  const std::string path = dir.sub("trajectory.h5");
  const std::size_t n = 40, in_step = 4, free_running = 300;
  const std::string script = dir.sub("follow.py");
  std::ofstream(script) << R"(import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], 'r', libver='latest', swmr=True)
samples, frames = (int(v) for v in f['parameters/committed'][()])
assert samples >= int(sys.argv[2]) and frames == samples, (samples, frames)
pos = f['particles/all/position']
assert pos['value'].shape[0] >= frames
assert (pos['time'][:frames] == 1e-9 * np.arange(frames)).all()
assert (pos['step'][:frames] == 10 * np.arange(frames)).all()
assert (f['particles/all/velocity/value'][:frames, 3, 0] == 1e-3 * np.arange(frames) + 3).all()
assert (f['observables/n_p/value'][:samples] == 2 * np.arange(samples)).all()
print('ok')
)";
  const bool h5py = have_h5py();
  int report[2], ack[2];
  REQUIRE(::pipe(report) == 0);
  REQUIRE(::pipe(ack) == 0);
  std::fflush(nullptr);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    ::close(report[0]);
    ::close(ack[1]);
    try {
      TrajectoryWriter w(path, header(n));
      for (std::size_t k = 0; k < in_step + free_running; ++k) {
        write_sample(w, n, k);
        const auto done = static_cast<std::uint32_t>(k + 1);
        if (::write(report[1], &done, sizeof done) != sizeof done) ::_exit(3);
        char go = 0;
        if (k < in_step && ::read(ack[0], &go, 1) != 1) ::_exit(3);
      }
      w.close();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "writer: %s\n", e.what());
      ::_exit(2);
    }
    ::_exit(0);
  }
  ::close(report[1]);
  ::close(ack[0]);
  std::uint32_t reported = 0;
  for (std::size_t k = 0; k < in_step; ++k) {
    REQUIRE(::read(report[0], &reported, sizeof reported) == sizeof reported);
    {
      TrajectoryReader r(path);
      CHECK(r.samples() == reported);
      CHECK(r.frames() == reported);
      CHECK(r.scenario_yaml() == header(n).scenario_yaml);
      check_samples(r, n);
    }
    if (h5py)
      CHECK(std::system(("/usr/bin/python3 " + script + " " + path + " " + std::to_string(reported))
                            .c_str()) == 0);
    REQUIRE(::write(ack[1], "g", 1) == 1);
  }
  int opened = 0;
  for (std::uint32_t got = 0; ::read(report[0], &got, sizeof got) == sizeof got;) {
    reported = got;
    if (got % 25 != 0) continue;
    TrajectoryReader r(path);
    CHECK(r.samples() >= got);
    check_samples(r, n);
    ++opened;
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ::close(report[0]);
  ::close(ack[1]);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(opened > 0);
  TrajectoryReader r(path);
  CHECK(r.samples() == in_step + free_running);
  check_samples(r, n);
}

TEST_CASE("a trajectory left by a killed writer continues with reopen") {
  TempDir dir;
  const std::string path = dir.sub("trajectory.h5");
  const std::size_t n = 6;
  std::fflush(nullptr);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    try {
      TrajectoryWriter w(path, header(n));
      for (std::size_t k = 0; k < 5; ++k) write_sample(w, n, k);
      ::kill(::getpid(), SIGKILL);
    } catch (...) {
    }
    ::_exit(2);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  {
    auto w = TrajectoryWriter::reopen(path, 3, 3);
    write_sample(*w, n, 3);
    w->close();
  }
  TrajectoryReader r(path);
  CHECK(r.samples() == 4);
  check_samples(r, n);
  if (have_h5py()) {  // closed again: plain readers open it too
    const std::string cmd =
        "/usr/bin/python3 -c \"import sys, h5py; f = h5py.File(sys.argv[1], 'r'); "
        "sys.exit(0 if f['parameters/committed'][0] == 4 else 1)\" " +
        path;
    CHECK(std::system(cmd.c_str()) == 0);
  }
}

TEST_CASE("a damaged particle frame of a trajectory is refused") {
  TempDir dir;
  const std::string path = dir.sub("trajectory.h5");
  const std::size_t n = 5;
  {
    TrajectoryWriter w(path, header(n));
    for (std::size_t k = 0; k < 3; ++k) write_sample(w, n, k);
  }
  damage(path, bytes_of(synthetic_state(n, 1).vx[2]), 3);
  TrajectoryReader r(path);
  Eigen::ArrayXd x, y;
  r.velocities(0, x, y);
  CHECK_THROWS_WITH_AS(r.velocities(1, x, y), doctest::Contains("Fletcher32"), Error);
}

TEST_CASE(
    "a trajectory whose extents and counts claim more samples than it stores reads what it holds") {
  if (!have_h5py()) {
    MESSAGE("no /usr/bin/python3 with h5py: skipped");
    return;
  }
  TempDir dir;
  const std::string path = dir.sub("trajectory.h5");
  const std::size_t n = 5;
  {
    TrajectoryWriter w(path, header(n));
    for (std::size_t k = 0; k < 4; ++k) write_sample(w, n, k);
  }
  // 2^40 samples claimed: reading them all would take 8 TB per series.
  const std::string cmd =
      "/usr/bin/python3 -c \"import sys, h5py; f = h5py.File(sys.argv[1], 'r+'); "
      "big = 2**40; "
      "gs = ['particles/all/' + g for g in ('position', 'velocity', 'aggregate')] + "
      "['observables/' + g for g in ('n_p', 'n_p2', 'n_aggregates', 'largest_aggregate')]; "
      "[f[g + '/' + d].resize(big, axis=0) for g in gs for d in ('step', 'time', 'value')]; "
      "f['parameters/committed'][...] = [big, big]; "
      "f['parameters'].attrs['samples'] = big; f['parameters'].attrs['frames'] = big; "
      "f.close()\" " +
      path;
  REQUIRE(std::system(cmd.c_str()) == 0);
  TrajectoryReader r(path);
  CHECK(r.frames() == 4);
  // The scalar series store whole chunks of 1024 samples: what lies past the
  // fourth is the fill value, read without harm.
  CHECK(r.samples() == 1024);
  CHECK(r.frame_steps().size() == 4);
  CHECK(r.observable("n_p").size() == 1024);
}

TEST_CASE("a trajectory being written cannot be replaced or continued by a second writer") {
  TempDir dir;
  const std::string path = dir.sub("trajectory.h5");
  TrajectoryWriter w(path, header(3));
  write_sample(w, 3, 0);
  CHECK_THROWS_WITH_AS(TrajectoryWriter(path, header(3)), doctest::Contains(path.c_str()), Error);
  CHECK_THROWS_AS(TrajectoryWriter::reopen(path, 1, 1), Error);
  write_sample(w, 3, 1);
  w.close();
  TrajectoryReader r(path);
  CHECK(r.samples() == 2);
  check_samples(r, 3);
}
