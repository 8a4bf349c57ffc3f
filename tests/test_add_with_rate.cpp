// ContactTerm::add_with_rate, which the pair loop calls for a contact with
// history rates: the force of add() and the rate of history_rate(), bit for
// bit, for every contact term of the paper's 3D scene, in 3D and (the terms
// with a 2D form) in 2D; sliding, which evaluates its trial force once for
// both, on springs that stick and springs that slip.
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/profile.hpp"
#include "tests/support.hpp"

using namespace coagulum;

namespace {

bool same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
bool same(const Vec3& a, const Vec3& b) {
  return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z);
}

// Whether add_with_rate gives add's force and history_rate's rate, bit for
// bit; the rate into `rate`.
template <int D>
bool same_both(const ContactTerm& term, const ContactGeom& g, const ContactConstants& cc,
               const Kinematics<D>& k, const double* hist, std::vector<double>& rate) {
  rate.assign(static_cast<std::size_t>(term.history_size(D)) + 1, -7.0);
  std::vector<double> other = rate;
  ContactForce<D> a, b;
  term.add(g, cc, k, hist, a);
  term.history_rate(g, cc, k, hist, rate.data());
  term.add_with_rate(g, cc, k, hist, b, other.data());
  bool ok = same(a.Fn, b.Fn) && same(a.Ft, b.Ft) && same(a.M_i, b.M_i) && same(a.M_j, b.M_j);
  for (std::size_t q = 0; q < rate.size(); ++q) ok = ok && same(rate[q], other[q]);
  return ok;
}

}  // namespace

TEST_CASE(
    "contact terms: add_with_rate gives the force of add and the rate of history_rate - bit for "
    "bit") {
  const Scenario sc = load_scenario(test::source_path("scenarios/paper_3d.yaml"));
  Composition c = compose(sc);
  std::vector<std::unique_ptr<ContactTerm>> terms = std::move(c.contact_terms);
  REQUIRE(terms.size() == 4);  // normal_dissipation, sliding, rolling, twisting
  const NormalProfile profile(std::move(c.normal_terms), std::move(c.contact_model));
  const ContactModel& cm = *profile.contact();
  const ContactConstants& cc = cm.constants();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(-1, 1), depth(0, 3e-9), decade(-13, -7);
  auto scaled = [&](double s) { return Vec3{s * unit(rng), s * unit(rng), s * unit(rng)}; };
  int wrong = 0, sticking = 0, slipping = 0;
  for (int k = 0; k < 400; ++k) {
    const ContactGeom g = cm.geometry(cc.h_x - depth(rng));
    Vec3 n = scaled(1.0);
    n = (1.0 / norm(n)) * n;
    Kinematics<3> k3;
    k3.n = n;
    k3.vn = unit(rng);
    const Vec3 v = scaled(0.5);
    k3.vs = v - dot(v, n) * n;
    k3.vL = scaled(0.5);
    k3.wT = 1e6 * unit(rng);
    k3.ndot = scaled(1e6);
    Kinematics<2> k2;
    k2.vn = k3.vn;
    k2.vs = k3.vs.x;
    k2.vL = k3.vL.x;
    // Springs from 1e-13 to 1e-7 m: sliding sticks below about 1e-9 m and slips above.
    const double s = std::pow(10.0, decade(rng));
    double hist[16];
    for (double& h : hist) h = s * unit(rng);
    for (std::size_t t = 0; t < terms.size(); ++t) {
      const ContactTerm& term = *terms[t];
      std::vector<double> rate;
      if (!same_both(term, g, cc, k3, hist, rate)) ++wrong;
      if (t == 1) {  // sliding: the spring grows with the slip while it sticks
        if (same(rate[0], 0.0 + turning(k3, Vec3{hist[0], hist[1], hist[2]}).x))
          ++slipping;
        else
          ++sticking;
      }
      if ((term.dimensions() & (1u << 2)) && !same_both(term, g, cc, k2, hist, rate)) ++wrong;
    }
  }
  CHECK(wrong == 0);
  // Both of sliding's branches were met.
  CHECK(sticking > 50);
  CHECK(slipping > 50);
}
