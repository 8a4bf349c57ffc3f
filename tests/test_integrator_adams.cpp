// adams under the shared collision body (tests/collision_body.hpp).
//
// Targets at the default tolerances (rtol = atol = 1e-9; measured: max
// |dE|/E0 at most 5.9e-5 over the default and extreme scenes, Pe_c within the
// bisection's 6e-4). Error control resolves the JKR join, so no refusal is
// expected at the extremes; a loose dt_max must not change that.
#include "tests/collision_body.hpp"

using namespace coagulum;
using test::Targets;

namespace {
Targets targets() {
  Targets t;
  t.energy = 3e-4;
  t.pec = 3e-3;
  t.times = 1e-4;
  t.momentum = 1e-6;
  return t;
}
}  // namespace

TEST_CASE("adams at the default tolerances passes the collision body") {
  test::collision_body("{kind: adams}", targets());
}
TEST_CASE("adams at max_order 5 passes the collision body") {
  test::collision_body("{kind: adams, max_order: 5}", targets());
}
TEST_CASE("adams at the extremes meets its targets or refuses") {
  test::at_extremes("{kind: adams}", targets());
}
TEST_CASE("adams with a loose dt_max still meets its targets or refuses") {
  test::at_extremes("{kind: adams, dt_max: 1e-6}", targets());
}
TEST_CASE("adams stops with an error when the step collapses") {
  CHECK_THROWS_WITH_AS(
      test::short_pec("{kind: adams, rtol: 1e-14, atol: 1e-14, dt_min: 1e-15}", {}),
      doctest::Contains("step"), Error);
}
TEST_CASE("adams restarts from a scene changed between calls") {
  CHECK(test::restart_on_change("{kind: adams}") < 1e-7);
}
