// coagulum pec: the critical Peclet number by bisection (framework/app/pec.hpp).
#include <doctest/doctest.h>

#include <array>
#include <cstdio>
#include <memory>

#include "framework/api/error.hpp"
#include "framework/app/pec.hpp"
#include "tests/collision_body.hpp"
#include "tests/support.hpp"

using namespace coagulum;

TEST_CASE("pec at the two_particles defaults lands within 0.5 % of the energy prediction") {
  // The default integrator of the scenario (verlet, dt = 1e-11 s), the
  // bisection to 1e-4 of `coagulum pec`.
  const Scenario sc = load_scenario(test::source_path("scenarios/two_particles.yaml"));
  const PecResult r = find_pec(sc);
  MESSAGE("Pe_c = " << r.Pe_c << ", theory " << r.Pe_c_theory << ", rel error " << r.rel_error
                    << ", " << r.rhs_evaluations << " rhs evaluations, " << r.wall_s << " s");
  CHECK(r.Pe_c_theory == doctest::Approx(8.7576).epsilon(1e-4));
  CHECK(r.rel_error < 5e-3);
  CHECK(r.hi - r.lo <= 1e-4 * r.Pe_c);
  // The dynamics agree with the prediction to far better than the bracket.
  CHECK(r.lo <= r.Pe_c_theory);
  CHECK(r.Pe_c_theory <= r.hi);
  CHECK(r.bisections > 0);
  CHECK(r.rhs_evaluations > 0);
}

TEST_CASE("a single collision is captured above the prediction and rebounds below it") {
  const Scenario sc = test::collision_scenario("{kind: verlet, dt: 1e-11}");
  const double th = pec_theory(sc);
  const Trial below = collide(sc, 0.97 * th), above = collide(sc, 1.03 * th);
  CHECK(below.outcome == Outcome::rebound);
  CHECK(above.outcome == Outcome::capture);
  CHECK(below.steps > 0);
  CHECK(above.t_decided > 0);
}

TEST_CASE("Figure 2 corners: Pe_c within 1 % of the prediction") {
  // R_p = 25 and 200 nm at psi0 = -30 and -50 mV, shortened: vdw cut at 30 nm.
  for (const char* R : {"25e-9", "200e-9"})
    for (const char* psi : {"-0.03", "-0.05"}) {
      CAPTURE(R);
      CAPTURE(psi);
      const PecResult r = test::short_pec(
          "{kind: verlet, dt: 1e-11}",
          {std::string("material.R_p=") + R, std::string("interactions.edl.psi0=") + psi});
      CHECK(r.rel_error < 1e-2);
    }
}

TEST_CASE("pec refuses what it cannot decide") {
  SUBCASE("a domain other than free") {
    const Scenario sc = load_scenario(test::source_path("scenarios/quickstart.yaml"));
    CHECK_THROWS_WITH_AS(find_pec(sc), doctest::Contains("free"), Error);
  }
  SUBCASE("no barrier") {
    CHECK_THROWS_WITH_AS(find_pec(test::collision_scenario("{kind: verlet, dt: 1e-11}",
                                                           {"interactions.edl.kappa_inv=0.3e-9"})),
                         doctest::Contains("no barrier"), Error);
  }
  SUBCASE("h0 inside the interaction range") {
    CHECK_THROWS_WITH_AS(
        find_pec(test::collision_scenario("{kind: verlet, dt: 1e-11}", {"domain.h0=20e-9"})),
        doctest::Contains("h0"), Error);
  }
  SUBCASE("no dissipation in contact: nothing is ever captured") {
    CHECK_THROWS_WITH_AS(find_pec(test::collision_scenario("{kind: verlet, dt: 1e-11}", {}, false)),
                         doctest::Contains("no capture"), Error);
  }
  SUBCASE("a trial that is not decided in time") {
    PecOptions opt;
    opt.t_max = 1e-8;
    CHECK_THROWS_WITH_AS(find_pec(test::collision_scenario("{kind: verlet, dt: 1e-11}"), opt),
                         doctest::Contains("neither"), Error);
  }
  SUBCASE("bad options") {
    PecOptions opt;
    opt.rel_tol = 0;
    CHECK_THROWS_AS(find_pec(test::collision_scenario("{kind: verlet, dt: 1e-11}"), opt), Error);
  }
}

TEST_CASE("coagulum pec prints the report") {
  const std::string cmd = std::string(COAGULUM_EXE) + " pec " +
                          test::source_path("scenarios/two_particles.yaml") +
                          " --tol 1e-2 --set 'integrator={kind: adams}' 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  REQUIRE(p);
  std::string out;
  std::array<char, 256> buf{};
  while (fgets(buf.data(), buf.size(), p.get())) out += buf.data();
  for (const char* key :
       {"Pe_c: ", "Pe_c_theory: 8.757584", "rel_error: ", "rhs_evaluations: ", "wall_s: ",
        "bisections: ", "integrator: adams", "theory_in_bracket: true"}) {
    CAPTURE(key);
    CHECK(out.find(key) != std::string::npos);
  }
}
