#include "framework/integrate/stiffness.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace coagulum::ode {

double profile_stiffness(const NormalProfile& p, double h, double dh) {
  return std::fabs(p.force(h + dh) - p.force(h - dh)) / (2 * dh);
}

double scan_start(const NormalProfile& p) {
  if (const ContactModel* cm = p.contact()) {
    const ContactConstants& c = cm->constants();
    return c.h_primary_min - c.delta_c;
  }
  return 0.02 * p.range();
}

Rates fastest_rates(const Scene& scene) {
  const Medium& med = scene.medium();
  const double m = med.mass(), I = med.inertia();
  Rates r;
  auto max_slope = [](auto&& F, double lo, double hi, int n) {
    double k = 0, F0 = F(lo);
    const double dh = (hi - lo) / n;
    for (int i = 1; i <= n; ++i) {
      const double F1 = F(lo + i * dh);
      k = std::max(k, std::fabs(F1 - F0) / dh);
      F0 = F1;
    }
    return k;
  };
  if (scene.has_pair_terms()) {
    const NormalProfile& p = scene.profile();
    auto F = [&](double h) { return p.force(h); };
    const double lo = scan_start(p), near = p.contact() ? p.h_x() : 0.0;
    // Fine near contact (where every stiff term lives), coarse further out.
    const double mid = std::min(p.range(), near + 5e-9 + 0.05 * med.R_p);
    double k = max_slope(F, lo, mid, 20000);
    if (p.range() > mid) k = std::max(k, max_slope(F, mid, p.range(), 2000));
    r.oscillation.consider(std::sqrt(2 * k / m), fmt::format("pair stiffness {:.3g} N/m", k));
  }
  double cv = 0, cw = 0;
  for (const auto& t : scene.particle_terms()) {
    cv += t->translational_coefficient();
    cw += t->rotational_coefficient();
  }
  r.relaxation.consider(cv / m, "translational drag");
  r.relaxation.consider(cw / I, "rotational drag");
  return r;
}

double wall_stiffness_now(const Scene& scene, double& H_min) {
  H_min = std::numeric_limits<double>::infinity();
  if (scene.wall_terms().empty() || scene.domain().walls().empty()) return 0;
  const State& s = scene.state;
  for (const Wall& w : scene.domain().walls()) {
    const double extreme = w.side > 0 ? s.y.minCoeff() : s.y.maxCoeff();
    H_min = std::min(H_min, w.side * (extreme - w.y) - scene.medium().R_p);
  }
  const double dH = 1e-4 * 1e-9;
  double k = 0;
  for (const auto& t : scene.wall_terms())
    if (H_min < t->range()) k += std::fabs(t->force(H_min + dH) - t->force(H_min - dH)) / (2 * dH);
  return k;
}

}  // namespace coagulum::ode
