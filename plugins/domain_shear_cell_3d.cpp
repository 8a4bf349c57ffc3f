// shear_cell_3d: spheres in a box periodic in x and z, with walls at y = 0
// (fixed) and y = H (moving), in the linear shear flow u = G (y - R_p) x̂ with
// zero velocity at y = R_p (MODEL.md §8): the 2D cell of shear_cell_2d with a
// periodic third axis. Placed densely at random (pack_spheres: up to
// phi = 0.6), no two surfaces closer than min_gap, none closer to a wall.
#include <fmt/format.h>

#include "framework/api/error.hpp"
#include "framework/api/registry.hpp"
#include "framework/engine/sphere_cell.hpp"

namespace coagulum {
namespace {

class ShearCell3d final : public SphereCell {
 public:
  ShearCell3d(const Params& p, const Medium& m) : SphereCell(p, m, m.R_p) {
    if (H_ < 2 * (m.R_p + min_gap_))
      throw Error(fmt::format(
          "domain.H = {:g} m leaves no room between the walls for a particle of radius {:g} m "
          "and the gap min_gap = {:g} m",
          H_, m.R_p, min_gap_));
  }
  // Periodic in x and z, walls at y = 0 and y = H.
  Box3 box3() const override {
    return Box3{}.with_period(0, L_).with_walls(1, 0.0, H_).with_period(2, W_);
  }
  std::vector<Wall> walls() const override {
    return {{0.0, +1, 0.0}, {H_, -1, G_ * (H_ - 2 * m_.R_p)}};
  }
};

const Registrar<Domain> registrar{
    {"shear_cell_3d",
     "spheres, periodic in x and z, walls at y = 0 and y = H, linear shear flow (MODEL.md §8)",
     SphereCell::schema("height between the walls (y)", 1.25e-6)},
    [](const Params& p, const Medium& m) { return std::make_unique<ShearCell3d>(p, m); }};

}  // namespace
}  // namespace coagulum
