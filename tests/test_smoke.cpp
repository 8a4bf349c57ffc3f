#include <doctest/doctest.h>

#include "tests/support.hpp"

using namespace coagulum;

TEST_CASE("the two-particle scenario builds and its barrier is where MODEL.md puts it") {
  const Scenario sc = load_scenario(test::source_path("scenarios/two_particles.yaml"));
  auto scene = Scene::build(compose(sc), false);
  const Barrier b = scene->profile().barrier();
  CHECK(b.exists);
  CHECK(b.U / sc.medium.kT() == doctest::Approx(17.5).epsilon(0.01));
}
