// twisting: resistance to relative rotation about the contact normal, after
// Marshall (MODEL.md §8); 3D only. History: the twist angle xi_T. The couple
// on i is -k_Q xi_T n (on j +k_Q xi_T n), k_Q = k_T a^2 / 2 with the sliding
// stiffness k_T = 8 G* a, capped at (2/3) a mu_f |F_ne + 2 F_C|: at the cap
// the angle stops growing and is truncated to it between steps (the contact
// twists freely).
#include <algorithm>
#include <cmath>

#include "framework/api/registry.hpp"

namespace coagulum {
namespace {

class Twisting final : public ContactTerm {
 public:
  Twisting(const Params& p, const Medium&) : mu_f_(p["mu_f"]) {}
  unsigned dimensions() const override { return 1u << 3; }
  int history_size(int) const override { return 1; }
  // The twist angle grows at the relative spin along n, which k_Q turns back
  // on both particles: omega^2 = 2 k_Q / I.
  double rate2(const ContactGeom& g, const ContactConstants& c, double, double I,
               double) const override {
    return 2 * limits(g, c).k_Q / I;
  }

  void add(const ContactGeom&, const ContactConstants&, const Kinematics<2>&, const double*,
           ContactForce<2>&) const override {
    throw Error("twisting has no 2D form");
  }
  void add(const ContactGeom& g, const ContactConstants& c, const Kinematics<3>& k,
           const double* xi, ContactForce<3>& out) const override {
    const Limits l = limits(g, c);
    const double M = l.k_Q * std::clamp(xi[0], -l.xi_max, l.xi_max);
    out.M_i -= M * k.n;
    out.M_j += M * k.n;
  }
  void history_rate(const ContactGeom& g, const ContactConstants& c, const Kinematics<3>& k,
                    const double* xi, double* rate) const override {
    const Limits l = limits(g, c);
    const bool saturated = std::fabs(xi[0]) >= l.xi_max && xi[0] * k.wT > 0;
    rate[0] = saturated ? 0.0 : k.wT;
  }
  void project_history(const ContactGeom& g, const ContactConstants& c, const Kinematics<3>&,
                       double* xi) const override {
    const Limits l = limits(g, c);
    xi[0] = std::clamp(xi[0], -l.xi_max, l.xi_max);
  }

 private:
  struct Limits {
    double k_Q, xi_max;
  };
  Limits limits(const ContactGeom& g, const ContactConstants& c) const {
    const double k_T = 8 * c.G_star * g.a;
    const double k_Q = 0.5 * k_T * g.a * g.a;
    const double M_crit = 2.0 / 3.0 * g.a * mu_f_ * std::fabs(g.F_ne + 2 * c.F_C);
    return {k_Q, k_Q > 0 ? M_crit / k_Q : 0.0};
  }
  double mu_f_;
};

const Registrar<ContactTerm> registrar{
    {"twisting",
     "twisting resistance (3D only), couple k_Q xi_T with k_Q = k_T a^2/2, capped at (2/3) a mu_f "
     "|F_ne + 2 F_C| (Marshall, §8)",
     {{non_negative("mu_f", "-", 0.3, "friction coefficient of the twisting limit")}},
     {"jkr_shifted"}},
    [](const Params& p, const Medium& m) { return std::make_unique<Twisting>(p, m); }};

}  // namespace
}  // namespace coagulum
