// edl (MODEL.md §3.2, eq 8): the raw term against the mpmath reference, its
// limits, and its force shift at h_cut.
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

// edl at the schema defaults (psi0 = -40 mV, kappa^-1 = 1 nm, h_cut = 30 nm,
// as in scenarios/two_particles.yaml) and MODEL.md's material and fluid.
std::unique_ptr<NormalTerm> make_edl(double psi0 = -0.040, double h_cut = 30e-9) {
  Params p = Params::defaults(Registry::global().find("edl")->schema);
  p.set("psi0", psi0);
  p.set("h_cut", h_cut);
  return Registry::global().make<NormalTerm>("edl", p, Medium{});
}

std::unique_ptr<NormalProfile> profile_of(std::unique_ptr<NormalTerm> t) {
  std::vector<std::unique_ptr<NormalTerm>> terms;
  terms.push_back(std::move(t));
  return std::make_unique<NormalProfile>(std::move(terms), nullptr);
}

// eq 8's prefactor C = 2 pi eps0 eps_r R_p psi0^2 from MODEL.md §1 (CODATA 2018 eps0).
const double C_model = 2 * 3.14159265358979323846 * 8.8541878128e-12 * 78.5 * 50e-9 * 0.04 * 0.04;

// Tolerance of the raw term: eq 8 is two elementary functions and a product,
// a few ulps in double with no cancellation (log1p, exp of a non-positive
// argument), so ~1e-15; 1e-12 leaves ample margin and still catches any wrong
// constant.
constexpr double raw_rtol = 1e-12;

}  // namespace

TEST_CASE(
    "edl: raw U and F of eq 8 match the mpmath reference - overlap to well beyond the cutoff") {
  const auto edl = make_edl();
  const ref::Table t("terms.csv");
  int n = 0;
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (t.text(r, "term") != "edl") continue;
    const double h = t.num(r, "h");
    CAPTURE(h);
    CHECK(ref::near(edl->energy(h), t.num(r, "U"), raw_rtol));
    CHECK(ref::near(edl->force(h), t.num(r, "F"), raw_rtol));
    ++n;
  }
  CHECK(n >= 15);
}

TEST_CASE("edl: U(0) = C ln 2 and F(0) = C kappa / 2") {
  const auto edl = make_edl();
  CHECK(ref::near(C_model, ref::constant("C_edl"), 1e-13));
  CHECK(ref::near(edl->energy(0), C_model * std::log(2.0), raw_rtol));
  CHECK(ref::near(edl->force(0), C_model / 1e-9 / 2, raw_rtol));
}

TEST_CASE("edl: the repulsion depends on psi0^2 only") {
  const auto minus = make_edl(-0.040), plus = make_edl(+0.040), half = make_edl(-0.020);
  for (double h : {0.0, 0.5e-9, 2e-9, 10e-9}) {
    CAPTURE(h);
    CHECK(plus->energy(h) == minus->energy(h));
    CHECK(plus->force(h) == minus->force(h));
    CHECK(half->force(h) == doctest::Approx(0.25 * minus->force(h)).epsilon(1e-14));
  }
}

TEST_CASE("edl: F -> C kappa exp(-kappa h) -> 0 at large kappa h") {
  const auto edl = make_edl();
  const double kappa = 1e9;
  double prev = 1;
  for (double kh : {5.0, 10.0, 20.0, 40.0, 80.0}) {
    const double h = kh / kappa;
    const double asym = C_model * kappa * std::exp(-kh);
    const double ratio = edl->force(h) / asym;
    CAPTURE(kh);
    CAPTURE(ratio);
    // F / asym = 1 / (1 + exp(-kappa h)): the deviation is exp(-kappa h), besides
    // round-off, which exp amplifies by its argument: kappa = 1/kappa_inv and
    // h = kh/kappa are each rounded, so exp(kappa h) carries ~2 kh ulps.
    CHECK(std::fabs(ratio - 1) <= 1.01 * std::exp(-kh) + 1e-15 * (1 + kh));
    CHECK(edl->force(h) > 0);
    CHECK(edl->force(h) < prev);
    prev = edl->force(h);
    // U -> C exp(-kappa h) likewise.
    CHECK(edl->energy(h) / (C_model * std::exp(-kh)) == doctest::Approx(1).epsilon(1e-2));
  }
  CHECK(edl->force(80e-9) / edl->force(0) < 1e-34);
}

TEST_CASE(
    "edl: force-shifted at h_cut matches the reference and is exactly zero at and beyond h_cut") {
  const double h_cut = 30e-9;
  const auto p = profile_of(make_edl());
  const int n = ref::check_shift_against_reference(*p, "edl", h_cut, raw_rtol);
  CHECK(n >= 15);
  for (double h : {h_cut, std::nextafter(h_cut, 1.0), 2 * h_cut, 1e-6}) {
    CHECK(p->noncontact_energy(h) == 0.0);
    CHECK(p->noncontact_force(h) == 0.0);
  }
}

TEST_CASE("edl: the shifted force and energy are continuous at h_cut") {
  // At the default 30 nm the raw force is exp(-30) of its contact value, so the
  // shift is invisible; a 5 nm cutoff makes the approach measurable.
  const double h_cut = 5e-9;
  const auto p = profile_of(make_edl(-0.040, h_cut));
  const double d = 1e-5 * h_cut;
  const double F1 = p->noncontact_force(h_cut - d), F2 = p->noncontact_force(h_cut - 2 * d);
  const double U1 = p->noncontact_energy(h_cut - d), U2 = p->noncontact_energy(h_cut - 2 * d);
  CHECK(F1 > 0);
  CHECK(U1 > 0);
  CHECK(F2 / F1 == doctest::Approx(2).epsilon(1e-3));
  CHECK(U2 / U1 == doctest::Approx(4).epsilon(1e-3));
  CHECK(F1 < 1e-3 * make_edl()->force(h_cut));
  CHECK(p->noncontact_force(h_cut) == 0.0);
  CHECK(p->noncontact_energy(h_cut) == 0.0);
}
