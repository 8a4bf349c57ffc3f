// rolling: rolling resistance by a spring that saturates at theta_crit R*,
// after Marshall (§5). History: the rolling displacement xi_R along t.
#include <algorithm>
#include <cmath>

#include "framework/api/registry.hpp"

namespace coagulum {
namespace {

class Rolling final : public ContactTerm {
 public:
  Rolling(const Params& p, const Medium& m) : xi_crit_(p["theta_crit"] * m.R_star()) {}
  int history_size() const override { return 1; }

  // k_R = 4 F_C (a/a0)^(3/2) is a force, so the resisting couple is k_R xi_R
  // itself (N m, the Dominik-Tielens form): +k_R xi_R on i, -k_R xi_R on j. With
  // xi_R growing at v_L = -R* (Omega_i - Omega_j), it opposes relative rotation.
  void add(const ContactGeom& g, const ContactConstants& c, const PairKinematics&, const double* xi,
           PairForce& out) const override {
    const double k_R = 4 * c.F_C * g.x * std::sqrt(g.x);
    const double M = k_R * std::clamp(xi[0], -xi_crit_, xi_crit_);
    out.M_i += M;
    out.M_j -= M;
  }
  void history_rate(const ContactGeom&, const ContactConstants&, const PairKinematics& k,
                    const double* xi, double* rate) const override {
    const bool saturated = std::fabs(xi[0]) >= xi_crit_ && xi[0] * k.vL > 0;
    rate[0] = saturated ? 0.0 : k.vL;
  }
  void project_history(const ContactGeom&, const ContactConstants&, const PairKinematics&,
                       double* xi) const override {
    xi[0] = std::clamp(xi[0], -xi_crit_, xi_crit_);
  }

 private:
  double xi_crit_;
};

const Registrar<ContactTerm> registrar{
    {"rolling",
     "rolling resistance, couple k_R xi_R with k_R = 4 F_C (a/a0)^(3/2), saturating at theta_crit "
     "R* (§5)",
     {{positive("theta_crit", "rad", 0.01, "critical rolling angle")}},
     {"jkr_shifted"}},
    [](const Params& p, const Medium& m) { return std::make_unique<Rolling>(p, m); }};

}  // namespace
}  // namespace coagulum
