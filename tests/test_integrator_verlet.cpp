// verlet under the shared collision body (tests/collision_body.hpp).
//
// Targets (measured at dt = 1e-11 s, scenario defaults: max |dE|/E0 1.8e-3
// through contact, 7e-7 at the barrier; Pe_c within the bisection's 6e-4):
// a fixed-step scheme's energy error is set by dt omega at the stiffest point
// met (the vdW slope where JKR joins, whose kink costs O(dt^2) per crossing
// at any order), so the extremes run with the guard tightened to
// max_dt_omega = 0.1: each either meets the same targets or is refused.
#include "tests/collision_body.hpp"

using namespace coagulum;
using test::Targets;

namespace {
Targets targets() {
  Targets t;
  t.energy = 3e-3;
  t.pec = 3e-3;
  t.times = 1e-3;  // nm: many calls vs one put the steps on different grids
  t.momentum = 1e-9;
  return t;
}
}  // namespace

TEST_CASE("verlet at dt = 1e-11 s passes the collision body") {
  test::collision_body("{kind: verlet, dt: 1e-11}", targets());
}

TEST_CASE("verlet at the extremes meets its targets or refuses") {
  test::at_extremes("{kind: verlet, dt: 1e-11, max_dt_omega: 0.1}", targets());
}

TEST_CASE("verlet refuses a step beyond the stability limit - and beyond max_dt_omega") {
  // The default scene's fastest rate is 5.0e9 1/s (the vdW slope at h_x):
  // dt = 5e-10 s and 1e-9 s are past 2/omega = 4.0e-10 s.
  for (const char* dt : {"1e-9", "5e-10"}) {
    CAPTURE(dt);
    CHECK_THROWS_WITH_AS(
        test::conservative_bounce(std::string("{kind: verlet, dt: ") + dt + "}", {}),
        doctest::Contains("stability"), Error);
  }
  CHECK_THROWS_WITH_AS(
      test::conservative_bounce("{kind: verlet, dt: 1e-10, max_dt_omega: 0.1}", {}),
      doctest::Contains("max_dt_omega"), Error);
  // A scene stiffer than max_dt_omega allows is refused before it starts.
  CHECK_THROWS_WITH_AS(test::conservative_bounce("{kind: verlet, dt: 1e-11, max_dt_omega: 0.1}",
                                                 {"material.gamma=30e-3"}, true),
                       doctest::Contains("pair stiffness"), Error);
  // A hard collision compresses the contact beyond the static scan, where the
  // JKR branch is stiffer than anything the scan saw (E = 1 GPa, Pe = 20000: the
  // scan's rate is 5.0e9 1/s, dt omega = 0.050): caught while it happens.
  const Scenario sc = test::collision_scenario("{kind: verlet, dt: 1e-11, max_dt_omega: 0.055}",
                                               {"material.E=1e9"});
  CHECK_THROWS_WITH_AS(collide(sc, 20000), doctest::Contains("contact stiffness"), Error);
}
