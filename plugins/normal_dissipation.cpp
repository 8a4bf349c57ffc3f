// normal_dissipation: viscous damping of the normal relative velocity in
// contact (eqs 16-19), eta_N = alpha_f (m* k_N)^(1/2) with k_N = 4/3 E* a (§5).
#include <cmath>

#include "framework/api/numerics.hpp"
#include "framework/api/registry.hpp"

namespace coagulum {
namespace {

class NormalDissipation final : public ContactTermFor<NormalDissipation> {
 public:
  // The schema makes alpha_f and restitution exclude each other, and fills in
  // alpha_f when neither is given.
  NormalDissipation(const Params& p, const Medium&)
      : alpha_(p.has("restitution") ? tsuji_alpha(p["restitution"]) : p["alpha_f"]) {}
  template <int D>
  void add_d(const ContactGeom& g, const ContactConstants& c, const Kinematics<D>& k, const double*,
             ContactForce<D>& out) const {
    out.Fn += alpha_ * std::sqrt(c.m_star * g.k_N) * k.vn;  // eq 18-19
  }

 private:
  double alpha_;
};

Schema normal_dissipation_schema() {
  Schema s;
  ParamSpec alpha = ranged("alpha_f", "-", 0.34, 0.0, 1e3, "damping coefficient");
  alpha.alternative = "restitution";
  s.params = {alpha, optional_ranged("restitution", "-", 0.0, 1.0,
                                     "restitution coefficient, via Tsuji's fit")};
  return s;
}

const Registrar<ContactTerm> registrar{
    {"normal_dissipation",
     "viscous normal damping in contact, eta_N = alpha_f sqrt(m* k_N) (eqs 16-19)",
     normal_dissipation_schema(),
     {"jkr_shifted"}},
    [](const Params& p, const Medium& m) { return std::make_unique<NormalDissipation>(p, m); }};

}  // namespace
}  // namespace coagulum
