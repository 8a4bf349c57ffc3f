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
  // In a linear shear flow u = (G y + u0, 0), the same law in one loop that
  // reads the flow's two constants rather than sampling it per particle.
  void add_block(const State& s, std::size_t begin, std::size_t end, const Domain& flow,
                 Forces& f) const override {
    double u0 = 0;
    if (!flow.linear_shear_flow(u0)) return ParticleTerm::add_block(s, begin, end, flow, f);
    const double G = flow.shear_rate(), c = c_;
    for (std::size_t i = begin; i < end; ++i) {
      f.fx[i] += c * (G * s.y[i] + u0 - s.vx[i]);
      f.fy[i] -= c * s.vy[i];
    }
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
