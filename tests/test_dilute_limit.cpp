// The 3D dilute limit pair by pair (MODEL.md §8, docs/results.md "The dilute
// limit"): a dilute suspension under bulk shear with the van der Waals
// attraction alone (scenarios/dilute_vdw_3d.yaml in a smaller cell, 917
// spheres at phi = 0.02, G = 4e5 s^-1, 4 us) is run, and every new doublet of
// two singles it forms must be one that the two-body trajectory equations
// predict from the pair's separation in the first frame, integrated
// independently of the simulator (scripts/pairing_rate --predict, with the
// dynamics of scripts/two_body_capture: overdamped relative motion,
// free-draining Stokes drag, the shifted vdW force). A pairing the reference
// does not predict would be a difference of the pair physics (or a many-body
// effect, which at this dilution the full runs show to be absent: 0 of 1912).
// The capture time must match to about the frame interval (50 ns): the
// observed time is the first frame at which the pair is bonded.
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <string>

#include "framework/app/run.hpp"
#include "framework/config/scenario.hpp"
#include "tests/run_support.hpp"
#include "tests/support.hpp"

using namespace coagulum;

TEST_CASE(
    "dilute limit: every pairing of a dilute vdW suspension is a predicted two-body capture") {
  test::TempDir dir;
  const Scenario sc = load_scenario(test::source_path("scenarios/dilute_vdw_3d.yaml"),
                                    {"domain.L=4e-6", "domain.H=1.5e-6", "domain.W=4e-6",
                                     "run.t_end=4e-6", "run.sample_dt=5e-8"});
  run_scenario(sc, test::options(dir.sub("run")));
  const std::string json = dir.sub("pairing.json");
  const std::string cmd = fmt::format(
      "/usr/bin/python3 {}/scripts/pairing_rate {} --window 0 4e-6 --predict --json {} "
      ">/dev/null",
      COAGULUM_SOURCE_DIR, dir.sub("run/trajectory.h5"), json);
  REQUIRE(std::system(cmd.c_str()) == 0);
  const YAML::Node r = YAML::LoadFile(json);
  const int observed = r["pairings"].as<int>();
  MESSAGE("pairings " << observed << ", predicted in the window "
                      << r["predicted_in_window"].as<int>() << ", observed and predicted "
                      << r["observed_and_predicted"].as<int>() << ", median lag "
                      << r["lag_median_s"].as<double>() << " s");
  // Enough pairings for the check to mean something (about 35 are expected).
  CHECK(observed >= 15);
  CHECK(r["observed_not_predicted"].as<int>() == 0);
  CHECK(r["observed_and_predicted"].as<int>() == observed);
  // Detected at the first frame after the capture: on average half a frame
  // interval late.
  CHECK(r["lag_median_s"].as<double>() >= 0);
  CHECK(r["lag_median_s"].as<double>() <= 5e-8);
}
