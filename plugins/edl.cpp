// edl: electrostatic double-layer repulsion at constant surface potential (eq 8).
#include <cmath>

#include "framework/api/registry.hpp"

namespace coagulum {
namespace {

class Edl final : public NormalTerm {
 public:
  Edl(const Params& p, const Medium& m)
      : C_(2 * pi * eps0 * m.eps_r * m.R_p * p["psi0"] * p["psi0"]),
        kappa_(1.0 / p["kappa_inv"]),
        h_cut_(p["h_cut"]) {}

  // eq 8: U = 2 pi eps0 eps_r R_p psi0^2 ln(1 + exp(-kappa h)).
  double energy(double h) const override { return C_ * std::log1p(std::exp(-kappa_ * h)); }
  // -dU/dh = C kappa / (1 + exp(kappa h)).
  double force(double h) const override { return C_ * kappa_ / (1 + std::exp(kappa_ * h)); }
  double h_cut() const override { return h_cut_; }

 private:
  double C_, kappa_, h_cut_;
};

const Registrar<NormalTerm> registrar{
    {"edl",
     "electrostatic double layer, constant potential (eq 8)",
     {{ranged("psi0", "V", -0.040, -1.0, 1.0, "surface potential"),
       positive("kappa_inv", "m", 1e-9, "Debye length"),
       positive("h_cut", "m", 30e-9, "cutoff separation; the force is shifted to zero there")}},
     {},
     {}},
    [](const Params& p, const Medium& m) { return std::make_unique<Edl>(p, m); }};

}  // namespace
}  // namespace coagulum
