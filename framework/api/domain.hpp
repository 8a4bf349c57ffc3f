#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "framework/api/box.hpp"
#include "framework/api/error.hpp"
#include "framework/api/medium.hpp"
#include "framework/api/state.hpp"

namespace coagulum {

// A flat wall at y = y, with its outward normal (+1: particles live above it,
// -1: below) and its velocity along x.
struct Wall {
  double y = 0;
  int side = +1;
  double vx = 0;
};

// The space the particles live in, the imposed flow, and the initial state.
class Domain {
 public:
  virtual ~Domain() = default;
  virtual void initialize(State& s, std::uint64_t seed) const = 0;
  // Random placement around particles given beforehand (seed aggregates): s
  // holds `fixed` particles, which stay first and unchanged; the domain adds
  // the rest of its initial state by the rules of initialize, keeping them off
  // the fixed ones by the same least gap. Domains that cannot do so say so.
  virtual void initialize_around(State& /*s*/, std::size_t /*fixed*/,
                                 std::uint64_t /*seed*/) const {
    throw Error("this domain cannot place particles around seed aggregates");
  }
  // How many particles initialize places (0 when the domain fixes no count),
  // and the least surface gap it keeps between particles and from the walls (m).
  virtual std::size_t particle_count() const { return 0; }
  virtual double min_gap() const { return 0; }
  // The dimension of the particles' space: 2 (discs, the paper's model) or 3
  // (spheres, MODEL.md §8). A 3D domain's initial state has dim 3.
  virtual int dimension() const { return 2; }
  // The box (box.hpp): which axes are periodic and with what period, which
  // bounded by walls. Unbounded unless overridden. box() is a 2D domain's,
  // box3() a 3D domain's.
  virtual Box2 box() const { return {}; }
  virtual Box3 box3() const { return {}; }
  bool periodic_x() const { return box().periodic(0); }
  double Lx() const { return box().period(0); }  // period when periodic_x(), else 0
  // The walls of the box's walled y axis (those at a finite y) with their
  // velocities along x: at rest unless overridden (at the box's walls).
  virtual std::vector<Wall> walls() const {
    const bool walled = dimension() == 3 ? box3().walled(1) : box().walled(1);
    const double lo = dimension() == 3 ? box3().lo(1) : box().lo(1);
    const double hi = dimension() == 3 ? box3().hi(1) : box().hi(1);
    std::vector<Wall> w;
    if (walled && std::isfinite(lo)) w.push_back({lo, +1, 0.0});
    if (walled && std::isfinite(hi)) w.push_back({hi, -1, 0.0});
    return w;
  }
  // Whether a particle centre at (x, y) lies in the domain: on the particles'
  // side of every wall (whatever the radius; a periodic x is never left).
  bool contains(double x, double y) const {
    return dimension() == 3 ? box3().contains({x, y, 0.0}) : box().contains({x, y});
  }
  bool contains(double x, double y, double z) const {
    return dimension() == 3 ? box3().contains({x, y, z}) : box().contains({x, y});
  }
  // The undisturbed fluid velocity at (x, y) and its local rotation rate omega/2.
  virtual void fluid_velocity(double /*x*/, double /*y*/, double& ux, double& uy) const {
    ux = 0;
    uy = 0;
  }
  virtual double fluid_rotation() const { return 0; }
  virtual double shear_rate() const { return 0; }  // G, 0 when quiescent
  // True when the flow is u = (G y + u0, 0) everywhere (G = shear_rate()):
  // a particle term may then evaluate its drag in one loop over the particles
  // (ParticleTerm::add_block).
  virtual bool linear_shear_flow(double& u0) const {
    u0 = 0;
    return false;
  }
  virtual double area() const { return 0; }    // A_T (2D), 0 when unbounded
  virtual double volume() const { return 0; }  // V_T (3D), 0 when unbounded
};

}  // namespace coagulum
