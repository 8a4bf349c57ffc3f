// jkr_shifted (MODEL.md §3.3-3.4): the JKR constants, the facts of the JKR
// curve, the join onto the force-shifted DLVO profile at F = -F_C, and the
// joined profile against the mpmath reference.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/scene.hpp"
#include "tests/reference/reference_csv.hpp"
#include "tests/support.hpp"

using namespace coagulum;
namespace ref = coagulum::test::reference;

namespace {

std::unique_ptr<Scene> two_particles() {
  return Scene::build(compose(load_scenario(test::source_path("scenarios/two_particles.yaml"))),
                      false);
}

// A scene whose only pair term is the contact model: JKR unshifted.
std::unique_ptr<Scene> contact_only() {
  return test::scene_from(R"(scenario: jkr_alone
material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }
fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
domain:   { kind: free, h0: 250e-9, Pe: 10 }
interactions:
  jkr_shifted: {}
)");
}

const double cbrt6 = std::cbrt(6.0), cbrt3 = std::cbrt(3.0);

// Tolerances. The JKR constants are closed forms (a few ulps): 1e-13. h_x is a
// Brent root to 1e-14 relative: 1e-12. The joined profile: 1e-12 relative, plus
// a floor for values that are small differences of larger parts (near the
// primary minimum F is a small difference of the two terms of eq 14; near h_x
// and the cutoffs U is a small difference of vdw, edl and the shift): the
// U_scale, F_scale columns of normal_profile.csv give the parts' magnitudes. A
// sum inherits its parts' errors: the raw energies are good to raw_rtol = 1e-12
// (test_vdw, test_edl), the raw forces and the JKR forms to a few ulps, hence
// floors of 1e-12 U_scale and 1e-14 (45 ulps) F_scale.
constexpr double const_rtol = 1e-13, root_rtol = 1e-12, rtol = 1e-12;
constexpr double U_floor = 1e-12, F_floor = 1e-14;

}  // namespace

TEST_CASE("jkr_shifted: a0 - delta_c - F_C (eqs 10 - 13 - 15) against the reference and MODEL.md") {
  const auto scene = two_particles();
  const ContactConstants& c = scene->profile().contact()->constants();
  CHECK(ref::near(c.R_star, ref::constant("R_star"), const_rtol));
  CHECK(ref::near(c.E_star, ref::constant("E_star"), const_rtol));
  CHECK(ref::near(c.a0, ref::constant("a0"), const_rtol));
  CHECK(ref::near(c.delta_c, ref::constant("delta_c"), const_rtol));
  CHECK(ref::near(c.F_C, ref::constant("F_C"), const_rtol));
  // MODEL.md §3.3, to the digits it quotes.
  CHECK(std::fabs(c.a0 - 13.65e-9) <= 0.005e-9);
  CHECK(std::fabs(c.delta_c - 2.051e-9) <= 0.0005e-9);
  CHECK(std::fabs(c.F_C - 7.069e-10) <= 0.0005e-10);
}

TEST_CASE("jkr_shifted: x_lim = 2^(-2/3) - delta(x_lim) = -3^(1/3)/3 delta_c - F there is -F_C") {
  const auto scene = two_particles();
  const ContactModel& cm = *scene->profile().contact();
  const ContactConstants& c = cm.constants();
  const double dc = ref::constant("delta_c"), FC = ref::constant("F_C");
  CHECK(ref::near(ref::constant("x_lim"), std::pow(2.0, -2.0 / 3.0), 1e-15));
  CHECK(ref::near(c.delta_lim, -cbrt3 / 3 * dc, const_rtol));
  CHECK(ref::near(c.delta_lim, ref::constant("delta_lim"), const_rtol));
  // At h = h_x the overlap is delta(x_lim), hence x = x_lim and F_ne = -F_C.
  const ContactGeom g = cm.geometry(c.h_x);
  CHECK(ref::near(g.delta, c.delta_lim, 1e-15));
  CHECK(ref::near(g.x, std::pow(2.0, -2.0 / 3.0), 1e-12));
  CHECK(ref::near(g.F_ne, -FC, 1e-13));
}

TEST_CASE("jkr_shifted: F_ne = 0 at x = 1 - where delta = (2/3) 6^(1/3) delta_c") {
  const auto scene = two_particles();
  const ContactModel& cm = *scene->profile().contact();
  const ContactConstants& c = cm.constants();
  const double dc = ref::constant("delta_c"), FC = ref::constant("F_C");
  // The h where delta = (2/3) 6^(1/3) delta_c on the shifted axis.
  const double h1 = c.h_x + c.delta_lim - 2.0 / 3.0 * cbrt6 * dc;
  const ContactGeom g = cm.geometry(h1);
  CHECK(ref::near(g.delta, 2.0 / 3.0 * cbrt6 * dc, 1e-13));
  CHECK(ref::near(g.x, 1.0, 1e-13));
  CHECK(std::fabs(g.F_ne) < 1e-12 * FC);
  CHECK(ref::near(g.a, ref::constant("a0"), 1e-13));
}

TEST_CASE("jkr_shifted: the smallest force on the joined profile is -F_C - at h_x") {
  const auto scene = two_particles();
  const NormalProfile& p = scene->profile();
  const double FC = ref::constant("F_C"), hx = ref::constant("h_x");
  double F_min = std::numeric_limits<double>::infinity(), h_min = 0;
  for (int k = 0; k <= 20000; ++k) {
    const double h = -4e-9 + 34e-9 * k / 20000;
    const double F = p.force(h);
    if (F < F_min) F_min = F, h_min = h;
  }
  CHECK(F_min >= -FC * (1 + 1e-13));
  CHECK(F_min <= -FC * (1 - 1e-5));  // grid step 1.7 pm: a point lies that close to h_x
  CHECK(std::fabs(h_min - hx) < 2e-12);
  // Nowhere below -F_C on the contact branch either, however close to h_x.
  for (double d : {1e-15, 1e-13, 1e-11, 1e-9}) CHECK(p.force(hx - d) >= -FC * (1 + 1e-13));
}

TEST_CASE(
    "jkr_shifted: h_x - the crossing F_DLVO = -F_C below the barrier - against the reference") {
  const auto scene = two_particles();
  const NormalProfile& p = scene->profile();
  const ContactConstants& c = p.contact()->constants();
  CHECK(ref::near(c.h_x, ref::constant("h_x"), root_rtol));
  CHECK(ref::near(p.h_x(), c.h_x, 0));
  CHECK(std::fabs(c.h_x - 0.250e-9) <= 0.0005e-9);  // MODEL.md: h_x ~ 0.250 nm
  // It is the largest crossing below the barrier: between h_x and the barrier
  // the non-contact force stays above -F_C.
  const Barrier b = p.barrier(true);
  REQUIRE(b.exists);
  CHECK(ref::near(b.h, ref::constant("h_at_U_max"), 1e-10));
  CHECK(ref::near(b.U, ref::constant("U_max"), 1e-12));
  for (int k = 1; k < 200; ++k) {
    const double h = c.h_x + (b.h - c.h_x) * k / 200;
    CHECK(p.noncontact_force(h) > -c.F_C);
  }
  CHECK(p.noncontact_force(0.9 * c.h_x) < -c.F_C);
}

TEST_CASE("jkr_shifted: F and U are continuous at h_x") {
  const auto scene = two_particles();
  const NormalProfile& p = scene->profile();
  const double hx = p.h_x(), FC = ref::constant("F_C");
  const double below = std::nextafter(hx, -1.0);
  CHECK(p.force(below) == doctest::Approx(-FC).epsilon(1e-12));
  CHECK(p.force(hx) == doctest::Approx(-FC).epsilon(1e-12));
  CHECK(std::fabs(p.force(below) - p.force(hx)) < 1e-12 * FC);
  // U(h_x) is a sum of vdw, edl and their shifts, whose parts are ~80 times larger.
  const double U_hx = ref::constant("U_at_h_x");
  const double U_hx_floor = U_floor * ref::constant("U_scale_at_h_x");
  CHECK(ref::near(p.energy(hx), U_hx, rtol, U_hx_floor));
  CHECK(ref::near(p.energy(below), U_hx, rtol, U_hx_floor));
  // Across h_x, U changes by F_C per unit of h (F = -F_C on both sides), up to
  // the round-off of the contact work (parts of order F_C delta_c).
  const double work_floor = F_floor * FC * ref::constant("delta_c");
  CHECK(std::fabs(p.energy(below) - p.energy(hx)) <= 1.5 * FC * (hx - below) + work_floor);
  for (double d : {1e-12, 1e-13}) {
    const double Ul = p.energy(hx - d), Ur = p.energy(hx + d);
    CHECK(std::fabs(Ul - Ur) <= 2.5 * FC * d + work_floor);
  }
}

TEST_CASE("jkr_shifted: the primary minimum sits at h_x - (2/3 6^(1/3) + 3^(1/3)/3) delta_c") {
  const auto scene = two_particles();
  const NormalProfile& p = scene->profile();
  const ContactConstants& c = p.contact()->constants();
  const double dc = ref::constant("delta_c");
  const double expect = ref::constant("h_x") - (2.0 / 3.0 * cbrt6 + cbrt3 / 3) * dc;
  CHECK(ref::near(c.h_primary_min, expect, root_rtol));
  CHECK(ref::near(c.h_primary_min, ref::constant("h_primary_min"), root_rtol));
  CHECK(std::fabs(c.h_primary_min - (-3.22e-9)) <= 0.005e-9);  // MODEL.md: -3.22 nm
  // F changes sign there: repulsive (compressed) below, attractive above.
  const double h0 = c.h_primary_min;
  for (double d : {1e-13, 1e-12, 1e-10}) {
    CAPTURE(d);
    CHECK(p.force(h0 - d) > 0);
    CHECK(p.force(h0 + d) < 0);
    CHECK(p.energy(h0 - d) > p.energy(h0));
    CHECK(p.energy(h0 + d) > p.energy(h0));
  }
  CHECK(ref::near(p.energy(h0), ref::constant("U_primary_min"), rtol));
}

TEST_CASE("jkr_shifted: the joined profile matches the mpmath reference from -3.5 nm to 210 nm") {
  const auto scene = two_particles();
  const NormalProfile& p = scene->profile();
  const ref::Table t("normal_profile.csv");
  int below = 0, above = 0;
  for (std::size_t r = 0; r < t.size(); ++r) {
    const double h = t.num(r, "h");
    CAPTURE(h);
    const double U = p.energy(h), F = p.force(h);
    CAPTURE(ref::rel_diff(U, t.num(r, "U")));
    CAPTURE(ref::rel_diff(F, t.num(r, "F")));
    CHECK(ref::near(U, t.num(r, "U"), rtol, U_floor * t.num(r, "U_scale")));
    CHECK(ref::near(F, t.num(r, "F"), rtol, F_floor * t.num(r, "F_scale")));
    (h < p.h_x() ? below : above)++;
  }
  CHECK(below >= 15);
  CHECK(above >= 30);
}

TEST_CASE(
    "jkr_shifted: contact geometry on the branch (delta - x - a - F_ne - k_N) against the "
    "reference") {
  const auto scene = two_particles();
  const ContactModel& cm = *scene->profile().contact();
  const double dc = ref::constant("delta_c"), FC = ref::constant("F_C");
  const double E_star = ref::constant("E_star");
  const ref::Table t("jkr_branch.csv");
  for (std::size_t r = 0; r < t.size(); ++r) {
    const double h = t.num(r, "h");
    CAPTURE(h);
    const ContactGeom g = cm.geometry(h);
    const double x = t.num(r, "x");
    // delta = delta_lim + (h_x - h) is a sum of lengths of order delta_c: its
    // round-off is a few ulps of delta_c, not of delta (which passes through 0).
    CHECK(ref::near(g.delta, t.num(r, "delta"), rtol, F_floor * dc));
    CHECK(ref::near(g.x, x, rtol));
    CHECK(ref::near(g.a, t.num(r, "a"), rtol));
    const double sF = 4 * FC * (x * x * x + std::pow(x, 1.5));
    CHECK(ref::near(g.F_ne, t.num(r, "F_ne"), rtol, F_floor * sF));
    CHECK(ref::near(g.k_N, 4.0 / 3.0 * E_star * t.num(r, "a"), rtol));
    CHECK(g.x >= std::pow(2.0, -2.0 / 3.0) * (1 - 1e-12));  // the stable branch
  }
}

TEST_CASE(
    "jkr_shifted: without a non-contact term JKR is unshifted - h_x = -delta_lim - delta = -h") {
  const auto scene = contact_only();
  const NormalProfile& p = scene->profile();
  REQUIRE(p.contact() != nullptr);
  CHECK_FALSE(p.has_noncontact());
  const ContactModel& cm = *p.contact();
  const ContactConstants& c = cm.constants();
  const double dc = ref::constant("delta_c");
  CHECK(ref::near(c.h_x, ref::constant("h_x_no_noncontact"), const_rtol));
  CHECK(ref::near(c.h_x, cbrt3 / 3 * dc, const_rtol));
  for (double h : {-4e-9, -2e-9, -1e-9, -0.3e-9, 0.0, 0.5e-9, 0.9e-9}) {
    CAPTURE(h);
    CHECK(std::fabs(cm.geometry(h).delta - (-h)) <= 1e-15 * dc);
  }
  // F = 0 at delta = (2/3) 6^(1/3) delta_c, i.e. h = -(2/3) 6^(1/3) delta_c.
  CHECK(ref::near(c.h_primary_min, -2.0 / 3.0 * cbrt6 * dc, root_rtol));
  const ref::Table t("jkr_unshifted.csv");
  const double FC = ref::constant("F_C");
  for (std::size_t r = 0; r < t.size(); ++r) {
    const double h = t.num(r, "h");
    CAPTURE(h);
    if (h >= c.h_x) {
      CHECK(p.force(h) == 0.0);
      CHECK(p.energy(h) == 0.0);
      CHECK(t.num(r, "F") == 0.0);
      continue;
    }
    // Floors: a few ulps of F_C for F (eq 14's terms are of order F_C here), of
    // F_C delta_c for U (the contact work).
    CHECK(ref::near(p.force(h), t.num(r, "F"), rtol, F_floor * 8 * FC));
    CHECK(ref::near(p.energy(h), t.num(r, "U"), rtol, F_floor * FC * dc));
  }
}
