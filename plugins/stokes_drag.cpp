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
  unsigned dimensions() const override { return (1u << 2) | (1u << 3); }
  // In a linear shear flow u = (G y + u0, 0), the same law in one loop that
  // reads the flow's two constants rather than sampling it per particle. In
  // 3D the flow has no z component: the drag along z is -c v_z.
  void add_block(const State& s, std::size_t begin, std::size_t end, const Domain& flow,
                 Forces& f) const override {
    double u0 = 0;
    const double c = c_;
    if (!flow.linear_shear_flow(u0)) {
      if (!s.three_d()) return ParticleTerm::add_block(s, begin, end, flow, f);
      for (std::size_t i = begin; i < end; ++i) {
        double ux = 0, uy = 0;
        flow.fluid_velocity(s.x[i], s.y[i], ux, uy);
        f.fx[i] += c * (ux - s.vx[i]);
        f.fy[i] += c * (uy - s.vy[i]);
      }
    } else {
      const double G = flow.shear_rate();
      for (std::size_t i = begin; i < end; ++i) {
        f.fx[i] += c * (G * s.y[i] + u0 - s.vx[i]);
        f.fy[i] -= c * s.vy[i];
      }
    }
    if (s.three_d())
      for (std::size_t i = begin; i < end; ++i) f.fz[i] -= c * s.vz[i];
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
