#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <limits>

namespace coagulum {

// The particles, structure of arrays: positions (m), velocities (m s^-1) and
// angular velocities (rad s^-1). A 2D state (dim 2, the paper's discs) has
// x, y, vx, vy and the spin omega about z; the 3D arrays (z, vz, omega_x,
// omega_y) are then empty. A 3D state (spheres, MODEL.md §8) has all of them
// at the particle count, omega being the z component of the angular velocity.
struct State {
  Eigen::ArrayXd x, y, vx, vy, omega;
  Eigen::ArrayXd z, vz, omega_x, omega_y;  // 3D only
  double t = 0;
  int dim = 2;

  std::size_t size() const { return static_cast<std::size_t>(x.size()); }
  bool three_d() const { return dim == 3; }
  // n particles at rest at the origin, in the state's dimension.
  void resize(std::size_t n) {
    const auto m = static_cast<Eigen::Index>(n);
    const auto m3 = dim == 3 ? m : Eigen::Index{0};
    x.setZero(m);
    y.setZero(m);
    vx.setZero(m);
    vy.setZero(m);
    omega.setZero(m);
    z.setZero(m3);
    vz.setZero(m3);
    omega_x.setZero(m3);
    omega_y.setZero(m3);
  }
  void resize(std::size_t n, int dimension) {
    dim = dimension;
    resize(n);
  }
};

// How close the pairs of an evaluated state come (squared centre distances,
// m^2): the nearest pair within the pair range that is not in contact, and
// the most and the least compressed pairs in contact (infinite, or -infinite
// for r2_contact_max, where there is none); and the smallest gap H between
// a particle's surface and a wall (m; infinite where the scene has no wall
// terms). valid: an evaluation filled it in.
struct Approach {
  double r2_free = std::numeric_limits<double>::infinity();
  double r2_contact_min = std::numeric_limits<double>::infinity();
  double r2_contact_max = -std::numeric_limits<double>::infinity();
  double wall_gap = std::numeric_limits<double>::infinity();
  bool valid = false;
  void merge(const Approach& o) {
    r2_free = std::min(r2_free, o.r2_free);
    r2_contact_min = std::min(r2_contact_min, o.r2_contact_min);
    r2_contact_max = std::max(r2_contact_max, o.r2_contact_max);
    wall_gap = std::min(wall_gap, o.wall_gap);
  }
};

// Forces and torques on every particle (N, N m): in 2D fx, fy and the torque
// about z; in 3D also fz and the torque's x and y components; and the
// closest approach of the pairs at the state they belong to.
struct Forces {
  Eigen::ArrayXd fx, fy, torque;
  Eigen::ArrayXd fz, torque_x, torque_y;  // 3D only
  Approach approach;
  void reset(std::size_t n, int dim = 2) {
    const auto m = static_cast<Eigen::Index>(n);
    const auto m3 = dim == 3 ? m : Eigen::Index{0};
    fx.setZero(m);
    fy.setZero(m);
    torque.setZero(m);
    fz.setZero(m3);
    torque_x.setZero(m3);
    torque_y.setZero(m3);
    approach = {};
  }
};

}  // namespace coagulum
