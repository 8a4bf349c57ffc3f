// adams: variable-order, variable-step Adams-Moulton (SUNDIALS CVODE, CV_ADAMS)
// with fixed-point iteration: the non-stiff multistep family of the paper's
// LSODE. It restarts at order 1 after every discontinuous change of the state
// (a contact made or broken, a spring truncated). The solver glue is the
// SUNDIALS driver (framework/integrate/sundials_driver.hpp).
#include "framework/api/registry.hpp"
#include "framework/integrate/sundials_driver.hpp"

namespace coagulum {
namespace {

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
    [](const Params& p, const Medium&) {
      return std::make_unique<ode::AdaptiveIntegrator>(
          "adams", p, ode::AdaptiveMethod::cvode_adams(static_cast<int>(p["max_order"])));
    }};

}  // namespace
}  // namespace coagulum
