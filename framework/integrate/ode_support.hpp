#pragma once
// What the integrator plug-ins share: an estimate of a scene's fastest linear
// rate (for the stability limit of fixed-step schemes), and the common driver
// of the SUNDIALS-based adaptive integrators (rk/dopri5, adams). The flat state,
// its component scales and the finiteness check are in flat_state.hpp.
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "framework/api/error.hpp"
#include "framework/api/integrator.hpp"
#include "framework/api/params.hpp"
#include "framework/engine/profile.hpp"
#include "framework/engine/scene.hpp"
#include "framework/integrate/flat_state.hpp"

namespace coagulum::ode {

// The fastest linear rates of a scene's dynamics, s^-1, split by kind:
//   oscillation: the pair rate sqrt(2 k / m), k = max |dF/dh| of the joined
//     profile from one delta_c beyond the primary minimum out to the range
//     (relative coordinate, reduced mass m/2; contact damping adds alpha_f
//     times this rate), and the wall rate sqrt(k / m) of every wall term;
//   relaxation: the drag rates c_v / m and c_w / I.
struct Rate {
  double value = 0;
  std::string what;
  void consider(double v, std::string w) {
    if (v > value) {
      value = v;
      what = std::move(w);
    }
  }
};
struct Rates {
  Rate oscillation, relaxation;
};

// The tangent stiffness |dF/dh| of the joined profile at h, by central
// differences (set-up and monitoring only, never in the force loop).
inline double profile_stiffness(const NormalProfile& p, double h, double dh) {
  return std::fabs(p.force(h + dh) - p.force(h - dh)) / (2 * dh);
}

// Where the static scan of the pair profile starts: one delta_c beyond the
// primary minimum (or 2 % of the range without a contact model).
inline double scan_start(const NormalProfile& p) {
  if (const ContactModel* cm = p.contact()) {
    const ContactConstants& c = cm->constants();
    return c.h_primary_min - c.delta_c;
  }
  return 0.02 * p.range();
}

inline Rates fastest_rates(const Scene& scene) {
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

// The stiffness of the wall terms at the smallest particle-wall gap of the
// current state, and that gap (wall terms stiffen towards the wall, so the
// particle closest to a wall meets the stiffest one). 0 without walls.
inline double wall_stiffness_now(const Scene& scene, double& H_min) {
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

// The step guard of a fixed-step explicit scheme. With omega the fastest
// oscillation rate and lambda the fastest drag rate, the scheme is stable for
// dt omega and dt lambda below its stability bound (2 for velocity Verlet,
// 2.785 for rk4) and accurate only well below it: the energy of the stiffest
// mode is off by a fraction of order (dt omega)^2. The guard refuses
// dt omega > max_dt_omega (a parameter, at most the stability bound) and
// dt lambda > the stability bound, checked once per scene against the profile
// (from scan_start out), and after every step against the most compressed
// pair in contact when it lies deeper than the scan (the JKR branch stiffens
// monotonically with compression, so that pair is the stiffest, and a hard
// collision may reach further than any static scan assumes) and against the
// wall terms at the particle closest to a wall (a static scan of the wall
// would ask for the stiffness at zero gap, which no particle pushed by
// colloidal forces comes near).
class StepGuard {
 public:
  // check_drag false: the scheme integrates the linear drag exactly, so its
  // rate sets no limit.
  StepGuard(std::string who, double dt, double max_dt_omega, double stability,
            bool check_drag = true)
      : who_(std::move(who)),
        dt_(dt),
        max_(max_dt_omega),
        stability_(stability),
        check_drag_(check_drag) {
    if (!(max_ <= stability_))
      throw Error(fmt::format("{}: max_dt_omega = {:g} exceeds the stability bound {:g}", who_,
                              max_, stability_));
  }
  // Once per scene.
  void start(const Scene& scene) {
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
  // After every step: the most compressed pair in contact, when it lies
  // deeper than the static scan reached.
  void check(const Scene& scene) {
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

 private:
  void check_walls(const Scene& scene) const {
    double H = 0;
    const double k = wall_stiffness_now(scene, H);
    if (k == 0) return;
    const double w = std::sqrt(k / scene.medium().mass());
    refuse(w, fmt::format("wall stiffness {:.3g} N/m at gap {:.3g} m", k, H), scene.state.t);
  }
  void check_contacts_at(const Scene& scene, double h) const {
    const double k = profile_stiffness(scene.profile(), h, dh_);
    const double w = std::sqrt(2 * k / scene.medium().mass());
    if (dt_ * w > max_) refuse(w, fmt::format("contact stiffness {:.3g} N/m", k), scene.state.t);
  }
  void refuse(double w, const std::string& what, double t) const {
    if (dt_ * w <= max_) return;
    throw Error(fmt::format(
        "{}: dt = {:.3g} s is too large for the {} met at t = {:.6e} s: dt omega = {:.3g} "
        "exceeds max_dt_omega = {:g} (the stability bound is {:g}; the energy error grows like "
        "(dt omega)^2); use dt below {:.3g} s",
        who_, dt_, what, t, dt_ * w, max_, stability_, max_ / w));
  }
  std::string who_;
  double dt_, max_, stability_, dh_ = 0, h_scanned_ = 0;
  bool check_drag_;
  const Scene* scene_ = nullptr;
};

// The driver shared by the SUNDIALS integrators. The solver takes one internal
// step at a time (ONE_STEP mode) toward a stop time equal to the requested
// time, so the last step lands on it exactly; after every accepted step the
// scene's state is updated and Scene::end_step runs, and when that reports a
// discontinuous change the solver restarts from the new state (re-created when
// the size of the state changed).
class AdaptiveIntegrator : public Integrator {
 public:
  AdaptiveIntegrator(std::string name, const Params& p)
      : name_(std::move(name)),
        rtol_(p["rtol"]),
        atol_(p["atol"]),
        dt_max_(p["dt_max"]),
        dt_min_(p["dt_min"]) {
    if (dt_min_ >= dt_max_)
      throw Error(fmt::format("{}: dt_min = {:g} s must be below dt_max = {:g} s", name_, dt_min_,
                              dt_max_));
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw Error(name_ + ": cannot create a context");
  }
  ~AdaptiveIntegrator() override {
    destroy_vectors();
    SUNContext_Free(&ctx_);
  }
  AdaptiveIntegrator(const AdaptiveIntegrator&) = delete;
  AdaptiveIntegrator& operator=(const AdaptiveIntegrator&) = delete;

  void advance_to(Scene& scene, double t_target) override {
    if (!(t_target > scene.state.t)) return;
    if (!std::isfinite(t_target))
      throw Error(fmt::format("{}: the requested time {} is not finite", name_, t_target));
    if (needs_restart(scene)) restart(scene);
    set_stop_time(t_target);
    for (;;) {
      double t = scene.state.t;
      messages_.clear();
      const int flag = step(t_target, t);
      if (rhs_error_) std::rethrow_exception(std::exchange(rhs_error_, nullptr));
      if (flag < 0) throw failure(flag, t);
      const bool reached = flag == 1;  // CV_TSTOP_RETURN == ARK_TSTOP_RETURN == 1
      unpack(scene, N_VGetArrayPointer(y_));
      scene.state.t = reached ? t_target : t;
      require_finite(scene, name_, "reduce rtol/atol or dt_max");
      ++steps_;
      // The solver refuses to shrink a failing step below dt_min (a failure,
      // reported above). A step clipped short by a stop time may be tiny, and
      // the steps after it grow back by a bounded factor each; a run of many
      // successive steps below dt_min is a collapse.
      if (reached || last_step() >= dt_min_)
        small_steps_ = 0;
      else if (++small_steps_ > 50)
        throw Error(fmt::format(
            "{}: the step size collapsed to {:.3e} s (below dt_min = {:.3e} s for 50 steps) at "
            "t = {:.6e} s; the scene is singular there (e.g. overlapping particles) or too "
            "stiff for this method",
            name_, last_step(), dt_min_, scene.state.t));
      if (scene.end_step()) {
        restart(scene);
        if (!reached) set_stop_time(t_target);
      }
      if (reached) break;
    }
    remember(scene);
  }
  std::uint64_t steps() const override { return steps_; }
  // Nothing beyond the scene is saved: a restored run restarts the solver from
  // the scene's state (at order 1 for Adams), which agrees with the
  // uninterrupted run to within the tolerances, not bit for bit.
  void restore_state(const std::vector<double>&, std::uint64_t steps) override {
    steps_ = steps;
    scene_ = nullptr;
  }

 protected:
  // The solver-specific part. create/reinit start the solver at t0 from y_
  // (create: y_ has a new length; reinit: same length, new values).
  virtual void create(double t0) = 0;
  virtual void reinit(double t0) = 0;
  virtual void set_stop_time(double t) = 0;
  // One internal step toward tout: 0 (a step), 1 (the stop time was reached),
  // < 0 (failure); t is the time reached.
  virtual int step(double tout, double& t) = 0;
  virtual double last_step() const = 0;
  virtual std::string flag_name(int flag) const = 0;

  static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<AdaptiveIntegrator*>(user);
    try {
      const double* yy = N_VGetArrayPointer(y);
      double* yd = N_VGetArrayPointer(ydot);
      const auto n = static_cast<std::size_t>(N_VGetLength(y));
      for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(yy[i])) return 1;  // recoverable: the solver retries a smaller step
      ode::rhs(*self->scene_, t, yy, yd);
      for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(yd[i])) return 1;
      return 0;
    } catch (...) {
      self->rhs_error_ = std::current_exception();
      return -1;
    }
  }
  static void on_error(int code, const char*, const char* function, char* msg, void* user) {
    auto* self = static_cast<AdaptiveIntegrator*>(user);
    if (code < 0 || code == 99) {  // errors and warnings (99: CV_WARNING / ARK_WARNING)
      if (!self->messages_.empty()) self->messages_ += "; ";
      self->messages_ += fmt::format("{}: {}", function, msg);
    }
  }

  std::string name_;
  double rtol_, atol_, dt_max_, dt_min_;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr, abstol_ = nullptr;
  Scene* scene_ = nullptr;

 private:
  Error failure(int flag, double t) const {
    std::string hint;
    switch (flag) {
      case -3:  // CV_ERR_FAILURE / ARK_ERR_FAILURE
      case -4:  // CV_CONV_FAILURE / ARK_CONV_FAILURE
        hint = fmt::format(
            "; the step size collapsed toward dt_min = {:.3e} s: the scene is singular there or "
            "too stiff for this method",
            dt_min_);
        break;
      case -2: hint = "; rtol/atol are below what double precision can deliver"; break;
      case -8:
      case -9:
      case -10:
      case -11: hint = "; the forces became non-finite (overlapping particles?)"; break;
      default: break;
    }
    return Error(fmt::format("{}: the solver failed ({}) at t = {:.6e} s{}{}", name_,
                             flag_name(flag), t, messages_.empty() ? "" : ": " + messages_, hint));
  }
  bool needs_restart(const Scene& scene) const {
    if (scene_ != &scene || !y_ || scene.state.t != t_last_) return true;
    if (static_cast<std::size_t>(N_VGetLength(y_)) != flat_size(scene)) return true;
    std::vector<double> now(flat_size(scene));
    pack(scene, now.data());
    return now != y_last_;
  }
  void remember(const Scene& scene) {
    y_last_.resize(flat_size(scene));
    pack(scene, y_last_.data());
    t_last_ = scene.state.t;
  }
  void destroy_vectors() {
    if (y_) N_VDestroy(y_);
    if (abstol_) N_VDestroy(abstol_);
    y_ = abstol_ = nullptr;
  }
  void restart(Scene& scene) {
    const std::size_t n = flat_size(scene);
    const bool resized = !y_ || static_cast<std::size_t>(N_VGetLength(y_)) != n;
    if (resized) {
      destroy_vectors();
      y_ = N_VNew_Serial(static_cast<sunindextype>(n), ctx_);
      abstol_ = N_VNew_Serial(static_cast<sunindextype>(n), ctx_);
      if (!y_ || !abstol_) throw Error(name_ + ": out of memory");
    }
    const std::vector<double> s = component_scales(scene);
    double* a = N_VGetArrayPointer(abstol_);
    for (std::size_t i = 0; i < n; ++i) a[i] = atol_ * s[i];
    pack(scene, N_VGetArrayPointer(y_));
    scene_ = &scene;
    if (resized || !started_)
      create(scene.state.t);
    else
      reinit(scene.state.t);
    started_ = true;
  }

  std::exception_ptr rhs_error_;
  std::string messages_;
  std::vector<double> y_last_;
  double t_last_ = 0;
  bool started_ = false;
  std::uint64_t steps_ = 0;
  int small_steps_ = 0;
};

// The schema entries every adaptive integrator shares.
inline std::vector<ParamSpec> adaptive_params(double rtol, double atol) {
  return {positive("rtol", "-", rtol, "relative tolerance"),
          positive("atol", "-", atol,
                   "absolute tolerance in units of the component scales: R_p (positions), "
                   "sqrt(k_B T/m) (velocities), sqrt(k_B T/m)/R_p (spins), delta_c (springs)"),
          positive("dt_max", "s", 1e-10,
                   "largest step: the guard against steps that grow without bound where "
                   "no force acts and then jump over an interaction"),
          positive("dt_min", "s", 1e-18,
                   "smallest step; an integration needing a smaller one stops with an error")};
}

}  // namespace coagulum::ode
