// lees_edwards_3d: bulk shear of spheres, no walls (MODEL.md §8). Periodic
// in x, y and z; the images across the y faces move at +-G H along x and are
// offset by Delta(t) = G H t (mod L): Lees-Edwards boundary conditions, the
// images being in the box (framework/api/box.hpp) that the pair loop, the
// neighbour list and the aggregate search share. The flow u = G (y - H/2) x̂
// holds across the faces (coordinates are not wrapped during a run: a
// particle that leaves through a y face keeps moving with the extended flow,
// which is the same as re-entering shifted by -Delta in x and -G H in v_x).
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

class LeesEdwards3d final : public Domain {
 public:
  LeesEdwards3d(const Params& p, const Medium& m)
      : L_(p["L"]),
        H_(p["H"]),
        W_(p["W"]),
        phi_(p["phi"]),
        G_(p["G"]),
        min_gap_(p["min_gap"]),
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

  int dimension() const override { return 3; }
  void initialize(State& s, std::uint64_t seed) const override { place(s, seed); }
  std::size_t particle_count() const override { return n_; }
  double min_gap() const override { return min_gap_; }
  // Periodic in x, y and z, sheared: the images along y offset along x.
  Box3 box3() const override {
    return Box3{}.with_period(0, L_).with_period(1, H_).with_period(2, W_).with_shear(1, 0, 0.0);
  }
  std::vector<Wall> walls() const override { return {}; }
  void fluid_velocity(double, double y, double& ux, double& uy) const override {
    ux = G_ * (y - 0.5 * H_);
    uy = 0;
  }
  double fluid_rotation() const override { return -0.5 * G_; }
  double shear_rate() const override { return G_; }
  bool linear_shear_flow(double& u0) const override {
    u0 = -0.5 * G_ * H_;
    return true;
  }
  double volume() const override { return L_ * H_ * W_; }

 private:
  // Dense random placement (pack_spheres, at the offset of t = 0), no two
  // surfaces closer than min_gap; each particle moving with the flow at its
  // centre and spinning with the fluid.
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
    {"lees_edwards_3d",
     "spheres in bulk shear: periodic in x, y and z with Lees-Edwards images across the y faces "
     "(MODEL.md §8)",
     {{positive("L", "m", 2.5e-6, "length along the flow (x)"),
       positive("H", "m", 2.5e-6, "height along the gradient (y), the images' period"),
       positive("W", "m", 2.5e-6, "width along the vorticity (z)"),
       ranged("phi", "-", 0.40, 0.0, 0.6, "volume fraction of particles"),
       non_negative("G", "s^-1", 6.4e4, "shear rate"),
       non_negative("min_gap", "m", 1e-9, "least surface gap at placement")}}},
    [](const Params& p, const Medium& m) { return std::make_unique<LeesEdwards3d>(p, m); }};

}  // namespace
}  // namespace coagulum
