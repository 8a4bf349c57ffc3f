// adams: variable-order, variable-step Adams-Moulton (SUNDIALS CVODE, CV_ADAMS)
// with fixed-point iteration: the non-stiff multistep family of the paper's
// LSODE. It restarts at order 1 after every discontinuous change of the state
// (a contact made or broken, a spring truncated).
#include <cvode/cvode.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cstdlib>

#include "framework/api/registry.hpp"
#include "framework/integrate/ode_support.hpp"

namespace coagulum {
namespace {

class Adams final : public ode::AdaptiveIntegrator {
 public:
  explicit Adams(const Params& p)
      : AdaptiveIntegrator("adams", p), max_order_(static_cast<int>(p["max_order"])) {}
  ~Adams() override { release(); }

 protected:
  void create(double t0) override {
    release();
    mem_ = CVodeCreate(CV_ADAMS, ctx_);
    if (!mem_) throw Error(name_ + ": CVodeCreate failed");
    check(CVodeSetErrHandlerFn(mem_, &AdaptiveIntegrator::on_error, this), "SetErrHandlerFn");
    check(CVodeInit(mem_, &AdaptiveIntegrator::rhs, t0, y_), "Init");
    nls_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
    if (!nls_) throw Error(name_ + ": SUNNonlinSol_FixedPoint failed");
    check(CVodeSetNonlinearSolver(mem_, nls_), "SetNonlinearSolver");
    check(CVodeSetUserData(mem_, this), "SetUserData");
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

Schema adams_schema() {
  Schema s;
  s.params = ode::adaptive_params(1e-9, 1e-9);
  ParamSpec q = ranged("max_order", "-", 12, 1, 12, "largest Adams order");
  q.integer = true;
  s.params.push_back(q);
  return s;
}

const Registrar<Integrator> registrar{
    {"adams", "variable-order Adams-Moulton, fixed-point iteration (CVODE CV_ADAMS), adaptive",
     adams_schema()},
    [](const Params& p, const Medium&) { return std::make_unique<Adams>(p); }};

}  // namespace
}  // namespace coagulum
