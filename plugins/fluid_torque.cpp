// fluid_torque: viscous torque relative to the fluid's local rotation (eq 6).
#include "framework/api/registry.hpp"

namespace coagulum {
namespace {

class FluidTorque final : public ParticleTerm {
 public:
  FluidTorque(const Params&, const Medium& m) : c_(pi * m.eta_F * 8 * m.R_p * m.R_p * m.R_p) {}
  // eq 6: M = pi eta_F (2 R_p)^3 (omega_F/2 - Omega).
  void add(const ParticleSample& p, double&, double&, double& torque) const override {
    torque += c_ * (p.fluid_rotation - p.omega);
  }
  unsigned dimensions() const override { return (1u << 2) | (1u << 3); }
  // The torque needs only the flow's rotation rate, the same everywhere: one
  // loop over the particles. The flow u = (G y, 0, 0) rotates about z alone,
  // so in 3D the x and y components relax towards zero.
  void add_block(const State& s, std::size_t begin, std::size_t end, const Domain& flow,
                 Forces& f) const override {
    const double w_F = flow.fluid_rotation(), c = c_;
    for (std::size_t i = begin; i < end; ++i) f.torque[i] += c * (w_F - s.omega[i]);
    if (s.three_d())
      for (std::size_t i = begin; i < end; ++i) {
        f.torque_x[i] -= c * s.omega_x[i];
        f.torque_y[i] -= c * s.omega_y[i];
      }
  }
  double rotational_coefficient() const override { return c_; }

 private:
  double c_;
};

const Registrar<ParticleTerm> registrar{
    {"fluid_torque", "viscous torque relative to the fluid's rotation (eq 6)", {}},
    [](const Params& p, const Medium& m) { return std::make_unique<FluidTorque>(p, m); }};

}  // namespace
}  // namespace coagulum
