// The trajectory opened by the ecosystem's reader: MDAnalysis (Debian's
// python3-mdanalysis, which scripts/setup installs) loads a 2D run's
// trajectory.h5 as it is, and what it reads (atoms, frames, positions,
// velocities, box, times) is what h5py reads of the same file and what the
// scenario says of the box (tests/mdanalysis/open_trajectory.py).
//
// The 3D half: a 3D run's trajectory (tests/scenarios/tiny_3d.yaml), with real
// z, v_z and the box [L, H, W], read by the same script with the box taken
// from that scenario.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cstdlib>
#include <string>

#include "framework/app/run.hpp"
#include "framework/config/scenario.hpp"
#include "tests/run_support.hpp"
#include "tests/support.hpp"

using namespace coagulum;

TEST_CASE(
    "MDAnalysis opens a 2D trajectory - atoms - frames - positions and box as h5py reads them") {
  // Not skipped where MDAnalysis is missing: the project's setup installs it.
  if (std::system("/usr/bin/python3 -c 'import MDAnalysis' >/dev/null 2>&1") != 0)
    FAIL(
        "MDAnalysis is not installed for /usr/bin/python3: run scripts/setup "
        "(it installs Debian's python3-mdanalysis)");
  test::TempDir dir;
  run_scenario(test::tiny(), test::options(dir.sub("run")));
  const std::string cmd = fmt::format(
      "PYTHONWARNINGS=ignore /usr/bin/python3 {}/tests/mdanalysis/open_trajectory.py {} 57 16",
      COAGULUM_SOURCE_DIR, dir.sub("run/trajectory.h5"));
  CHECK(std::system(cmd.c_str()) == 0);
}

TEST_CASE(
    "MDAnalysis opens a 3D trajectory - positions with z - velocities and box as h5py reads them") {
  if (std::system("/usr/bin/python3 -c 'import MDAnalysis' >/dev/null 2>&1") != 0)
    FAIL(
        "MDAnalysis is not installed for /usr/bin/python3: run scripts/setup "
        "(it installs Debian's python3-mdanalysis)");
  test::TempDir dir;
  run_scenario(load_scenario(test::source_path("tests/scenarios/tiny_3d.yaml")),
               test::options(dir.sub("run")));
  // 138 spheres (phi L H W / (4/3 pi R_p^3) rounded), a frame every 2e-9 s to 3e-8 s.
  const std::string cmd = fmt::format(
      "PYTHONWARNINGS=ignore /usr/bin/python3 {}/tests/mdanalysis/open_trajectory.py {} 138 16",
      COAGULUM_SOURCE_DIR, dir.sub("run/trajectory.h5"));
  CHECK(std::system(cmd.c_str()) == 0);
}
