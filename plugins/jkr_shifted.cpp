// jkr_shifted: the JKR contact of adhesive elastic spheres (eqs 10-15), shifted
// along h so that it joins the non-contact (DLVO) force where that force first
// reaches -F_C on the way in (MODEL.md §3.4).
#include <fmt/format.h>

#include <cmath>

#include "framework/error.hpp"
#include "framework/numerics.hpp"
#include "framework/profile.hpp"
#include "framework/registry.hpp"

namespace coagulum {
namespace {

const double cbrt6 = std::cbrt(6.0);

class JkrShifted final : public ContactModel {
 public:
  JkrShifted(const Params&, const Medium& m) {
    c_.R_star = m.R_star();
    c_.E_star = m.E_star();
    c_.G_star = m.G_star();
    c_.m_star = m.m_star();
    c_.a0 = std::cbrt(9 * pi * m.gamma * c_.R_star * c_.R_star / c_.E_star);  // eq 10
    c_.delta_c = c_.a0 * c_.a0 / (2 * cbrt6 * c_.R_star);                     // eq 13
    c_.F_C = 3 * pi * m.gamma * c_.R_star;                                    // eq 15
    const double x_lim = std::pow(2.0, -2.0 / 3.0);
    c_.delta_lim = delta_of_x(x_lim);  // = -3^(1/3)/3 delta_c
    W_lim_ = work(x_lim);
  }

  void join(const NormalProfile& nc) override {
    if (!nc.has_noncontact()) {
      c_.h_x = -c_.delta_lim;  // unshifted: delta = -h
    } else {
      const Barrier b = nc.barrier(true);
      const double hi = b.exists ? b.h : nc.range();
      auto g = [&](double h) { return nc.noncontact_force(h) + c_.F_C; };
      double root = 0;
      if (!largest_root_below(g, 1e-14, hi, 4000, root))
        throw Error(
            fmt::format("jkr_shifted: the non-contact force never reaches -F_C = {:.4g} N for h in "
                        "(0, {:.4g}] m, "
                        "so the JKR branch cannot be joined; add an attractive term (vdw)",
                        -c_.F_C, hi));
      c_.h_x = root;
    }
    // F_ne = 0 at x = 1, where delta = (2/3) 6^(1/3) delta_c.
    c_.h_primary_min = c_.h_x - (delta_of_x(1.0) - c_.delta_lim);
  }

  const ContactConstants& constants() const override { return c_; }

  ContactGeom geometry(double h) const override {
    ContactGeom g;
    g.h = h;
    g.delta = c_.delta_lim + (c_.h_x - h);
    const double X = solve_X(g.delta / (2 * cbrt6 * c_.delta_c));
    g.x = X * X;
    g.a = g.x * c_.a0;
    g.F_ne = 4 * c_.F_C * (g.x * g.x * g.x - X * X * X);  // eq 14
    g.k_N = 4.0 / 3.0 * c_.E_star * g.a;
    return g;
  }

  double energy_below_h_x(double h) const override { return work(geometry(h).x) - W_lim_; }

 private:
  double delta_of_x(double x) const {  // eq 12
    return cbrt6 * c_.delta_c * (2 * x * x - 4.0 / 3.0 * std::sqrt(x));
  }
  // W(x) = integral of F_ne d(delta), in closed form.
  double work(double x) const {
    const double x2 = x * x;
    return c_.F_C * cbrt6 * c_.delta_c *
           (16.0 / 5.0 * x2 * x2 * x - 16.0 / 3.0 * x2 * x * std::sqrt(x) + 4.0 / 3.0 * x2);
  }
  // The stable root X = (a/a0)^(1/2) of X^4 - (2/3) X - c = 0: Newton from the
  // right of the root, where the convex quartic makes it monotone.
  static double solve_X(double c) {
    double X = 1.0 + std::sqrt(std::sqrt(std::fabs(c)));
    for (int it = 0; it < 100; ++it) {
      const double X3 = X * X * X;
      const double step = (X3 * X - 2.0 / 3.0 * X - c) / (4 * X3 - 2.0 / 3.0);
      X -= step;
      if (step <= 4e-16 * X) break;
    }
    return X;
  }

  ContactConstants c_;
  double W_lim_ = 0;
};

const Registrar<ContactModel> registrar{
    {"jkr_shifted",
     "JKR adhesive elastic contact (eqs 10-15), joined to the DLVO force at F = -F_C (§3.4)",
     {},
     {}},
    [](const Params& p, const Medium& m) { return std::make_unique<JkrShifted>(p, m); }};

}  // namespace
}  // namespace coagulum
