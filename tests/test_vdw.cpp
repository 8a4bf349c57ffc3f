// vdw (MODEL.md §3.2, eq 7): the raw term against the mpmath reference, its
// Derjaguin limit, and its force shift at h_cut.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "framework/api/registry.hpp"
#include "framework/engine/profile.hpp"
#include "tests/reference/reference_csv.hpp"

using namespace coagulum;
namespace ref = coagulum::test::reference;

namespace {

// vdw at the schema defaults (A_H = 1.3e-20 J) and MODEL.md's material, with
// the cutoff of scenarios/two_particles.yaml unless told otherwise.
std::unique_ptr<NormalTerm> make_vdw(double h_cut = 200e-9, double A_H = -1) {
  Params p = Params::defaults(Registry::global().find("vdw")->schema);
  p.set("h_cut", h_cut);
  if (A_H > 0) p.set("A_H", A_H);
  return Registry::global().make<NormalTerm>("vdw", p, Medium{});
}

std::unique_ptr<NormalProfile> profile_of(std::unique_ptr<NormalTerm> t) {
  std::vector<std::unique_ptr<NormalTerm>> terms;
  terms.push_back(std::move(t));
  return std::make_unique<NormalProfile>(std::move(terms), nullptr);
}

// Tolerance of the raw terms: eq 7 evaluated in double costs a few ulps, times
// the cancellations inside it: the bracket is ~x^3/6 out of terms of order x at
// large h (x = (2R/u)^2; a factor ~1e3 at h = 250 nm), and 1 - x, if formed
// from x, loses R/h near contact (~1e3 at 0.1 nm). That is up to ~1e-13;
// 1e-12 keeps a margin while any wrong constant, exponent or term shows up far
// above it. The force is a product: a few ulps.
constexpr double raw_rtol = 1e-12;

}  // namespace

TEST_CASE("vdw: raw U and F of eq 7 match the mpmath reference from contact to beyond the cutoff") {
  const auto vdw = make_vdw();
  const ref::Table t("terms.csv");
  int n = 0;
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (t.text(r, "term") != "vdw") continue;
    const double h = t.num(r, "h");
    CAPTURE(h);
    CHECK(ref::near(vdw->energy(h), t.num(r, "U"), raw_rtol));
    CHECK(ref::near(vdw->force(h), t.num(r, "F"), raw_rtol));
    ++n;
  }
  CHECK(n >= 15);
}

TEST_CASE("vdw: the Hamaker constant scales U and F linearly") {
  const auto a = make_vdw(200e-9), b = make_vdw(200e-9, 2.6e-20);
  for (double h : {0.2e-9, 1e-9, 10e-9, 100e-9}) {
    CAPTURE(h);
    CHECK(b->energy(h) == doctest::Approx(2 * a->energy(h)).epsilon(1e-14));
    CHECK(b->force(h) == doctest::Approx(2 * a->force(h)).epsilon(1e-14));
  }
}

TEST_CASE(
    "vdw: the Derjaguin limit F -> -A_H R_p / (12 h^2) - U -> -A_H R_p / (12 h) as h/R_p -> 0") {
  const auto vdw = make_vdw();
  const double A_H = 1.3e-20, R = 50e-9;
  double prev_F = 1, prev_U = 1;
  for (double s : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5}) {
    const double h = s * R;
    const double rF = vdw->force(h) / (-A_H * R / (12 * h * h));
    const double rU = vdw->energy(h) / (-A_H * R / (12 * h));
    CAPTURE(s);
    CAPTURE(rF);
    CAPTURE(rU);
    // Both ratios tend to 1 with a first-order correction in h/R_p: each step of
    // ten in h cuts the deviation by about ten.
    CHECK(std::fabs(rF - 1) < 3 * s);
    CHECK(std::fabs(rU - 1) < 3 * s * (1 + std::fabs(std::log(s))));
    CHECK(std::fabs(rF - 1) < 0.2 * prev_F);
    CHECK(std::fabs(rU - 1) < 0.5 * prev_U);
    prev_F = std::fabs(rF - 1);
    prev_U = std::fabs(rU - 1);
  }
  CHECK(prev_F < 1e-4);
}

TEST_CASE(
    "vdw: force-shifted at h_cut matches the reference and is exactly zero at and beyond h_cut") {
  const double h_cut = 200e-9;
  const auto p = profile_of(make_vdw(h_cut));
  const int n = ref::check_shift_against_reference(*p, "vdw", h_cut, raw_rtol);
  CHECK(n >= 15);
  for (double h : {h_cut, std::nextafter(h_cut, 1.0), 1.5 * h_cut, 10 * h_cut}) {
    CHECK(p->noncontact_energy(h) == 0.0);
    CHECK(p->noncontact_force(h) == 0.0);
  }
}

TEST_CASE("vdw: the shifted force and energy are continuous at h_cut (F linear - U quadratic)") {
  const double h_cut = 200e-9;
  const auto p = profile_of(make_vdw(h_cut));
  const double d = 1e-5 * h_cut;
  const double F1 = p->noncontact_force(h_cut - d), F2 = p->noncontact_force(h_cut - 2 * d);
  const double U1 = p->noncontact_energy(h_cut - d), U2 = p->noncontact_energy(h_cut - 2 * d);
  // Approaching h_cut, F_s -> 0 linearly and U_s -> 0 quadratically (F_s = -dU_s/dh).
  CHECK(F1 < 0);
  CHECK(U1 < 0);  // U_s(h) = integral of F_s from h to h_c, and F_s < 0 (attraction)
  CHECK(F2 / F1 == doctest::Approx(2).epsilon(1e-3));
  CHECK(U2 / U1 == doctest::Approx(4).epsilon(1e-3));
  const double raw_F_c = make_vdw()->force(h_cut);
  CHECK(std::fabs(F1) < 1e-3 * std::fabs(raw_F_c));
}

TEST_CASE("vdw: the cutoff is the one given") {
  CHECK(make_vdw(200e-9)->h_cut() == 200e-9);
  CHECK(make_vdw(30e-9)->h_cut() == 30e-9);
  // The default cutoff of the schema gives the same raw term.
  Params p = Params::defaults(Registry::global().find("vdw")->schema);
  const auto d = Registry::global().make<NormalTerm>("vdw", p, Medium{});
  CHECK(d->force(1e-9) == make_vdw()->force(1e-9));
}
