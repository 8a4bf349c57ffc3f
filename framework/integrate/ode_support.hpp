#pragma once
// The common driver of the SUNDIALS-based adaptive integrators (rk/dopri5,
// adams). The flat state is in flat_state.hpp, the stiffness estimate in
// stiffness.hpp, the step guard of fixed-step schemes in step_guard.hpp.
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
