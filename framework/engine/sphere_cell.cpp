#include "framework/engine/sphere_cell.hpp"

#include <fmt/format.h>

#include "framework/api/constants.hpp"
#include "framework/api/error.hpp"
#include "framework/engine/capacity.hpp"
#include "framework/engine/packing.hpp"

namespace coagulum {

SphereCell::SphereCell(const Params& p, const Medium& m, double y0)
    : L_(p["L"]),
      H_(p["H"]),
      W_(p["W"]),
      phi_(p["phi"]),
      G_(p["G"]),
      min_gap_(p["min_gap"]),
      y0_(y0),
      m_(m) {
  if (H_ < 2 * m.R_p || L_ < 2 * m.R_p || W_ < 2 * m.R_p)
    throw Error(fmt::format(
        "domain.L = {:g} m, H = {:g} m and W = {:g} m leave no room for a particle of radius "
        "{:g} m",
        L_, H_, W_, m.R_p));
  const double n = phi_ * L_ * H_ * W_ / (4.0 / 3.0 * pi * m.R_p * m.R_p * m.R_p);
  n_ = checked_particle_count(
      n,
      fmt::format("domain.L = {:g} m, H = {:g} m, W = {:g} m, phi = {:g} and material.R_p = "
                  "{:g} m make",
                  L_, H_, W_, phi_, m.R_p),
      "phi L H W / (4/3 pi R_p^3)", "domain.L, H or W");
}

void SphereCell::initialize(State& s, std::uint64_t seed) const {
  s.resize(0, 3);
  initialize_around(s, 0, seed);
}

void SphereCell::initialize_around(State& s, std::size_t fixed, std::uint64_t seed) const {
  if (fixed > n_)
    throw Error(
        fmt::format("{} particles given beforehand, more than the {} of the domain", fixed, n_));
  if (fixed > 0 && !s.three_d())
    throw Error("the particles given beforehand to a 3D domain have no z coordinates");
  std::vector<std::array<double, 3>> given(fixed);
  for (std::size_t k = 0; k < fixed; ++k) given[k] = {s.x[k], s.y[k], s.z[k]};
  const auto p = pack_spheres(box3(), n_, m_.R_p, min_gap_, seed, given);
  const State before = s;
  s.resize(n_, 3);
  s.t = 0;
  const auto kept = static_cast<Eigen::Index>(fixed);
  for (Eigen::ArrayXd State::*a :
       {&State::vx, &State::vy, &State::vz, &State::omega, &State::omega_x, &State::omega_y})
    (s.*a).head(kept) = (before.*a).head(kept);
  for (std::size_t k = 0; k < n_; ++k) {
    s.x[k] = p[k][0];
    s.y[k] = p[k][1];
    s.z[k] = p[k][2];
    if (k < fixed) continue;
    double uy = 0;
    fluid_velocity(p[k][0], p[k][1], s.vx[k], uy);
    s.omega[k] = fluid_rotation();
  }
}

Schema SphereCell::schema(const char* H_meaning, double H_default) {
  return {{positive("L", "m", 2.5e-6, "length along the flow (x), periodic"),
           positive("H", "m", H_default, H_meaning),
           positive("W", "m", 2.5e-6, "width along the vorticity (z), periodic"),
           ranged("phi", "-", 0.40, 0.0, 0.6, "volume fraction of particles"),
           non_negative("G", "s^-1", 6.4e4, "shear rate"),
           non_negative("min_gap", "m", 1e-9, "least surface gap at placement")}};
}

}  // namespace coagulum
