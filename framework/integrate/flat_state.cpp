#include "framework/integrate/flat_state.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "framework/api/error.hpp"

namespace coagulum::ode {

void pack(const Scene& scene, double* y) {
  const State& state = scene.state;
  const std::size_t n = state.size();
  for (std::size_t i = 0; i < n; ++i) {
    y[i] = state.x[i];
    y[n + i] = state.y[i];
    y[2 * n + i] = state.vx[i];
    y[3 * n + i] = state.vy[i];
    y[4 * n + i] = state.omega[i];
  }
  std::copy(scene.history.begin(), scene.history.end(), y + 5 * n);
}

void unpack(Scene& scene, const double* y) {
  State& state = scene.state;
  const std::size_t n = state.size();
  for (std::size_t i = 0; i < n; ++i) {
    state.x[i] = y[i];
    state.y[i] = y[n + i];
    state.vx[i] = y[2 * n + i];
    state.vy[i] = y[3 * n + i];
    state.omega[i] = y[4 * n + i];
  }
  std::copy(y + 5 * n, y + 5 * n + scene.history.size(), scene.history.begin());
}

void rhs(const Scene& scene, double t, const double* y, double* ydot) {
  const std::size_t n = scene.state.size();
  const double mass = scene.medium().mass(), inertia = scene.medium().inertia();
  State s;
  s.resize(n);
  s.t = t;
  for (std::size_t i = 0; i < n; ++i) {
    s.x[i] = y[i];
    s.y[i] = y[n + i];
    s.vx[i] = y[2 * n + i];
    s.vy[i] = y[3 * n + i];
    s.omega[i] = y[4 * n + i];
  }
  Forces f;
  scene.compute(s, y + 5 * n, f, ydot + 5 * n);
  for (std::size_t i = 0; i < n; ++i) {
    ydot[i] = s.vx[i];
    ydot[n + i] = s.vy[i];
    ydot[2 * n + i] = f.fx[i] / mass;
    ydot[3 * n + i] = f.fy[i] / mass;
    ydot[4 * n + i] = f.torque[i] / inertia;
  }
}

std::vector<double> component_scales(const Scene& scene) {
  const Medium& m = scene.medium();
  const std::size_t n = scene.state.size();
  const double v = std::sqrt(m.kT() / m.mass());
  const ContactModel* cm = scene.profile().contact();
  const double lh = cm ? cm->constants().delta_c : m.R_p;
  std::vector<double> s(flat_size(scene));
  std::fill(s.begin(), s.begin() + 2 * n, m.R_p);
  std::fill(s.begin() + 2 * n, s.begin() + 4 * n, v);
  std::fill(s.begin() + 4 * n, s.begin() + 5 * n, v / m.R_p);
  std::fill(s.begin() + 5 * n, s.end(), lh);
  return s;
}

void require_finite(const Scene& scene, const std::string& who, const std::string& hint) {
  const State& s = scene.state;
  const bool ok = std::isfinite(s.x.sum() + s.y.sum() + s.vx.sum() + s.vy.sum() + s.omega.sum()) &&
                  std::all_of(scene.history.begin(), scene.history.end(),
                              [](double v) { return std::isfinite(v); });
  if (!ok)
    throw Error(fmt::format("{}: the state became non-finite at t = {:.6e} s; {}", who, s.t, hint));
}

}  // namespace coagulum::ode
