#include "framework/api/terms.hpp"

#include "framework/api/error.hpp"

namespace coagulum {

void ContactTerm::no_3d() { throw Error("this contact sub-model has no 3D form"); }

void ParticleTerm::add_block(const State& s, std::size_t begin, std::size_t end, const Domain& flow,
                             Forces& f) const {
  if (s.three_d()) throw Error("this particle term has no 3D form");
  const double w_F = flow.fluid_rotation();
  for (std::size_t i = begin; i < end; ++i) {
    ParticleSample p{s.vx[i], s.vy[i], s.omega[i], 0, 0, w_F};
    flow.fluid_velocity(s.x[i], s.y[i], p.ux, p.uy);
    add(p, f.fx[i], f.fy[i], f.torque[i]);
  }
}

}  // namespace coagulum
