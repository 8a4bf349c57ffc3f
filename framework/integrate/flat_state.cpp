#include "framework/integrate/flat_state.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "framework/api/error.hpp"

namespace coagulum::ode {

namespace {
// The state's arrays in the flat order: positions, velocities, spins
// (2D: x y vx vy omega; 3D: x y z vx vy vz omega_x omega_y omega).
template <class S>
auto fields(S& s) {
  using A = std::conditional_t<std::is_const_v<S>, const Eigen::ArrayXd*, Eigen::ArrayXd*>;
  if (s.three_d())
    return std::vector<A>{&s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz, &s.omega_x, &s.omega_y, &s.omega};
  return std::vector<A>{&s.x, &s.y, &s.vx, &s.vy, &s.omega};
}
}  // namespace

std::size_t flat_size(const Scene& scene) {
  return (scene.state.three_d() ? 9 : 5) * scene.state.size() + scene.history.size();
}

void pack(const Scene& scene, double* y) {
  const State& state = scene.state;
  const std::size_t n = state.size();
  const auto a = fields(state);
  for (std::size_t k = 0; k < a.size(); ++k)
    for (std::size_t i = 0; i < n; ++i) y[k * n + i] = (*a[k])[i];
  std::copy(scene.history.begin(), scene.history.end(), y + a.size() * n);
}

void unpack(Scene& scene, const double* y) {
  State& state = scene.state;
  const std::size_t n = state.size();
  const auto a = fields(state);
  for (std::size_t k = 0; k < a.size(); ++k)
    for (std::size_t i = 0; i < n; ++i) (*a[k])[i] = y[k * n + i];
  std::copy(y + a.size() * n, y + a.size() * n + scene.history.size(), scene.history.begin());
}

void rhs(const Scene& scene, double t, const double* y, double* ydot) {
  const std::size_t n = scene.state.size();
  const double mass = scene.medium().mass(), inertia = scene.medium().inertia();
  State s;
  s.resize(n, scene.state.dim);
  s.t = t;
  const auto a = fields(s);
  for (std::size_t k = 0; k < a.size(); ++k)
    for (std::size_t i = 0; i < n; ++i) (*a[k])[i] = y[k * n + i];
  const std::size_t d = s.three_d() ? 3 : 2, m = a.size() * n;
  Forces f;
  scene.compute(s, y + m, f, ydot + m);
  // Positions move with the velocities; velocities with F/m, spins with M/I.
  const std::vector<const Eigen::ArrayXd*> force =
      s.three_d() ? std::vector<const Eigen::ArrayXd*>{&f.fx, &f.fy, &f.fz}
                  : std::vector<const Eigen::ArrayXd*>{&f.fx, &f.fy};
  const std::vector<const Eigen::ArrayXd*> torque =
      s.three_d() ? std::vector<const Eigen::ArrayXd*>{&f.torque_x, &f.torque_y, &f.torque}
                  : std::vector<const Eigen::ArrayXd*>{&f.torque};
  for (std::size_t k = 0; k < d; ++k)
    for (std::size_t i = 0; i < n; ++i) {
      ydot[k * n + i] = (*a[d + k])[i];
      ydot[(d + k) * n + i] = (*force[k])[i] / mass;
    }
  for (std::size_t k = 0; k < torque.size(); ++k)
    for (std::size_t i = 0; i < n; ++i) ydot[(2 * d + k) * n + i] = (*torque[k])[i] / inertia;
}

std::vector<double> component_scales(const Scene& scene) {
  const Medium& m = scene.medium();
  const std::size_t n = scene.state.size();
  const double v = std::sqrt(m.kT() / m.mass());
  const ContactModel* cm = scene.profile().contact();
  const double lh = cm ? cm->constants().delta_c : m.R_p;
  const std::size_t d = scene.state.three_d() ? 3 : 2, w = scene.state.three_d() ? 3 : 1;
  std::vector<double> s(flat_size(scene));
  std::fill(s.begin(), s.begin() + d * n, m.R_p);
  std::fill(s.begin() + d * n, s.begin() + 2 * d * n, v);
  std::fill(s.begin() + 2 * d * n, s.begin() + (2 * d + w) * n, v / m.R_p);
  std::fill(s.begin() + (2 * d + w) * n, s.end(), lh);
  return s;
}

void require_finite(const Scene& scene, const std::string& who, const std::string& hint) {
  const State& s = scene.state;
  const bool ok = std::isfinite(s.x.sum() + s.y.sum() + s.vx.sum() + s.vy.sum() + s.omega.sum() +
                                s.z.sum() + s.vz.sum() + s.omega_x.sum() + s.omega_y.sum()) &&
                  std::all_of(scene.history.begin(), scene.history.end(),
                              [](double v) { return std::isfinite(v); });
  if (!ok)
    throw Error(fmt::format("{}: the state became non-finite at t = {:.6e} s; {}", who, s.t, hint));
}

}  // namespace coagulum::ode
