// normal_dissipation: viscous damping of the normal relative velocity in
// contact (eqs 16-19), eta_N = alpha_f (m* k_N)^(1/2) with k_N = 4/3 E* a (§5).
#include <cmath>

#include "framework/api/error.hpp"
#include "framework/api/numerics.hpp"
#include "framework/api/registry.hpp"

namespace coagulum {
namespace {

class NormalDissipation final : public ContactTerm {
 public:
  NormalDissipation(const Params& p, const Medium&) {
    if (p.has("restitution") && p.has("alpha_f"))
      throw Error("give alpha_f or restitution, not both");
    alpha_ = p.has("restitution") ? tsuji_alpha(p["restitution"]) : p.get("alpha_f", 0.34);
  }
  void add(const ContactGeom& g, const ContactConstants& c, const PairKinematics& k, const double*,
           PairForce& out) const override {
    out.Fn += alpha_ * std::sqrt(c.m_star * g.k_N) * k.vn;  // eq 18-19
  }

 private:
  double alpha_ = 0;
};

const Registrar<ContactTerm> registrar{
    {"normal_dissipation",
     "viscous normal damping in contact, eta_N = alpha_f sqrt(m* k_N) (eqs 16-19)",
     {{optional_ranged("alpha_f", "-", 0.0, 1e3,
                       "damping coefficient; 0.34 when neither key is given"),
       optional_ranged("restitution", "-", 0.0, 1.0,
                       "alternative to alpha_f: restitution coefficient, via Tsuji's fit")}},
     {"jkr_shifted"}},
    [](const Params& p, const Medium& m) { return std::make_unique<NormalDissipation>(p, m); }};

}  // namespace
}  // namespace coagulum
