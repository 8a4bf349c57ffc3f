#pragma once
#include <Eigen/Core>
#include <cstddef>

namespace coagulum {

// The particles, structure of arrays: positions (m), velocities (m s^-1) and
// rotation rates about z (rad s^-1).
struct State {
  Eigen::ArrayXd x, y, vx, vy, omega;
  double t = 0;

  std::size_t size() const { return static_cast<std::size_t>(x.size()); }
  void resize(std::size_t n) {
    const auto m = static_cast<Eigen::Index>(n);
    x.setZero(m);
    y.setZero(m);
    vx.setZero(m);
    vy.setZero(m);
    omega.setZero(m);
  }
};

// Forces and torques on every particle (N, N m).
struct Forces {
  Eigen::ArrayXd fx, fy, torque;
  void reset(std::size_t n) {
    const auto m = static_cast<Eigen::Index>(n);
    fx.setZero(m);
    fy.setZero(m);
    torque.setZero(m);
  }
};

}  // namespace coagulum
