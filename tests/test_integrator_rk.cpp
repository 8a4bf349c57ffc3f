// rk (rk4 and dopri5) under the shared collision body (tests/collision_body.hpp).
//
// Targets. rk4 at dt = 1e-11 s (measured through contact: max |dE|/E0 6e-4):
// like every fixed-step scheme its error is set by dt omega at the JKR join,
// so its extremes run with max_dt_omega = 0.1 and either meet the targets or
// are refused. dopri5 at its defaults (rtol = atol = 1e-9; measured: at most
// 2.4e-5 over the default and extreme scenes) and at rtol = atol = 1e-6
// (1.2e-4): error control resolves the join, so no refusal is expected.
#include "tests/collision_body.hpp"

using namespace coagulum;
using test::Targets;

namespace {
Targets rk4_targets() {
  Targets t;
  t.energy = 1e-3;
  t.pec = 3e-3;
  t.times = 1e-3;
  t.momentum = 1e-9;
  return t;
}
Targets dopri5_targets(double energy, double times, double momentum) {
  Targets t;
  t.energy = energy;
  t.pec = 3e-3;
  t.times = times;
  t.momentum = momentum;
  return t;
}
}  // namespace

TEST_CASE("rk4 at dt = 1e-11 s passes the collision body") {
  test::collision_body("{kind: rk, method: rk4, dt: 1e-11}", rk4_targets());
}
TEST_CASE("rk4 at the extremes meets its targets or refuses") {
  test::at_extremes("{kind: rk, method: rk4, dt: 1e-11, max_dt_omega: 0.1}", rk4_targets());
}
TEST_CASE("rk4 refuses a step beyond its stability limit") {
  CHECK_THROWS_WITH_AS(test::conservative_bounce("{kind: rk, method: rk4, dt: 1e-9}", {}),
                       doctest::Contains("stability"), Error);
}

TEST_CASE("dopri5 at the default tolerances passes the collision body") {
  test::collision_body("{kind: rk}", dopri5_targets(1e-4, 1e-6, 1e-9));
}
TEST_CASE("dopri5 at rtol = atol = 1e-6 passes the collision body") {
  test::collision_body("{kind: rk, method: dopri5, rtol: 1e-6, atol: 1e-6}",
                       dopri5_targets(1e-3, 1e-4, 1e-6));
}
TEST_CASE("dopri5 at the extremes meets its targets or refuses") {
  test::at_extremes("{kind: rk}", dopri5_targets(1e-4, 1e-6, 1e-9));
}
TEST_CASE("dopri5 with a loose dt_max still meets its targets or refuses") {
  test::at_extremes("{kind: rk, dt_max: 1e-6}", dopri5_targets(1e-4, 1e-4, 1e-9));
}
TEST_CASE("dopri5 stops with an error when the step collapses") {
  // Tolerances below what the contact entry (a jump in the damping force) can
  // be resolved to within dt_min.
  CHECK_THROWS_WITH_AS(test::short_pec("{kind: rk, rtol: 1e-14, atol: 1e-14, dt_min: 1e-15}", {}),
                       doctest::Contains("step"), Error);
}
TEST_CASE("dopri5 restarts from a scene changed between calls") {
  CHECK(test::restart_on_change("{kind: rk}") < 1e-7);
}
