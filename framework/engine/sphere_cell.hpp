#pragma once
// What the 3D domains share (shear_cell_3d, lees_edwards_3d): an L x H x W box
// of spheres at volume fraction phi in the linear shear flow
// u = G (y - y0) x̂, placed densely at random (pack_spheres) with each sphere
// moving with the flow at its centre and spinning with the fluid. A domain
// derives from it and gives the box (walls or images) and its walls.
#include <cstdint>

#include "framework/api/domain.hpp"
#include "framework/api/medium.hpp"
#include "framework/api/params.hpp"

namespace coagulum {

class SphereCell : public Domain {
 public:
  int dimension() const override { return 3; }
  void initialize(State& s, std::uint64_t seed) const override;
  // The same around the first `fixed` spheres of s (seed aggregates), which
  // keep their positions, velocities and spins.
  void initialize_around(State& s, std::size_t fixed, std::uint64_t seed) const override;
  std::size_t particle_count() const override { return n_; }
  double min_gap() const override { return min_gap_; }
  void fluid_velocity(double, double y, double& ux, double& uy) const override {
    ux = G_ * (y - y0_);
    uy = 0;
  }
  double fluid_rotation() const override { return -0.5 * G_; }
  double shear_rate() const override { return G_; }
  bool linear_shear_flow(double& u0) const override {
    u0 = -G_ * y0_;
    return true;
  }
  double volume() const override { return L_ * H_ * W_; }

  // The schema of L, H, W, phi, G and min_gap (H's meaning and default given).
  static Schema schema(const char* H_meaning, double H_default);

 protected:
  // From the validated parameters; the flow is zero at y = y0. Throws Error
  // naming the keys when the box cannot hold a sphere or the count is absurd.
  SphereCell(const Params& p, const Medium& m, double y0);
  double L_, H_, W_, phi_, G_, min_gap_, y0_;
  std::size_t n_ = 0;
  Medium m_;
};

}  // namespace coagulum
