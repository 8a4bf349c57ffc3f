// The trajectory's two formats: format 2 (3-component vectors, a 3-dimensional
// box, the angular velocities) as written now, and format 1 (2 components, a
// 2-dimensional box, no spins) as written before, which everything that reads
// trajectories still reads, and which a resumed run continues in its own
// format. tests/reference/format1_tiny holds a run of the tiny shear cell to
// t = 1e-8 s written by the program before format 2 (one thread).
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "framework/api/error.hpp"
#include "framework/app/initial.hpp"
#include "framework/app/run.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/io/h5md.hpp"
#include "tests/run_support.hpp"
#include "tests/support.hpp"

using namespace coagulum;
namespace fs = std::filesystem;

namespace {

using test::options;
using test::TempDir;
using test::tiny;

const std::string kFormat1 = std::string(COAGULUM_SOURCE_DIR) + "/tests/reference/format1_tiny";

// The format-1 run copied into `dir` (resuming writes to it).
std::string copy_format1(const TempDir& dir) {
  const std::string to = dir.sub("format1");
  fs::create_directories(to);
  for (const char* f : {"trajectory.h5", "checkpoint.h5"})
    fs::copy_file(kFormat1 + "/" + f, to + "/" + f);
  return to;
}

// Frames [0, frames) of two trajectories, bit for bit: positions,
// velocities, aggregates, steps and times; and the observables.
void check_same_frames(const TrajectoryReader& a, const TrajectoryReader& b, std::size_t frames) {
  REQUIRE(a.frames() >= frames);
  REQUIRE(b.frames() >= frames);
  REQUIRE(a.particles() == b.particles());
  const auto as = a.frame_steps(), bs = b.frame_steps();
  const auto at = a.frame_times(), bt = b.frame_times();
  std::size_t differing = 0;
  Eigen::ArrayXd ax, ay, bx, by;
  for (std::size_t k = 0; k < frames; ++k) {
    differing += as[k] != bs[k];
    differing += at[k] != bt[k];
    a.positions(k, ax, ay);
    b.positions(k, bx, by);
    differing += (ax != bx).count() + (ay != by).count();
    a.velocities(k, ax, ay);
    b.velocities(k, bx, by);
    differing += (ax != bx).count() + (ay != by).count();
    differing += a.aggregates(k) != b.aggregates(k);
  }
  CHECK(differing == 0);
  for (const char* o : {"n_p", "n_p2", "n_aggregates", "largest_aggregate"}) {
    auto va = a.observable(o), vb = b.observable(o);
    const std::size_t n = std::min(va.size(), vb.size());
    CHECK(std::vector<std::int64_t>(va.begin(), va.begin() + static_cast<long>(n)) ==
          std::vector<std::int64_t>(vb.begin(), vb.begin() + static_cast<long>(n)));
  }
}

bool have_h5py() { return std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") == 0; }

}  // namespace

TEST_CASE("a trajectory of format 2 holds the spins and a 3-dimensional box of 2 R_p in z") {
  TempDir dir;
  const Scenario sc = tiny();
  run_scenario(sc, options(dir.sub("run")));
  const TrajectoryReader r(dir.sub("run/trajectory.h5"));
  CHECK(r.format_version() == 2);
  CHECK(r.model_dimension() == 2);
  CHECK(r.periodic_x());
  CHECK(r.Lx() == 1.5e-6);
  CHECK(r.Ly() == doctest::Approx(0.75e-6).epsilon(1e-12));  // area / L
  CHECK(r.Lz() == 2 * 50e-9);
  REQUIRE(r.has_spins());
  REQUIRE(r.frames() == 16);
  // The last frame is the state at t_end, which the final checkpoint holds
  // (unwrapped: compare the spins and velocities, which are not wrapped).
  const Checkpoint c = read_checkpoint(dir.sub("run/checkpoint.h5"));
  Eigen::ArrayXd omega, vx, vy;
  r.spins(15, omega);
  r.velocities(15, vx, vy);
  CHECK((omega == c.state.omega).all());
  CHECK((vx == c.state.vx).all());
  CHECK((vy == c.state.vy).all());
  CHECK_THROWS_AS(r.spins(16, omega), Error);
}

TEST_CASE("a trajectory of format 1 reads - and a run resumed from it continues in format 1") {
  TempDir dir;
  const std::string old_dir = copy_format1(dir);
  {
    const TrajectoryReader r(old_dir + "/trajectory.h5");
    CHECK(r.format_version() == 1);
    CHECK(r.model_dimension() == 2);
    CHECK_FALSE(r.has_spins());
    CHECK(r.particles() == 57);
    CHECK(r.frames() == 6);
    CHECK(r.samples() == 6);
    CHECK(r.periodic_x());
    CHECK(r.Lx() == 1.5e-6);
    CHECK(r.Ly() == doctest::Approx(0.75e-6).epsilon(1e-12));  // area / L
    CHECK(r.Lz() == 0);
    Eigen::ArrayXd omega;
    CHECK_THROWS_WITH_AS(r.spins(0, omega), doctest::Contains("no angular velocities"), Error);
  }
  // Extended to the tiny scene's t_end: the old file grows in its format.
  const RunResult resumed = run_scenario(tiny(), options(old_dir, true));
  CHECK(resumed.complete);
  run_scenario(tiny(), options(dir.sub("fresh")));
  const TrajectoryReader old_r(old_dir + "/trajectory.h5");
  const TrajectoryReader new_r(dir.sub("fresh/trajectory.h5"));
  CHECK(old_r.format_version() == 1);
  CHECK_FALSE(old_r.has_spins());
  CHECK(old_r.frames() == 16);
  CHECK(old_r.samples() == 16);
  CHECK(new_r.format_version() == 2);
  // The dynamics did not change: the frames written before format 2, and
  // those the resumed run appended in format 1, are the fresh run's.
  check_same_frames(old_r, new_r, 16);
}

TEST_CASE("initial: kind file takes the spins of a frame with its velocities") {
  TempDir dir;
  run_scenario(tiny(), options(dir.sub("run")));
  const std::string traj = dir.sub("run/trajectory.h5");
  const Checkpoint c = read_checkpoint(dir.sub("run/checkpoint.h5"));
  const Scenario sc = parse_scenario(
      std::string(test::kTiny) +
          fmt::format("initial: {{ kind: file, file: '{}', velocities: file, min_gap: 0 }}\n",
                      traj),
      "<next>");
  const auto scene = build_scene(sc, compose(sc));
  CHECK((scene->state.omega == c.state.omega).all());
  CHECK((scene->state.vx == c.state.vx).all());

  // A file of format 1 has no spins: those of the fluid, as from a CSV without them.
  const std::string old_traj = kFormat1 + "/trajectory.h5";
  const Scenario old_sc = parse_scenario(
      std::string(test::kTiny) +
          fmt::format("initial: {{ kind: file, file: '{}', velocities: file, min_gap: 0 }}\n",
                      old_traj),
      "<old>");
  const auto old_scene = build_scene(old_sc, compose(old_sc));
  const Checkpoint oc = read_checkpoint(kFormat1 + "/checkpoint.h5");
  CHECK((old_scene->state.vx == oc.state.vx).all());
  CHECK((old_scene->state.omega == old_scene->domain().fluid_rotation()).all());
  CHECK_FALSE((oc.state.omega == old_scene->domain().fluid_rotation()).all());
}

TEST_CASE("the scripts read both formats - scripts/snapshots' Trajectory") {
  if (!have_h5py()) {
    MESSAGE("no /usr/bin/python3 with h5py: skipped");
    return;
  }
  TempDir dir;
  run_scenario(tiny(), options(dir.sub("run")));
  const std::string script = dir.sub("check.py");
  std::ofstream(script) << R"(import sys, importlib.machinery, importlib.util, h5py, numpy as np
loader = importlib.machinery.SourceFileLoader("snap", sys.argv[1] + "/scripts/snapshots")
spec = importlib.util.spec_from_loader("snap", loader)
snap = importlib.util.module_from_spec(spec)
loader.exec_module(snap)
for path, components, frames in [(sys.argv[2], 3, 16), (sys.argv[3], 2, 6)]:
    t = snap.Trajectory(path)
    assert (t.N, t.n_frames, t.periodic) == (57, frames, True), (path, t.N, t.n_frames)
    assert t.L == 1.5e-6 and abs(t.H - 0.75e-6) < 1e-18, (t.L, t.H)
    xy, labels = t.frame(frames - 1)
    with h5py.File(path, "r") as f:
        v = f["particles/all/position/value"]
        assert v.shape[2] == components
        assert (xy == v[frames - 1][:, :2]).all()
    assert xy.shape == (57, 2) and labels.shape == (57,)
print("ok")
)";
  const std::string cmd = fmt::format("/usr/bin/python3 {} {} {} {}", script, COAGULUM_SOURCE_DIR,
                                      dir.sub("run/trajectory.h5"), kFormat1 + "/trajectory.h5");
  CHECK(std::system(cmd.c_str()) == 0);
}
