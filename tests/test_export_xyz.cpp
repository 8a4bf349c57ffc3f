// scripts/export_xyz: a run's trajectory written as extended XYZ (for OVITO,
// docs/export.md), checked by tests/export/check_xyz.py, which reads the
// format with its own parser and compares every frame with h5py's reading of
// the trajectory: atom count, Lattice (the box edges), pbc (the boundary
// attribute), Properties, Time, Step, positions, velocities, aggregates and
// spins exactly (the exporter writes the shortest text of each double), the
// frames of --frames and --every, the scaling of --unit; and MDAnalysis' XYZ
// reader getting the same positions (as float32).
//
// --wrap: copies of the trajectories with positions moved by whole periods
// (x by n L, z by p W; in a Lees-Edwards run y by m H with x by m Delta and
// v_x by m G H, the image's velocity) come back into the cell, equal to the
// stored positions to within 1e-12 of the cell edge (and to the stored
// velocities within 1e-12 G H); the Lees-Edwards offset Delta is computed from the scenario when
// the file has none (which the exporter says), and read from
// /observables/lees_edwards_offset when it has one (a copy whose offsets are
// not the scenario's: computing them would fail the check).
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "framework/app/run.hpp"
#include "framework/config/scenario.hpp"
#include "tests/cli.hpp"
#include "tests/run_support.hpp"
#include "tests/support.hpp"

using namespace coagulum;

namespace {

using Shell = test::Cli;

Shell exporter(const std::string& args) {
  return test::shell("PYTHONWARNINGS=ignore scripts/export_xyz " + args);
}
Shell checker(const std::string& args) {
  return test::shell("PYTHONWARNINGS=ignore tests/export/check_xyz.py " + args);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every frame (and MDAnalysis' reading); frames 1 to 13, every third, in nm;
// with --wrap, the stored positions (in the cell along x and z) unchanged and
// a copy moved by whole periods brought back.
void check_exports(const test::TempDir& dir, const std::string& traj) {
  const std::string all = dir.sub("all.xyz"), some = dir.sub("some.xyz");
  Shell r = exporter(fmt::format("'{}' -o '{}'", traj, all));
  REQUIRE_MESSAGE(r.status == 0, r.out);
  r = checker(fmt::format("check '{}' '{}' --mdanalysis", all, traj));
  CHECK_MESSAGE(r.status == 0, r.out);

  r = exporter(fmt::format("'{}' -o '{}' --frames 1:14 --every 3 --unit nm", traj, some));
  REQUIRE_MESSAGE(r.status == 0, r.out);
  r = checker(fmt::format("check '{}' '{}' --frames 1:14 --every 3 --unit nm", some, traj));
  CHECK_MESSAGE(r.status == 0, r.out);
  // The checker can fail: the selection read as all frames.
  CHECK(checker(fmt::format("check '{}' '{}' --unit nm", some, traj)).status != 0);

  const std::string wrapped = dir.sub("wrapped.xyz");
  r = exporter(fmt::format("'{}' -o '{}' --wrap", traj, wrapped));
  REQUIRE_MESSAGE(r.status == 0, r.out);
  r = checker(fmt::format("check '{}' '{}' --wrap", wrapped, traj));
  CHECK_MESSAGE(r.status == 0, r.out);

  const std::string moved = dir.sub("moved.h5"), moved_xyz = dir.sub("moved.xyz");
  r = checker(fmt::format("displace '{}' '{}'", traj, moved));
  REQUIRE_MESSAGE(r.status == 0, r.out);
  r = exporter(fmt::format("'{}' -o '{}' --wrap --unit um", moved, moved_xyz));
  REQUIRE_MESSAGE(r.status == 0, r.out);
  r = checker(fmt::format("check '{}' '{}' --wrap --unit um", moved_xyz, traj));
  CHECK_MESSAGE(r.status == 0, r.out);
  // Without --wrap the moved positions are written as they are: not the run's.
  r = exporter(fmt::format("'{}' -o '{}' --overwrite", moved, moved_xyz));
  REQUIRE_MESSAGE(r.status == 0, r.out);
  CHECK(checker(fmt::format("check '{}' '{}'", moved_xyz, traj)).status != 0);
}

}  // namespace

TEST_CASE("export_xyz writes a 2D trajectory as extended XYZ that h5py and MDAnalysis agree with") {
  test::TempDir dir;
  run_scenario(test::tiny(), test::options(dir.sub("run")));
  check_exports(dir, dir.sub("run/trajectory.h5"));
}

TEST_CASE("export_xyz writes a 3D trajectory as extended XYZ that h5py and MDAnalysis agree with") {
  test::TempDir dir;
  run_scenario(load_scenario(test::source_path("tests/scenarios/tiny_3d.yaml")),
               test::options(dir.sub("run")));
  check_exports(dir, dir.sub("run/trajectory.h5"));
}

TEST_CASE("export_xyz --wrap folds a Lees-Edwards run with the file's offset or the scenario's") {
  test::TempDir dir;
  run_scenario(load_scenario(test::source_path("tests/scenarios/tiny_3d.yaml"),
                             {"domain.kind=lees_edwards_3d", "domain.G=1e7"}),
               test::options(dir.sub("run")));
  const std::string traj = dir.sub("run/trajectory.h5");
  Shell r = exporter(fmt::format("'{}' -o '{}'", traj, dir.sub("plain.xyz")));
  REQUIRE_MESSAGE(r.status == 0, r.out);
  r = checker(fmt::format("check '{}' '{}'", dir.sub("plain.xyz"), traj));
  CHECK_MESSAGE(r.status == 0, r.out);
  // The run's file holds its offsets: --wrap takes them.
  r = exporter(fmt::format("'{}' -o '{}' --wrap", traj, dir.sub("wrapped.xyz")));
  REQUIRE_MESSAGE(r.status == 0, r.out);
  CHECK(r.out.find("fmod(G H t, L)") == std::string::npos);
  r = checker(fmt::format("check '{}' '{}' --wrap", dir.sub("wrapped.xyz"), traj));
  CHECK_MESSAGE(r.status == 0, r.out);

  // No offset in the file (a copy without them): computed as fmod(G H t, L),
  // and said so.
  const std::string moved = dir.sub("moved.h5"), moved_xyz = dir.sub("moved.xyz");
  r = checker(fmt::format("displace '{}' '{}'", traj, moved));
  REQUIRE_MESSAGE(r.status == 0, r.out);
  r = exporter(fmt::format("'{}' -o '{}' --wrap", moved, moved_xyz));
  REQUIRE_MESSAGE(r.status == 0, r.out);
  CHECK(r.out.find("fmod(G H t, L)") != std::string::npos);
  r = checker(fmt::format("check '{}' '{}' --wrap", moved_xyz, traj));
  CHECK_MESSAGE(r.status == 0, r.out);

  // Offsets in the file, other than the scenario's: those are taken.
  const std::string stored = dir.sub("stored.h5"), stored_xyz = dir.sub("stored.xyz");
  r = checker(fmt::format("displace '{}' '{}' --offset-dataset", traj, stored));
  REQUIRE_MESSAGE(r.status == 0, r.out);
  r = exporter(fmt::format("'{}' -o '{}' --wrap --unit nm", stored, stored_xyz));
  REQUIRE_MESSAGE(r.status == 0, r.out);
  CHECK(r.out.find("fmod(G H t, L)") == std::string::npos);
  r = checker(fmt::format("check '{}' '{}' --wrap --unit nm", stored_xyz, traj));
  CHECK_MESSAGE(r.status == 0, r.out);
}

TEST_CASE("export_xyz keeps an existing output and names the file and the dataset it misses") {
  test::TempDir dir;
  run_scenario(test::tiny({"run.t_end=4e-9"}), test::options(dir.sub("run")));
  const std::string traj = dir.sub("run/trajectory.h5"), out = dir.sub("out.xyz");
  { std::ofstream(out) << "kept\n"; }
  Shell r = exporter(fmt::format("'{}' -o '{}'", traj, out));
  CHECK(r.status == 1);
  CHECK(r.out.find(out + ": exists; give --overwrite") != std::string::npos);
  CHECK(slurp(out) == "kept\n");
  r = exporter(fmt::format("'{}' -o '{}' --overwrite", traj, out));
  REQUIRE_MESSAGE(r.status == 0, r.out);
  r = checker(fmt::format("check '{}' '{}'", out, traj));
  CHECK_MESSAGE(r.status == 0, r.out);

  // Default output: beside the trajectory.
  r = exporter(fmt::format("'{}'", traj));
  REQUIRE_MESSAGE(r.status == 0, r.out);
  CHECK(std::filesystem::exists(dir.sub("run/trajectory.xyz")));

  for (const std::string dataset : {"/particles/all/velocity/value", "/parameters/scenario_yaml",
                                    "/particles/all/box/edges/value"}) {
    CAPTURE(dataset);
    const std::string copy = dir.sub("stripped.h5");
    std::filesystem::remove(copy);
    r = checker(fmt::format("strip '{}' '{}' '{}'", traj, dataset, copy));
    REQUIRE_MESSAGE(r.status == 0, r.out);
    r = exporter(fmt::format("'{}' -o '{}'", copy, dir.sub("stripped.xyz")));
    CHECK(r.status == 1);
    CHECK_MESSAGE(r.out.find(copy + ": no dataset " + dataset) != std::string::npos, r.out);
    CHECK(!std::filesystem::exists(dir.sub("stripped.xyz")));
  }
  r = exporter(fmt::format("'{}' -o '{}'", dir.sub("none.h5"), dir.sub("none.xyz")));
  CHECK(r.status == 1);
  CHECK(r.out.find(dir.sub("none.h5") + ": no such file") != std::string::npos);
}
