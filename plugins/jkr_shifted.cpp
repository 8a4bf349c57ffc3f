// jkr_shifted: the JKR contact of adhesive elastic spheres (eqs 10-15), shifted
// along h so that it joins the non-contact (DLVO) force where that force first
// reaches -F_C on the way in (MODEL.md §3.4).
#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "framework/api/error.hpp"
#include "framework/api/numerics.hpp"
#include "framework/api/registry.hpp"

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
    build_table(std::sqrt(x_lim));
  }

  void join(const NoncontactCurve& nc) override {
    if (nc.empty()) {
      c_.h_x = -c_.delta_lim;  // unshifted: delta = -h
    } else {
      const Barrier b = nc.barrier();
      const double hi = b.exists ? b.h : nc.range();
      auto g = [&](double h) { return nc.force(h) + c_.F_C; };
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
  // The stable root X = (a/a0)^(1/2) of X^4 - (2/3) X - c = 0. Inside the
  // table: a cubic Hermite start (error below 1e-9, checked at set-up) and one
  // Newton step, which squares that error away. Outside: Newton from the right
  // of the root, where the convex quartic makes it monotone.
  double solve_X(double c) const {
    const double u = (c - c_lo_) * inv_dc_;
    if (u >= 0 && u < static_cast<double>(table_X_.size() - 1)) {
      const auto k = static_cast<std::size_t>(u);
      const double t = u - static_cast<double>(k);
      const double X0 = table_X_[k], X1 = table_X_[k + 1];
      const double d0 = table_dX_[k] * dc_, d1 = table_dX_[k + 1] * dc_;
      const double t2 = t * t, t3 = t2 * t;
      double X = (2 * t3 - 3 * t2 + 1) * X0 + (t3 - 2 * t2 + t) * d0 + (-2 * t3 + 3 * t2) * X1 +
                 (t3 - t2) * d1;
      const double X3 = X * X * X;
      X -= (X3 * X - 2.0 / 3.0 * X - c) / (4 * X3 - 2.0 / 3.0);
      return X;
    }
    return solve_X_newton(c);
  }
  static double solve_X_newton(double c) {
    double X = 1.0 + std::sqrt(std::sqrt(std::fabs(c)));
    for (int it = 0; it < 100; ++it) {
      const double X3 = X * X * X;
      const double step = (X3 * X - 2.0 / 3.0 * X - c) / (4 * X3 - 2.0 / 3.0);
      X -= step;
      if (step <= 4e-16 * X) break;
    }
    return X;
  }

  // X(c) and dX/dc on a uniform grid of c from the pull-off point X_lim to
  // c = 8 (x = 2.9, far beyond the primary minimum at x = 1).
  void build_table(double X_lim) {
    const int n = 2048;
    c_lo_ = X_lim * X_lim * X_lim * X_lim - 2.0 / 3.0 * X_lim;
    const double c_hi = 8.0;
    dc_ = (c_hi - c_lo_) / (n - 1);
    inv_dc_ = 1.0 / dc_;
    table_X_.resize(n);
    table_dX_.resize(n);
    for (int k = 0; k < n; ++k) {
      const double X = solve_X_newton(c_lo_ + k * dc_);
      table_X_[static_cast<std::size_t>(k)] = X;
      table_dX_[static_cast<std::size_t>(k)] = 1.0 / (4 * X * X * X - 2.0 / 3.0);
    }
    // The start must be good enough for one Newton step to reach round-off.
    for (int k = 0; k + 1 < n; ++k)
      for (double t : {0.25, 0.5, 0.75}) {
        const double c = c_lo_ + (k + t) * dc_;
        if (std::fabs(solve_X(c) - solve_X_newton(c)) > 4e-15 * solve_X_newton(c))
          throw Error(fmt::format("jkr_shifted: the X(c) table misses the root at c = {}", c));
      }
  }

  ContactConstants c_;
  double W_lim_ = 0;
  double c_lo_ = 0, dc_ = 1, inv_dc_ = 1;
  std::vector<double> table_X_, table_dX_;
};

const Registrar<ContactModel> registrar{
    {"jkr_shifted",
     "JKR adhesive elastic contact (eqs 10-15), joined to the DLVO force at F = -F_C (§3.4)",
     {},
     {}},
    [](const Params& p, const Medium& m) { return std::make_unique<JkrShifted>(p, m); }};

}  // namespace
}  // namespace coagulum
