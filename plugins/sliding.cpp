// sliding: tangential spring-dashpot with a Coulomb limit, after Marshall (§5,
// §8). History: the spring stretch xi_T in the tangent plane (its component
// along t in 2D, a 3-vector in 3D, carried into the new tangent plane with its
// length kept as the normal turns).
#include <cmath>

#include "framework/api/registry.hpp"

namespace coagulum {
namespace {

class Sliding final : public ContactTermFor<Sliding> {
 public:
  Sliding(const Params& p, const Medium&) : mu_f_(p["mu_f"]), alpha_t_(p["alpha_t"]) {}
  int history_size(int dim) const override { return dim == 3 ? 3 : 1; }
  // The spring k_T on the slip velocity, which both translations (1/m each)
  // and both spins (lever^2 / I each) carry.
  double rate2(const ContactGeom& g, const ContactConstants& c, double m, double I,
               double lever) const override {
    return 8 * c.G_star * g.a * (2 / m + 2 * lever * lever / I);
  }

  template <int D>
  void add_d(const ContactGeom& g, const ContactConstants& c, const Kinematics<D>& k,
             const double* xi, ContactForce<D>& out) const {
    out.Ft += evaluate(g, c, k, xi).F;
  }
  // The spring grows with the slip while it sticks, and turns with the
  // normal (in 3D) either way.
  template <int D>
  void history_rate_d(const ContactGeom& g, const ContactConstants& c, const Kinematics<D>& k,
                      const double* xi, double* rate) const {
    rate_of(evaluate(g, c, k, xi), k, xi, rate);
  }
  // Both from one evaluation.
  template <int D>
  void add_with_rate_d(const ContactGeom& g, const ContactConstants& c, const Kinematics<D>& k,
                       const double* xi, ContactForce<D>& out, double* rate) const {
    const Eval<D> e = evaluate(g, c, k, xi);
    out.Ft += e.F;
    rate_of(e, k, xi, rate);
  }
  // Carry the spring into the tangent plane; then truncate it so that the
  // trial force sits on the Coulomb limit.
  template <int D>
  void project_history_d(const ContactGeom& g, const ContactConstants& c, const Kinematics<D>& k,
                         double* xi) const {
    TVec<D> v;
    load(xi, v);
    store(xi, in_tangent_plane(k, v));
    const Eval<D> e = evaluate(g, c, k, xi);
    if (e.slipping) store(xi, (scaled_to(e.trial, e.F_crit) + e.eta * k.vs) / -e.k_T);
  }

 private:
  template <int D>
  struct Eval {
    TVec<D> F, trial;
    double F_crit, k_T, eta;
    bool slipping;
  };
  template <int D>
  Eval<D> evaluate(const ContactGeom& g, const ContactConstants& c, const Kinematics<D>& k,
                   const double* xi_h) const {
    TVec<D> xi;
    load(xi_h, xi);
    Eval<D> e;
    e.k_T = 8 * c.G_star * g.a;
    e.eta = alpha_t_ * std::sqrt(c.m_star * g.k_N);
    e.trial = -e.k_T * xi - e.eta * k.vs;
    e.F_crit = mu_f_ * std::fabs(g.F_ne + 2 * c.F_C);
    e.slipping = norm(e.trial) > e.F_crit;
    e.F = e.slipping ? scaled_to(e.trial, e.F_crit) : e.trial;
    return e;
  }
  template <int D>
  static void rate_of(const Eval<D>& e, const Kinematics<D>& k, const double* xi, double* rate) {
    const TVec<D> grow = e.slipping ? TVec<D>{} : k.vs;
    if constexpr (D == 2) {
      store(rate, grow);
    } else {
      TVec<D> v;
      load(xi, v);
      store(rate, grow + turning(k, v));
    }
  }
  double mu_f_, alpha_t_;
};

const Registrar<ContactTerm> registrar{
    {"sliding",
     "tangential spring-dashpot with Coulomb limit mu_f |F_ne + 2 F_C| (Marshall, §5)",
     {{non_negative("mu_f", "-", 0.3, "friction coefficient"),
       non_negative("alpha_t", "-", 0.34,
                    "tangential damping coefficient, eta_T = alpha_t sqrt(m* k_N)")}},
     {"jkr_shifted"}},
    [](const Params& p, const Medium& m) { return std::make_unique<Sliding>(p, m); }};

}  // namespace
}  // namespace coagulum
