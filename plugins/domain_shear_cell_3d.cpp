// shear_cell_3d: spheres in a box periodic in x and z, with walls at y = 0
// (fixed) and y = H (moving), in the linear shear flow u = G (y - R_p) x̂ with
// zero velocity at y = R_p (MODEL.md §8): the 2D cell of shear_cell_2d with a
// periodic third axis.
#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "framework/api/domain.hpp"
#include "framework/api/error.hpp"
#include "framework/api/registry.hpp"
#include "framework/engine/capacity.hpp"
#include "framework/engine/packing.hpp"

namespace coagulum {
namespace {

class ShearCell3d final : public Domain {
 public:
  ShearCell3d(const Params& p, const Medium& m)
      : L_(p["L"]),
        H_(p["H"]),
        W_(p["W"]),
        phi_(p["phi"]),
        G_(p["G"]),
        min_gap_(p["min_gap"]),
        m_(m) {
    if (H_ < 2 * (m.R_p + min_gap_) || L_ < 2 * m.R_p || W_ < 2 * m.R_p)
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

  int dimension() const override { return 3; }
  void initialize(State& s, std::uint64_t seed) const override { place(s, seed); }
  std::size_t particle_count() const override { return n_; }
  double min_gap() const override { return min_gap_; }
  // Periodic in x and z, walls at y = 0 and y = H.
  Box3 box3() const override {
    return Box3{}.with_period(0, L_).with_walls(1, 0.0, H_).with_period(2, W_);
  }
  std::vector<Wall> walls() const override {
    return {{0.0, +1, 0.0}, {H_, -1, G_ * (H_ - 2 * m_.R_p)}};
  }
  void fluid_velocity(double, double y, double& ux, double& uy) const override {
    ux = G_ * (y - m_.R_p);
    uy = 0;
  }
  double fluid_rotation() const override { return -0.5 * G_; }
  double shear_rate() const override { return G_; }
  bool linear_shear_flow(double& u0) const override {
    u0 = -G_ * m_.R_p;
    return true;
  }
  double volume() const override { return L_ * H_ * W_; }

 private:
  // Dense random placement (pack_spheres: up to phi = 0.6, beyond where
  // random sequential addition stops), no two surfaces closer than min_gap,
  // none closer to a wall than min_gap; each particle moving with the flow at
  // its centre and spinning with the fluid.
  void place(State& s, std::uint64_t seed) const {
    const auto p = pack_spheres(box3(), n_, m_.R_p, min_gap_, seed);
    s.resize(n_, 3);
    s.t = 0;
    for (std::size_t k = 0; k < n_; ++k) {
      s.x[k] = p[k][0];
      s.y[k] = p[k][1];
      s.z[k] = p[k][2];
      double uy = 0;
      fluid_velocity(p[k][0], p[k][1], s.vx[k], uy);
      s.omega[k] = fluid_rotation();
    }
  }
  double L_, H_, W_, phi_, G_, min_gap_;
  std::size_t n_ = 0;
  Medium m_;
};

const Registrar<Domain> registrar{
    {"shear_cell_3d",
     "spheres, periodic in x and z, walls at y = 0 and y = H, linear shear flow (MODEL.md §8)",
     {{positive("L", "m", 2.5e-6, "length along the flow (x), periodic"),
       positive("H", "m", 1.25e-6, "height between the walls (y)"),
       positive("W", "m", 2.5e-6, "width along the vorticity (z), periodic"),
       ranged("phi", "-", 0.40, 0.0, 0.6, "volume fraction of particles"),
       non_negative("G", "s^-1", 6.4e4, "shear rate"),
       non_negative("min_gap", "m", 1e-9, "least surface gap at placement")}}},
    [](const Params& p, const Medium& m) { return std::make_unique<ShearCell3d>(p, m); }};

}  // namespace
}  // namespace coagulum
