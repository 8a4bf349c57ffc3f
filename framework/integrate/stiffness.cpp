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

StiffnessEnvelope::StiffnessEnvelope(const NormalProfile& p, double R_p) : p_(&p) {
  const ContactModel* cm = p.contact();
  h_x_ = cm ? p.h_x() : 0.0;
  dh_ = cm ? 1e-4 * cm->constants().delta_c : 1e-4 * 1e-9;
  const double lo = scan_start(p), range = p.range();
  const double mid = std::min(range, h_x_ + 5e-9 + 0.05 * R_p);
  auto add = [&](double a, double b, int n) {
    for (int i = 0; i < n; ++i) h_.push_back(a + (b - a) * i / n);
  };
  if (mid > lo) add(lo, mid, 20000);
  if (range > std::max(lo, mid)) add(std::max(lo, mid), range, 8000);
  h_.push_back(range);
  // h_x is a node: no interval mixes the JKR branch with the DLVO side.
  if (cm && h_x_ > h_.front() && h_x_ < h_.back()) {
    const auto at = std::lower_bound(h_.begin(), h_.end(), h_x_);
    if (*at != h_x_) h_.insert(at, h_x_);
  }
  // The slope at each end of each interval (one-sided at h_x, from the
  // interval's side), and the interval's value the larger of the two: a slope
  // that is monotone within an interval reaches no more. Then each interval
  // takes its neighbours' values on the same side of h_x too, which covers a
  // maximum of the slope inside an interval.
  const std::size_t m = h_.size() - 1;
  std::vector<double> k(m);
  for (std::size_t i = 0; i < m; ++i) {
    const double a = h_[i], b = h_[i + 1], e = 1e-3 * (b - a);
    const double ka = std::fabs(p.force(a + e) - p.force(a)) / e;
    const double kb = std::fabs(p.force(b) - p.force(b - e)) / e;
    const double kmean = std::fabs(p.force(b) - p.force(a)) / (b - a);
    k[i] = std::max({ka, kb, kmean});
  }
  auto same_side = [&](std::size_t i, std::size_t j) { return (h_[i] < h_x_) == (h_[j] < h_x_); };
  std::vector<double> d(k);
  for (std::size_t i = 0; i < m; ++i) {
    if (i > 0 && same_side(i, i - 1)) d[i] = std::max(d[i], k[i - 1]);
    if (i + 1 < m && same_side(i, i + 1)) d[i] = std::max(d[i], k[i + 1]);
  }
  to_contact_.assign(m + 1, 0.0);
  to_range_.assign(m + 1, 0.0);
  for (std::size_t i = m; i-- > 0;) {
    to_range_[i] = std::max(to_range_[i + 1], d[i]);
    to_contact_[i] = h_[i] < h_x_ ? std::max(to_contact_[i + 1], d[i]) : 0.0;
  }
}

double StiffnessEnvelope::over(double a, double b) const {
  if (!p_ || h_.empty() || a >= h_.back()) return 0;
  const std::vector<double>& tab = b >= h_x_ ? to_range_ : to_contact_;
  if (a < h_.front()) return std::max(tab.front(), profile_stiffness(*p_, a, dh_));
  const auto i = static_cast<std::size_t>(std::upper_bound(h_.begin(), h_.end(), a) - h_.begin());
  return tab[i - 1];
}

double wall_stiffness_at(const Scene& scene, double H) {
  const double dH = 1e-4 * 1e-9;
  double k = 0;
  for (const auto& t : scene.wall_terms())
    if (H < t->range()) k += std::fabs(t->force(H + dH) - t->force(H - dH)) / (2 * dH);
  return k;
}

double wall_stiffness_now(const Scene& scene, double& H_min) {
  H_min = std::numeric_limits<double>::infinity();
  if (scene.wall_terms().empty() || scene.domain().walls().empty()) return 0;
  const State& s = scene.state;
  for (const Wall& w : scene.domain().walls()) {
    const double extreme = w.side > 0 ? s.y.minCoeff() : s.y.maxCoeff();
    H_min = std::min(H_min, w.side * (extreme - w.y) - scene.medium().R_p);
  }
  return wall_stiffness_at(scene, H_min);
}

}  // namespace coagulum::ode
