#include "framework/integrate/sundials_driver.hpp"

#include <arkode/arkode_butcher_erk.h>
#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <utility>

#include "framework/api/error.hpp"
#include "framework/engine/scene.hpp"
#include "framework/integrate/flat_state.hpp"

namespace coagulum::ode {

// The driver loop, shared by the solvers; a solver supplies the
// solver-specific part (the virtual functions below).
class SundialsDriver {
 public:
  SundialsDriver(std::string name, const Params& p)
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
  virtual ~SundialsDriver() {
    destroy_vectors();
    SUNContext_Free(&ctx_);
  }
  SundialsDriver(const SundialsDriver&) = delete;
  SundialsDriver& operator=(const SundialsDriver&) = delete;

  void advance_to(Scene& scene, double t_target) {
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
  std::uint64_t steps() const { return steps_; }
  void restore_state(std::uint64_t steps) {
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
    auto* self = static_cast<SundialsDriver*>(user);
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
    auto* self = static_cast<SundialsDriver*>(user);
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

namespace {

// CVODE with CV_ADAMS and fixed-point iteration (no Jacobian: the Adams
// methods are for non-stiff problems).
class CvodeAdams final : public SundialsDriver {
 public:
  CvodeAdams(std::string name, const Params& p, int max_order)
      : SundialsDriver(std::move(name), p), max_order_(max_order) {}
  ~CvodeAdams() override { release(); }

 protected:
  void create(double t0) override {
    release();
    mem_ = CVodeCreate(CV_ADAMS, ctx_);
    if (!mem_) throw Error(name_ + ": CVodeCreate failed");
    check(CVodeSetErrHandlerFn(mem_, &SundialsDriver::on_error, static_cast<SundialsDriver*>(this)),
          "SetErrHandlerFn");
    check(CVodeInit(mem_, &SundialsDriver::rhs, t0, y_), "Init");
    nls_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
    if (!nls_) throw Error(name_ + ": SUNNonlinSol_FixedPoint failed");
    check(CVodeSetNonlinearSolver(mem_, nls_), "SetNonlinearSolver");
    check(CVodeSetUserData(mem_, static_cast<SundialsDriver*>(this)), "SetUserData");
    check(CVodeSetMaxOrd(mem_, max_order_), "SetMaxOrd");
    check(CVodeSetMaxHnilWarns(mem_, -1), "SetMaxHnilWarns");
    configure();
  }
  void reinit(double t0) override {
    check(CVodeReInit(mem_, t0, y_), "ReInit");
    configure();
  }
  void set_stop_time(double t) override { check(CVodeSetStopTime(mem_, t), "SetStopTime"); }
  int step(double tout, double& t) override {
    sunrealtype tr = t;
    const int flag = CVode(mem_, tout, y_, &tr, CV_ONE_STEP);
    t = tr;
    return flag;
  }
  double last_step() const override {
    sunrealtype h = 0;
    CVodeGetLastStep(mem_, &h);
    return h;
  }
  std::string flag_name(int flag) const override {
    char* s = CVodeGetReturnFlagName(flag);
    std::string r = s ? s : std::to_string(flag);
    std::free(s);
    return r;
  }

 private:
  void configure() {
    check(CVodeSVtolerances(mem_, rtol_, abstol_), "SVtolerances");
    check(CVodeSetMaxStep(mem_, dt_max_), "SetMaxStep");
    check(CVodeSetMinStep(mem_, dt_min_), "SetMinStep");
  }
  void release() {
    if (mem_) CVodeFree(&mem_);
    if (nls_) SUNNonlinSolFree(nls_);
    mem_ = nullptr;
    nls_ = nullptr;
  }
  void check(int flag, const char* what) const {
    if (flag != 0) throw Error(fmt::format("{}: CVode{} failed ({})", name_, what, flag));
  }
  int max_order_;
  void* mem_ = nullptr;
  SUNNonlinearSolver nls_ = nullptr;
};

// ARKODE ERKStep with a named Butcher table. A restart keeps the last step
// size as the first guess (error control shrinks it if the new state needs
// less).
class ArkodeErk final : public SundialsDriver {
 public:
  ArkodeErk(std::string name, const Params& p, std::string table)
      : SundialsDriver(std::move(name), p), table_(std::move(table)) {
    ARKodeButcherTable b = ARKodeButcherTable_LoadERKByName(table_.c_str());
    if (!b) throw Error(fmt::format("{}: '{}' is not an ARKODE ERK table", name_, table_));
    ARKodeButcherTable_Free(b);
  }
  ~ArkodeErk() override { ERKStepFree(&mem_); }

 protected:
  void create(double t0) override {
    if (mem_) h_init_ = last_step();
    ERKStepFree(&mem_);
    mem_ = ERKStepCreate(&SundialsDriver::rhs, t0, y_, ctx_);
    if (!mem_) throw Error(name_ + ": ERKStepCreate failed");
    check(
        ERKStepSetErrHandlerFn(mem_, &SundialsDriver::on_error, static_cast<SundialsDriver*>(this)),
        "SetErrHandlerFn");
    check(ERKStepSetTableName(mem_, table_.c_str()), "SetTableName");
    configure();
  }
  void reinit(double t0) override {
    h_init_ = last_step();
    check(ERKStepReInit(mem_, &SundialsDriver::rhs, t0, y_), "ReInit");
    configure();
  }
  void set_stop_time(double t) override { check(ERKStepSetStopTime(mem_, t), "SetStopTime"); }
  int step(double tout, double& t) override {
    sunrealtype tr = t;
    const int flag = ERKStepEvolve(mem_, tout, y_, &tr, ARK_ONE_STEP);
    t = tr;
    return flag;
  }
  double last_step() const override {
    sunrealtype h = 0;
    ERKStepGetLastStep(mem_, &h);
    return h;
  }
  std::string flag_name(int flag) const override {
    char* s = ERKStepGetReturnFlagName(flag);
    std::string r = s ? s : std::to_string(flag);
    std::free(s);
    return r;
  }

 private:
  void configure() {
    check(ERKStepSetUserData(mem_, static_cast<SundialsDriver*>(this)), "SetUserData");
    check(ERKStepSVtolerances(mem_, rtol_, abstol_), "SVtolerances");
    check(ERKStepSetMaxStep(mem_, dt_max_), "SetMaxStep");
    check(ERKStepSetMinStep(mem_, dt_min_), "SetMinStep");
    check(ERKStepSetMaxHnilWarns(mem_, -1), "SetMaxHnilWarns");
    if (h_init_ > 0) check(ERKStepSetInitStep(mem_, h_init_), "SetInitStep");
  }
  void check(int flag, const char* what) const {
    if (flag != 0) throw Error(fmt::format("{}: ERKStep{} failed ({})", name_, what, flag));
  }
  std::string table_;
  void* mem_ = nullptr;
  double h_init_ = 0;
};

}  // namespace

std::vector<ParamSpec> adaptive_params(double rtol, double atol) {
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

AdaptiveIntegrator::AdaptiveIntegrator(std::string name, const Params& p,
                                       const AdaptiveMethod& method)
    : name_(name) {
  switch (method.solver) {
    case AdaptiveMethod::Solver::cvode_adams:
      driver_ = std::make_unique<CvodeAdams>(std::move(name), p, method.max_order);
      return;
    case AdaptiveMethod::Solver::arkode_erk:
      driver_ = std::make_unique<ArkodeErk>(std::move(name), p, method.erk_table);
      return;
  }
  throw Error(name + ": unknown SUNDIALS method");
}

AdaptiveIntegrator::~AdaptiveIntegrator() = default;

void AdaptiveIntegrator::advance_to(Scene& scene, double t_target) {
  if (scene.thermal()) throw Error(name_ + ": " + noise_refusal());
  driver_->advance_to(scene, t_target);
}

std::uint64_t AdaptiveIntegrator::steps() const { return driver_->steps(); }

void AdaptiveIntegrator::restore_state(const std::vector<double>&, std::uint64_t steps) {
  driver_->restore_state(steps);
}

}  // namespace coagulum::ode
