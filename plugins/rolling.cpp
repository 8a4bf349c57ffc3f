// rolling: rolling resistance by a spring that saturates at theta_crit R*,
// after Marshall (§5, §8). History: the rolling displacement xi_R in the
// tangent plane (its component along t in 2D, a 3-vector in 3D).
#include <cmath>

#include "framework/api/registry.hpp"

namespace coagulum {
namespace {

class Rolling final : public ContactTermFor<Rolling> {
 public:
  Rolling(const Params& p, const Medium& m) : xi_crit_(p["theta_crit"] * m.R_star()) {}
  int history_size(int dim) const override { return dim == 3 ? 3 : 1; }
  // xi_R grows at R* times the relative spin, which the couple k_R xi_R
  // turns back on both particles: omega^2 = 2 R* k_R / I.
  double rate2(const ContactGeom& g, const ContactConstants& c, double, double I,
               double) const override {
    return 2 * c.R_star * 4 * c.F_C * g.x * std::sqrt(g.x) / I;
  }

  // k_R = 4 F_C (a/a0)^(3/2) is a force, so the resisting couple is k_R xi_R
  // itself (N m, the Dominik-Tielens form): +k_R n x xi_R on i, -k_R n x xi_R
  // on j (in 2D n x xi = xi along z). With xi_R growing at
  // v_L = -R* (Omega_i - Omega_j) x n, it opposes relative rotation.
  template <int D>
  void add_d(const ContactGeom& g, const ContactConstants& c, const Kinematics<D>& k,
             const double* xi_h, ContactForce<D>& out) const {
    TVec<D> xi;
    load(xi_h, xi);
    const double k_R = 4 * c.F_C * g.x * std::sqrt(g.x);
    const TVec<D> M = n_cross(k, k_R * clamped_to(xi, xi_crit_));
    out.M_i += M;
    out.M_j -= M;
  }
  // At the limit the spring stops growing outward: in 2D its rate is then
  // zero, in 3D the rate's component along the spring is removed.
  template <int D>
  void history_rate_d(const ContactGeom&, const ContactConstants&, const Kinematics<D>& k,
                      const double* xi_h, double* rate) const {
    TVec<D> xi;
    load(xi_h, xi);
    const bool saturated = norm(xi) >= xi_crit_ && dot(xi, k.vL) > 0;
    if constexpr (D == 2)
      store(rate, saturated ? 0.0 : k.vL);
    else
      store(rate, (saturated ? k.vL - (dot(xi, k.vL) / dot(xi, xi)) * xi : k.vL) + turning(k, xi));
  }
  template <int D>
  void project_history_d(const ContactGeom&, const ContactConstants&, const Kinematics<D>& k,
                         double* xi_h) const {
    TVec<D> xi;
    load(xi_h, xi);
    store(xi_h, clamped_to(in_tangent_plane(k, xi), xi_crit_));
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
