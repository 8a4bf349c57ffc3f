// hydration_wall (MODEL.md §3.7, eq 20): the term against the mpmath
// reference, its stiffness at contact, and its action on both walls of a scene.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>

#include "framework/api/registry.hpp"
#include "framework/engine/scene.hpp"
#include "tests/reference/reference_csv.hpp"
#include "tests/support.hpp"

using namespace coagulum;
namespace ref = coagulum::test::reference;

namespace {

// At the schema defaults (F0 = 2e8 N m^-2, delta0 = 3e-10 m) and R_p = 50 nm.
std::unique_ptr<WallTerm> make_wall(double F0 = 2e8, double delta0 = 3e-10) {
  Params p = Params::defaults(Registry::global().find("hydration_wall")->schema);
  p.set("F0", F0);
  p.set("delta0", delta0);
  return Registry::global().make<WallTerm>("hydration_wall", p, Medium{});
}

// Tolerance: eq 20 is a product and one exp of a non-positive argument, a few
// ulps in double; 1e-12 leaves ample margin and catches any wrong factor.
constexpr double rtol = 1e-12;

}  // namespace

TEST_CASE("hydration_wall: U and F of eq 20 match the mpmath reference") {
  const auto w = make_wall();
  const ref::Table t("terms.csv");
  int n = 0;
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (t.text(r, "term") != "hydration_wall") continue;
    const double H = t.num(r, "h");
    CAPTURE(H);
    CHECK(ref::near(w->energy(H), t.num(r, "U"), rtol));
    CHECK(ref::near(w->force(H), t.num(r, "F"), rtol));
    ++n;
  }
  CHECK(n >= 10);
}

TEST_CASE("hydration_wall: F/delta0 at H = 0 is pi R_p F0 = 31.4 N/m (MODEL.md §3.7: 31 N/m)") {
  const auto w = make_wall();
  const double delta0 = 3e-10;
  const double k0 = w->force(0) / delta0;
  CHECK(ref::near(w->force(0), ref::constant("F_wall_0"), rtol));
  CHECK(ref::near(k0, ref::constant("wall_stiffness_0"), rtol));
  CHECK(ref::near(k0, 3.14159265358979323846 * 50e-9 * 2e8, rtol));
  // MODEL.md quotes the stiffness to two digits.
  CHECK(std::fabs(k0 - 31) < 0.5);
  // The exponential's stiffness is F/delta0 at every gap: |dF/dH| = F/delta0.
  const double s = 1e-4 * delta0;
  const double dF = (w->force(s) - w->force(-s)) / (2 * s);
  CHECK(-dF == doctest::Approx(k0).epsilon(1e-7));
}

TEST_CASE("hydration_wall: U = F delta0 - and F0 - delta0 enter as eq 20 says") {
  const auto w = make_wall();
  const auto w2 = make_wall(4e8, 3e-10), w3 = make_wall(2e8, 6e-10);
  for (double H : {0.0, 0.3e-9, 1e-9, 5e-9}) {
    CAPTURE(H);
    CHECK(w->energy(H) == doctest::Approx(w->force(H) * 3e-10).epsilon(1e-14));
    CHECK(w2->force(H) == doctest::Approx(2 * w->force(H)).epsilon(1e-14));
    // F = pi R F0 delta0 exp(-H/delta0): doubling delta0 doubles the prefactor.
    CHECK(w3->force(H) == doctest::Approx(2 * w->force(0) * std::exp(-H / 6e-10)).epsilon(1e-13));
  }
}

TEST_CASE("hydration_wall: beyond its range the term is negligible") {
  const auto w = make_wall();
  CHECK(w->range() > 0);
  CHECK(w->force(w->range()) < 1e-20 * w->force(0));
  CHECK(w->energy(w->range()) < 1e-20 * w->energy(0));
}

TEST_CASE("hydration_wall: in a shear cell it pushes a particle away from each wall - no torque") {
  auto scene = test::scene_from(R"(scenario: wall_test
material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }
fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
domain:   { kind: shear_cell_2d, L: 2e-6, phi: 0.01, G: 0 }
interactions:
  hydration_wall: { F0: 2e8, delta0: 3e-10 }
)");
  const double R = 50e-9, H_top = 1e-6;  // the top wall sits at L/2
  State s;
  s.resize(3);
  const double H1 = 0.3e-9, H2 = 1e-9;
  s.x << 0.2e-6, 0.8e-6, 1.4e-6;
  s.y << R + H1, H_top - R - H2, 0.5e-6;  // near the bottom, near the top, in the middle
  Forces f;
  scene->compute(s, nullptr, f, nullptr);
  const double F1 = make_wall()->force(H1), F2 = make_wall()->force(H2);
  // The scene forms the gaps from y with a rounding of ~1e-16 y (up to ~1e-22 m
  // at the top wall), which moves F by dH/delta0 < 1e-12 relative.
  CHECK(f.fy[0] == doctest::Approx(F1).epsilon(1e-12));
  CHECK(f.fy[1] == doctest::Approx(-F2).epsilon(1e-12));
  CHECK(f.fy[2] == 0.0);
  for (int i = 0; i < 3; ++i) {
    CHECK(f.fx[i] == 0.0);
    CHECK(f.torque[i] == 0.0);
  }
  // The same values against the reference table (H = 0.3 nm and 1 nm are rows).
  const ref::Table t("terms.csv");
  int n = 0;
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (t.text(r, "term") != "hydration_wall") continue;
    if (t.num(r, "h") == H1) {
      CHECK(ref::near(f.fy[0], t.num(r, "F"), 1e-12));
      ++n;
    }
    if (t.num(r, "h") == H2) {
      CHECK(ref::near(-f.fy[1], t.num(r, "F"), 1e-12));
      ++n;
    }
  }
  CHECK(n == 2);
  // Potential energy: the two wall gaps (both walls count for each particle).
  const double U = make_wall()->energy(H1) + make_wall()->energy(H2);
  CHECK(scene->potential_energy(s) == doctest::Approx(U).epsilon(1e-12));
}
