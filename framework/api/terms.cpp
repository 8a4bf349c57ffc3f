#include "framework/api/terms.hpp"

namespace coagulum {

void ParticleTerm::add_block(const State& s, std::size_t begin, std::size_t end, const Domain& flow,
                             Forces& f) const {
  const double w_F = flow.fluid_rotation();
  for (std::size_t i = begin; i < end; ++i) {
    ParticleSample p{s.vx[i], s.vy[i], s.omega[i], 0, 0, w_F};
    flow.fluid_velocity(s.x[i], s.y[i], p.ux, p.uy);
    add(p, f.fx[i], f.fy[i], f.torque[i]);
  }
}

}  // namespace coagulum
