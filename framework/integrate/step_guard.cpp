#include "framework/integrate/step_guard.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "framework/api/error.hpp"
#include "framework/integrate/stiffness.hpp"

namespace coagulum::ode {

StepGuard::StepGuard(std::string who, double dt, double max_dt_omega, double stability,
                     bool check_drag, int refine)
    : who_(std::move(who)),
      dt_(dt),
      max_(max_dt_omega),
      stability_(stability),
      check_drag_(check_drag),
      refine_(refine),
      finest_(std::ldexp(dt, -refine)) {
  if (!(max_ <= stability_))
    throw Error(fmt::format("{}: max_dt_omega = {:g} exceeds the stability bound {:g}", who_, max_,
                            stability_));
}

void StepGuard::start(const Scene& scene) {
  if (scene_ == &scene) return;
  const Rates r = fastest_rates(scene);
  if (check_drag_ && dt_ * r.relaxation.value > stability_)
    throw Error(fmt::format(
        "{}: dt = {:.3g} s is beyond the stability limit {:.3g} s of the {} (rate {:.3g} 1/s); "
        "use dt below {:.3g} s",
        who_, dt_, stability_ / r.relaxation.value, r.relaxation.what, r.relaxation.value,
        0.5 * stability_ / r.relaxation.value));
  const ContactModel* cm = scene.profile().contact();
  dh_ = cm ? 1e-4 * cm->constants().delta_c : 0;
  h_scanned_ = scene.has_pair_terms() ? scan_start(scene.profile()) : 0;
  if (refine_ > 0) {
    // The finest step must take the stiffest gap of the profile.
    if (finest_ * r.oscillation.value > max_)
      throw Error(fmt::format(
          "{}: dt / 2^refine = {:.3g} s is too large for the {}: dt omega = {:.3g} exceeds "
          "max_dt_omega = {:g}; raise refine or use dt below {:.3g} s",
          who_, finest_, r.oscillation.what, finest_ * r.oscillation.value, max_,
          std::ldexp(max_ / r.oscillation.value, refine_)));
    envelope_ = scene.has_pair_terms() ? StiffnessEnvelope(scene.profile(), scene.medium().R_p)
                                       : StiffnessEnvelope();
    last_dt_ = 0;
  } else {
    refuse(r.oscillation.value, r.oscillation.what, scene.state.t);
    check_walls(scene);
  }
  scene_ = &scene;
}

double StepGuard::omega_at(const Scene& scene, const Approach& a, double v, double w, double y_lo,
                           double y_hi, double dt, std::string* what) const {
  const double reach = 2 * w * dt;
  const double m = scene.medium().mass(), R2 = 2 * scene.medium().R_p;
  double k_pair = 0, w2_springs = 0;
  if (a.valid && scene.has_pair_terms()) {
    const double range = scene.profile().range();
    const double h_free = std::min(range, std::sqrt(a.r2_free) - R2);
    k_pair = envelope_.over(h_free - reach, std::numeric_limits<double>::infinity());
    if (a.r2_contact_min <= a.r2_contact_max) {
      const double h_deep = std::sqrt(a.r2_contact_min) - R2 - reach;
      k_pair = std::max(k_pair, envelope_.over(h_deep, std::sqrt(a.r2_contact_max) - R2 + reach));
      // The springs of the contact terms stiffen with the contact radius:
      // the deepest contact has the fastest.
      w2_springs = scene.contact_rate2(h_deep);
    }
  }
  double k_wall = 0, H = std::numeric_limits<double>::infinity();
  if (!scene.wall_terms().empty()) {
    for (const Wall& w : scene.domain().walls())
      H = std::min(H, w.side * ((w.side > 0 ? y_lo : y_hi) - w.y) - scene.medium().R_p);
    // A particle closes on a wall at most at its speed relative to the flow,
    // which is along the wall.
    if (std::isfinite(H)) k_wall = wall_stiffness_at(scene, H - 2 * v * dt);
  }
  const double w_pair = std::sqrt(2 * k_pair / m), w_wall = std::sqrt(k_wall / m);
  const double w_springs = std::sqrt(w2_springs);
  if (what) {
    if (w_springs >= std::max(w_pair, w_wall))
      *what = fmt::format("contact springs (rate {:.3g} 1/s)", w_springs);
    else if (w_pair >= w_wall)
      *what = fmt::format("pair stiffness {:.3g} N/m", k_pair);
    else
      *what = fmt::format("wall stiffness {:.3g} N/m at gap {:.3g} m", k_wall, H);
  }
  return std::max({w_pair, w_wall, w_springs});
}

Motion measure_motion(const Scene& scene) {
  const State& s = scene.state;
  const Domain& dom = scene.domain();
  double u0 = 0;
  const bool linear = dom.linear_shear_flow(u0);
  const double G = dom.shear_rate();
  const std::size_t n = s.size();
  // The largest in-plane part and the largest z part, added: a bound on
  // |v - u| that a scheme's own passes reduce the same way.
  double v2 = 0, vz2 = 0, y_lo = std::numeric_limits<double>::infinity(), y_hi = -y_lo;
  for (std::size_t i = 0; i < n; ++i) {
    double ux = G * s.y[i] + u0, uy = 0;
    if (!linear) dom.fluid_velocity(s.x[i], s.y[i], ux, uy);
    const double dx = s.vx[i] - ux, dy = s.vy[i] - uy;
    v2 = std::max(v2, dx * dx + dy * dy);
    if (s.three_d()) vz2 = std::max(vz2, s.vz[i] * s.vz[i]);
    y_lo = std::min(y_lo, s.y[i]);
    y_hi = std::max(y_hi, s.y[i]);
  }
  return {std::sqrt(v2 + vz2), y_lo, y_hi};
}

int StepGuard::level(const Scene& scene, const Approach& a, const Motion& motion, int k_min) {
  const State& s = scene.state;
  const double G = scene.domain().shear_rate();
  const double v = motion.v, y_lo = motion.y_lo, y_hi = motion.y_hi;
  const double r_list =
      2 * scene.medium().R_p + (scene.has_pair_terms() ? scene.profile().range() : 0);
  const double w = 2 * v + std::fabs(G) * r_list;
  // The step just taken, at the state it reached.
  if (last_dt_ > 0) {
    const double w0 = omega_at(scene, a, v, w, y_lo, y_hi, 0.0, nullptr);
    worst_ = std::max(worst_, last_dt_ * w0);
    std::string what;  // the message is made only for a step that is refused
    if (last_dt_ * w0 > stability_ && (omega_at(scene, a, v, w, y_lo, y_hi, 0.0, &what), true))
      throw Error(fmt::format(
          "{}: the step of {:.3g} s ending at t = {:.6e} s met the {} at dt omega = {:.3g}, "
          "beyond the stability bound {:g}; lower max_dt_omega or dt",
          who_, last_dt_, s.t, what, last_dt_ * w0, stability_));
  }
  for (int k = k_min; k <= refine_; ++k) {
    const double dt = std::ldexp(dt_, -k);
    const double w_k = omega_at(scene, a, v, w, y_lo, y_hi, dt, nullptr);
    if (dt * w_k <= max_) {
      last_dt_ = dt;
      return k;
    }
  }
  std::string what;
  const double w_f = omega_at(scene, a, v, w, y_lo, y_hi, finest_, &what);
  throw Error(fmt::format(
      "{}: even the finest step dt / 2^refine = {:.3g} s is too large for the {} the state at "
      "t = {:.6e} s can meet within it: dt omega = {:.3g} exceeds max_dt_omega = {:g}; raise "
      "refine",
      who_, finest_, what, s.t, finest_ * w_f, max_));
}

void StepGuard::check(const Scene& scene) {
  check_walls(scene);
  if (scene.contacts().empty()) return;
  const double R2 = 2 * scene.medium().R_p;
  double r2_min = std::numeric_limits<double>::infinity();
  for (const Contact& c : scene.contacts()) {
    double dx, dy;
    scene.separation(scene.state, c.i, c.j, dx, dy);
    r2_min = std::min(r2_min, dx * dx + dy * dy);
  }
  const double h = std::sqrt(r2_min) - R2;
  if (!(h < h_scanned_)) return;
  check_contacts_at(scene, h);
}

void StepGuard::check(const Scene& scene, const Approach& a) {
  if (!a.valid) {
    check(scene);
    return;
  }
  if (a.wall_gap < std::numeric_limits<double>::infinity())
    check_wall_stiffness(scene, wall_stiffness_at(scene, a.wall_gap), a.wall_gap);
  if (!(a.r2_contact_min < std::numeric_limits<double>::infinity())) return;
  const double h = std::sqrt(a.r2_contact_min) - 2 * scene.medium().R_p;
  if (!(h < h_scanned_)) return;
  check_contacts_at(scene, h);
}

void StepGuard::check_walls(const Scene& scene) const {
  double H = 0;
  const double k = wall_stiffness_now(scene, H);
  check_wall_stiffness(scene, k, H);
}

void StepGuard::check_wall_stiffness(const Scene& scene, double k, double H) const {
  if (k == 0) return;
  const double w = std::sqrt(k / scene.medium().mass());
  // The message is made only for a step that is refused (this runs every step).
  if (dt_ * w > max_)
    refuse(w, fmt::format("wall stiffness {:.3g} N/m at gap {:.3g} m", k, H), scene.state.t);
}

void StepGuard::check_contacts_at(const Scene& scene, double h) const {
  const double k = profile_stiffness(scene.profile(), h, dh_);
  const double w = std::sqrt(2 * k / scene.medium().mass());
  if (dt_ * w > max_) refuse(w, fmt::format("contact stiffness {:.3g} N/m", k), scene.state.t);
}

void StepGuard::refuse(double w, const std::string& what, double t) const {
  if (dt_ * w <= max_) return;
  throw Error(fmt::format(
      "{}: dt = {:.3g} s is too large for the {} met at t = {:.6e} s: dt omega = {:.3g} "
      "exceeds max_dt_omega = {:g} (the stability bound is {:g}; the energy error grows like "
      "(dt omega)^2); use dt below {:.3g} s",
      who_, dt_, what, t, dt_ * w, max_, stability_, max_ / w));
}

}  // namespace coagulum::ode
