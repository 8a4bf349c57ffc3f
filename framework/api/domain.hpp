#pragma once
#include <cstdint>
#include <vector>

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
  virtual bool periodic_x() const { return false; }
  virtual double Lx() const { return 0; }  // period when periodic_x()
  virtual std::vector<Wall> walls() const { return {}; }
  // Whether a particle centre at (x, y) lies in the domain: on the particles'
  // side of every wall (whatever the radius; a periodic x is never left).
  virtual bool contains(double /*x*/, double y) const {
    for (const Wall& w : walls())
      if (!(w.side * (y - w.y) >= 0)) return false;
    return true;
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
  virtual double area() const { return 0; }  // A_T, 0 when unbounded
};

}  // namespace coagulum
