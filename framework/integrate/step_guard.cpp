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
                     bool check_drag)
    : who_(std::move(who)),
      dt_(dt),
      max_(max_dt_omega),
      stability_(stability),
      check_drag_(check_drag) {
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
  refuse(r.oscillation.value, r.oscillation.what, scene.state.t);
  check_walls(scene);
  const ContactModel* cm = scene.profile().contact();
  dh_ = cm ? 1e-4 * cm->constants().delta_c : 0;
  h_scanned_ = scene.has_pair_terms() ? scan_start(scene.profile()) : 0;
  scene_ = &scene;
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

void StepGuard::check_walls(const Scene& scene) const {
  double H = 0;
  const double k = wall_stiffness_now(scene, H);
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
