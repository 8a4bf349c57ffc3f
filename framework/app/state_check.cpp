// The checks of a particle state (framework/app/state_check.hpp): a state no
// run can be in, a particle that left the domain.
#include "framework/app/state_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "framework/api/domain.hpp"
#include "framework/api/state.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/scene.hpp"

namespace coagulum {

namespace {

// Whether particle i's centre lies in the domain, on the scene's boxes (the
// domain makes its box anew at every call; the escape check runs after
// every sample).
bool inside(const Scene& scene, const State& s, std::size_t i) {
  return s.three_d() ? scene.box3().contains({s.x[i], s.y[i], s.z[i]})
                     : scene.box().contains({s.x[i], s.y[i]});
}

}  // namespace

std::string state_problem(const Scene& scene, const State& s, double R_p) {
  const std::size_t n = s.size();
  const bool three = scene.dimension() == 3;
  if (s.dim != scene.dimension())
    return fmt::format("it is a {}D state, and the scenario's domain is {}D", s.dim,
                       scene.dimension());
  const auto m = static_cast<Eigen::Index>(n);
  const auto m3 = three ? m : Eigen::Index{0};
  if (s.y.size() != m || s.vx.size() != m || s.vy.size() != m || s.omega.size() != m ||
      s.z.size() != m3 || s.vz.size() != m3 || s.omega_x.size() != m3 || s.omega_y.size() != m3)
    return "its arrays differ in length";
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(s.vx[i]) ||
        !std::isfinite(s.vy[i]) || !std::isfinite(s.omega[i]))
      return fmt::format(
          "particle {} has a value that is not finite (x = {}, y = {}, vx = {}, "
          "vy = {}, omega = {})",
          i, s.x[i], s.y[i], s.vx[i], s.vy[i], s.omega[i]);
    if (three && (!std::isfinite(s.z[i]) || !std::isfinite(s.vz[i]) ||
                  !std::isfinite(s.omega_x[i]) || !std::isfinite(s.omega_y[i])))
      return fmt::format(
          "particle {} has a value that is not finite (z = {}, vz = {}, omega_x = {}, "
          "omega_y = {})",
          i, s.z[i], s.vz[i], s.omega_x[i], s.omega_y[i]);
    if (three && !inside(scene, s, i))
      return fmt::format(
          "particle {} at (x, y, z) = ({:.6g}, {:.6g}, {:.6g}) m is outside the domain", i, s.x[i],
          s.y[i], s.z[i]);
    if (!three && !inside(scene, s, i))
      return fmt::format("particle {} at (x, y) = ({:.6g}, {:.6g}) m is outside the domain", i,
                         s.x[i], s.y[i]);
  }
  // Sorted by x (wrapped, with the images of the first R_p beyond the period),
  // each centre needs comparing only with those less than R_p further on.
  const bool periodic = three ? scene.box3().periodic(0) : scene.box().periodic(0);
  const double L = periodic ? (three ? scene.box3().period(0) : scene.box().period(0)) : 0;
  std::vector<std::pair<double, std::size_t>> by_x;
  by_x.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = three ? scene.box3().wrap(0, s.x[i]) : scene.box().wrap(0, s.x[i]);
    by_x.emplace_back(x, i);
    if (L > 0 && x < R_p) by_x.emplace_back(x + L, i);
  }
  std::sort(by_x.begin(), by_x.end());
  for (std::size_t a = 0; a < by_x.size(); ++a)
    for (std::size_t b = a + 1; b < by_x.size() && by_x[b].first - by_x[a].first < R_p; ++b) {
      const std::size_t i = by_x[a].second, j = by_x[b].second;
      if (i == j) continue;
      if (const double r = std::sqrt(scene.distance2(s, i, j)); r < R_p)
        return fmt::format(
            "particles {} and {} are {:.6g} m apart, centre to centre, less than R_p = {:.6g} m",
            std::min(i, j), std::max(i, j), r, R_p);
    }
  return {};
}

std::string escape_problem(const Scenario& sc, const Scene& scene, const State& s) {
  const Domain& d = scene.domain();
  const bool three = s.three_d();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s.x[i], y = s.y[i], z = three ? s.z[i] : 0.0;
    const bool finite = std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
    if (finite && inside(scene, s, i)) continue;
    std::string where = "outside the domain";
    for (const Wall& w : d.walls())
      if (!(w.side * (y - w.y) >= 0)) where = fmt::format("beyond the wall at y = {:.6g} m", w.y);
    if (!finite) where = "not finite";
    const std::string centre = three ? fmt::format("(x, y, z) = ({:.6g}, {:.6g}, {:.6g})", x, y, z)
                                     : fmt::format("(x, y) = ({:.6g}, {:.6g})", x, y);
    return fmt::format(
        "particle {} left the domain by t = {:.6g} s: its centre {} m is {} ({})", i, s.t, centre,
        where,
        sc.has_interaction("hydration_wall") || d.walls().empty()
            ? "a smaller time step (integrator) may keep it in"
            : "nothing keeps particles off the walls without the `hydration_wall` interaction: "
              "add it to interactions, or take a smaller time step (integrator)");
  }
  return {};
}

}  // namespace coagulum
