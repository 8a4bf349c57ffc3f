// stokes_drag: Stokes drag relative to the undisturbed flow (eq 5).
#include "framework/api/registry.hpp"

namespace coagulum {
namespace {

class StokesDrag final : public ParticleTerm {
 public:
  StokesDrag(const Params&, const Medium& m) : c_(6 * pi * m.eta_F * m.R_p) {}
  // eq 5: F = 6 pi eta_F R_p (v_F - v).
  void add(const ParticleSample& p, double& fx, double& fy, double&) const override {
    fx += c_ * (p.ux - p.vx);
    fy += c_ * (p.uy - p.vy);
  }
  double translational_coefficient() const override { return c_; }

 private:
  double c_;
};

const Registrar<ParticleTerm> registrar{
    {"stokes_drag", "Stokes drag relative to the imposed flow (eq 5)", {}},
    [](const Params& p, const Medium& m) { return std::make_unique<StokesDrag>(p, m); }};

}  // namespace
}  // namespace coagulum
