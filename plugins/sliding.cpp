// sliding: tangential spring-dashpot with a Coulomb limit, after Marshall (§5).
// History: the spring stretch xi_T along t.
#include <cmath>

#include "framework/api/registry.hpp"

namespace coagulum {
namespace {

class Sliding final : public ContactTerm {
 public:
  Sliding(const Params& p, const Medium&) : mu_f_(p["mu_f"]), alpha_t_(p["alpha_t"]) {}
  int history_size() const override { return 1; }

  void add(const ContactGeom& g, const ContactConstants& c, const PairKinematics& k,
           const double* xi, PairForce& out) const override {
    out.Ft += evaluate(g, c, k, xi[0]).F;
  }
  void history_rate(const ContactGeom& g, const ContactConstants& c, const PairKinematics& k,
                    const double* xi, double* rate) const override {
    rate[0] = evaluate(g, c, k, xi[0]).slipping ? 0.0 : k.vs;
  }
  // Truncate the spring so that the trial force sits on the Coulomb limit.
  void project_history(const ContactGeom& g, const ContactConstants& c, const PairKinematics& k,
                       double* xi) const override {
    const Eval e = evaluate(g, c, k, xi[0]);
    if (e.slipping) xi[0] = -(std::copysign(e.F_crit, e.trial) + e.eta * k.vs) / e.k_T;
  }

 private:
  struct Eval {
    double F, trial, F_crit, k_T, eta;
    bool slipping;
  };
  Eval evaluate(const ContactGeom& g, const ContactConstants& c, const PairKinematics& k,
                double xi) const {
    Eval e;
    e.k_T = 8 * c.G_star * g.a;
    e.eta = alpha_t_ * std::sqrt(c.m_star * g.k_N);
    e.trial = -e.k_T * xi - e.eta * k.vs;
    e.F_crit = mu_f_ * std::fabs(g.F_ne + 2 * c.F_C);
    e.slipping = std::fabs(e.trial) > e.F_crit;
    e.F = e.slipping ? std::copysign(e.F_crit, e.trial) : e.trial;
    return e;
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
