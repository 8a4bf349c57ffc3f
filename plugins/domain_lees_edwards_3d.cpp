// lees_edwards_3d: bulk shear of spheres, no walls (MODEL.md §8). Periodic
// in x, y and z; the images across the y faces move at +-G H along x and are
// offset by Delta(t) = G H t (mod L): Lees-Edwards boundary conditions, the
// images being in the box (framework/api/box.hpp) that the pair loop, the
// neighbour list and the aggregate search share (Scene::box3_at gives the
// offset of a time). The flow u = G (y - H/2) x̂ holds across the faces:
// coordinates are not wrapped during a run, and a particle that leaves
// through a y face keeps moving with the extended flow, which is the same as
// re-entering shifted by -Delta in x and -G H in v_x.
#include "framework/api/registry.hpp"
#include "framework/engine/sphere_cell.hpp"

namespace coagulum {
namespace {

class LeesEdwards3d final : public SphereCell {
 public:
  LeesEdwards3d(const Params& p, const Medium& m) : SphereCell(p, m, 0.5 * p["H"]) {}
  // Periodic in x, y and z, sheared: the images along y offset along x.
  Box3 box3() const override {
    return Box3{}.with_period(0, L_).with_period(1, H_).with_period(2, W_).with_shear(1, 0, 0.0);
  }
  std::vector<Wall> walls() const override { return {}; }
};

const Registrar<Domain> registrar{
    {"lees_edwards_3d",
     "spheres in bulk shear: periodic in x, y and z with Lees-Edwards images across the y faces "
     "(MODEL.md §8)",
     SphereCell::schema("height along the gradient (y), the images' period", 2.5e-6)},
    [](const Params& p, const Medium& m) { return std::make_unique<LeesEdwards3d>(p, m); }};

}  // namespace
}  // namespace coagulum
