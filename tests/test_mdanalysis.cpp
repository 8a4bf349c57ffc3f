// The trajectory opened by the ecosystem's reader: MDAnalysis (Debian's
// python3-mdanalysis, which scripts/setup installs) loads a 2D run's
// trajectory.h5 as it is, and what it reads (atoms, frames, positions,
// velocities, box, times) is what h5py reads of the same file and what the
// scenario says of the box (tests/mdanalysis/open_trajectory.py).
//
// The 3D half (a 3D run's trajectory, with real z and a 3D box) belongs with
// the 3D engine: the same script checks it once a 3D scenario runs, with the
// box taken from that scenario.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cstdlib>
#include <string>

#include "framework/app/run.hpp"
#include "tests/run_support.hpp"
#include "tests/support.hpp"

using namespace coagulum;

TEST_CASE(
    "MDAnalysis opens a 2D trajectory - atoms, frames, positions and box as h5py reads them") {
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
